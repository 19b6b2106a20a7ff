/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::neighbourSearch

Description
    Neighbour lists for particles of differing search radii R_I: J is a
    neighbour of I when |x_I - x_J| < max(R_I, R_J), J != I, so the lists
    are symmetric and serve both the gather sums of the density (r < 2h_I)
    and the scatter terms of the forces (r < 2h_J).

    A bounding-volume tree over the particles (sorted along a Morton curve,
    leaves of leafSize consecutive particles, each level pairing the nodes
    below) stores in each node its bounding box and its largest radius.  A leaf L visits a node N when the
    boxes are closer than max(maxR_L, maxR_N), so the cost per particle stays
    O(log N + neighbours) however much the radius varies across the cloud
    (where a cell list sized by the largest radius does not).

    Periodic directions and symmetry planes enter as images of the cloud
    (imageTransform): a list entry holds the neighbour's index and the image
    it is seen through (index | image << imageShift), so that a particle
    may see several periodic images of another, or its own, as long as the
    radius is below the periodic length.

    The tree order is a pure function of the particle positions and ids
    (Morton keys, ties broken by id), and the lists of each particle are in
    tree order, so sums over neighbours do not depend on the order particles
    are stored in or on the number of threads.

    The lists are stored in tree order, in a fixed number of chunks (each
    filled by one thread); loop over them with forAllParticles().

SourceFiles
    neighbourSearch.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_neighbourSearch_H
#define vhSPH_neighbourSearch_H

#include "vectorField.H"
#include "labelField.H"
#include "DynamicList.H"
#include "boundBox.H"
#include "periodicBox.H"
#include "imageTransform.H"
#include "Pair.H"
#include <cstdint>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class neighbourSearch Declaration
\*---------------------------------------------------------------------------*/

class neighbourSearch
{
public:

    //- Bits of a list entry that hold the particle index
    static constexpr int imageShift = 25;
    static constexpr label indexMask = (label(1) << imageShift) - 1;
    static constexpr label maxImages = 64;

    //- Tree node
    struct node
    {
        point bbMin;
        point bbMax;
        scalar maxRadius;
        label begin;            //- Range in the tree order
        label end;
        label left;             //- Child nodes (-1 for a leaf)
        label right;
    };

    //- Neighbour lists of a range of the tree order: particle k's
    //- entries are entries[offsets[k - begin], offsets[k - begin + 1]),
    //- the first count[k - begin] of them its neighbours (the rest, with
    //- kept lists, those of the larger radius of the build that are not)
    struct chunk
    {
        label begin = 0;        //- Range in the tree order
        label end = 0;
        labelList offsets;      //- Size end - begin + 1
        labelList count;        //- Size end - begin
        List<label> entries;
    };


private:

    // Private Data

        //- Number of space dimensions searched
        const label dim_;

        //- Largest number of particles in a leaf
        const label leafSize_;

        //- Periodic directions
        periodicBox periodic_;

        //- The images: 0 is the identity
        List<imageTransform> images_;

        //- The box of the Morton keys (invalid: that of the points)
        boundBox keyBox_;

        //- Particle index of each tree position
        labelList order_;

        //- Tree nodes, leaves first, and the root
        DynamicList<node> nodes_;
        label root_;

        //- Leaves (node indices) in tree order
        DynamicList<label> leaves_;

        //- The lists
        List<chunk> chunks_;

        //- Total number of list entries
        label nPairs_;

        //- Whether the chunks hold kept lists (keep())
        bool kept_;


    // Private Member Functions

        //- The tree: particles along a Morton curve, leaves of leafSize,
        //- levels pairing the nodes below
        void buildTree
        (
            const vectorField& x,
            const scalarField& radius,
            const labelUList& ids
        );

        //- filter() with each point's rank pr (its key, then its id) and
        //- an entry's image at bit imageRankShift of its rank
        template<class rankType>
        void filterLists
        (
            const vectorField& x,
            const scalarField& radius,
            const rankType* __restrict__ pr,
            const int imageRankShift
        );

        //- Squared distance between two boxes
        inline scalar boxDistanceSqr
        (
            const point& aMin,
            const point& aMax,
            const node& b
        ) const;


public:

    // Constructors

        //- For dim directions, periodic directions and symmetry planes
        //- (point, unit normal pairs).  The lists do not depend on the
        //- leaf size (only the work does): 32 builds the wet dam's lists
        //- in 0.77 of the time 12 takes (fewer tree walks and candidate
        //- gathers, more of the SIMD candidate marks; README, Performance)
        neighbourSearch
        (
            const label dim,
            const periodicBox& periodic,
            const List<Pair<vector>>& mirrors = List<Pair<vector>>(),
            const label leafSize = 32
        );


    // Member Functions

        //- Build the tree and the lists for positions x, search radii and
        //- particle ids (for a unique order).  Only the points from
        //- firstListed on get lists (the others are found, but list nothing
        //- themselves): for queries at points among the particles.
        void build
        (
            const vectorField& x,
            const scalarField& radius,
            const labelUList& ids,
            const label firstListed = 0
        );

        //- Keep the lists just built (with a radius larger than needed,
        //- for the lists of later positions: Verlet lists), then filter()
        //- them: the kept lists are the lists of the build, in place, and
        //- each filter puts a particle's neighbours first.  The tree is
        //- freed.  Needs a key box (setKeyBox) and lists of every point
        void keep
        (
            const vectorField& x,
            const scalarField& radius,
            const labelUList& ids
        );

        //- The lists of build() for positions x and radii (the same points,
        //- ids and images) from the kept lists, which must hold every pair
        //- within reach: each pair within max(R_I, R_J), in the tree order
        //- of x (Morton key, then id), tested as build() tests it.  So the
        //- lists are bitwise those of a fresh build, whenever they were
        //- kept.  In place: each particle's neighbours first, the kept
        //- entries beyond reach after them, in no order
        void filter
        (
            const vectorField& x,
            const scalarField& radius,
            const labelUList& ids
        );

        //- The points renumbered (point oldToNew[j] is old point j): the
        //- tree order and the lists, which stay those of the same points
        void renumber(const labelUList& oldToNew);

        //- Kept lists without some of their points (oldToNew[j] -1: old
        //- point j is gone, else its new index): the kept lists of the
        //- others, in the tree order of the build.  The tree itself is
        //- dropped (only build() needs it)
        void removePoints(const labelUList& oldToNew);

        //- Whether there are kept lists
        bool kept() const
        {
            return kept_;
        }

        //- Make the Morton keys of the tree in this box (the domain), so
        //- that the order of a particle's neighbours depends on them alone,
        //- not on the other points of the search (a parallel run's halo)
        void setKeyBox(const boundBox& bb)
        {
            keyBox_ = bb;
        }

        //- Particle index at each tree position
        const labelList& order() const
        {
            return order_;
        }

        //- The chunks of lists
        const List<chunk>& chunks() const
        {
            return chunks_;
        }

        //- Total number of (directed) pairs in the lists
        label nPairs() const
        {
            return nPairs_;
        }

        //- Periodic directions
        const periodicBox& periodic() const
        {
            return periodic_;
        }

        //- The images of the cloud (0: the cloud itself)
        const List<imageTransform>& images() const
        {
            return images_;
        }

        //- Particle index of a list entry
        static inline label index(const label entry)
        {
            return entry & indexMask;
        }

        //- Image of a list entry
        static inline label image(const label entry)
        {
            return label(unsigned(entry) >> imageShift);
        }

        //- Memory held by the lists and the tree [bytes]
        size_t byteSize() const;

        //- Call func(I, neighbours, nNeighbours) for every particle, in
        //- parallel over chunks.  func must write only data of particle I.
        template<class Func>
        void forAllParticles(const Func& func) const
        {
            const label nChunks = chunks_.size();

            #pragma omp parallel for schedule(static)
            for (label c = 0; c < nChunks; ++c)
            {
                const chunk& ch = chunks_[c];
                const label* nbrs = ch.entries.cdata();
                for (label k = ch.begin; k < ch.end; ++k)
                {
                    const label local = k - ch.begin;
                    func
                    (
                        order_[k],
                        nbrs + ch.offsets[local],
                        ch.count[local]
                    );
                }
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
