/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphHalo

Description
    The particles of other ranks that this rank's pair loops need, in a
    parallel run.  J is a neighbour of I when |x_I - T(x_J)| < max(R_I, R_J)
    for an image T of the search (the identity, periodic shifts, symmetry
    reflections), or when a mirror ghost G(x_J) is; every rank k knows the
    boxes B_kb of runs of its particles (16 runs of its storage order, which
    is along a Morton curve) and their largest list radii R_kb, so rank r
    sends its particle J to rank k when T(x_J) or T(G(x_J)) lies within
    max(R_kb, R_J) of some B_kb for some T: for any decomposition, whatever
    the ranks that touch (a corner, or none where h has grown tenfold).

    build() makes the send map (and the counts each rank receives); the
    exchanges then send fields of the registry with given flags along it:
    before the density solve the positions, masses, h and velocities
    (haloSearch), after it the densities, h and beta (haloForces), and fill()
    any per-particle list (the viscous stresses).  The halo lies in the
    cloud's fields after the local particles (sphCloud::nLocal), in the
    order of the sending ranks.

SourceFiles
    sphHalo.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphHalo_H
#define vhSPH_sphHalo_H

#include "sphCloud.H"
#include "imageTransform.H"
#include "boundBox.H"
#include "labelList.H"
#include "scalarField.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class sphHalo Declaration
\*---------------------------------------------------------------------------*/

class sphHalo
{
    // Private Data

        //- Local particles sent to each rank
        labelListList sendMap_;

        //- Particles received from each rank, and where they start in the
        //- halo
        labelList recvCounts_;
        labelList recvStart_;

        //- Halo particles sent, summed since the last reset, and the bytes
        //- of field data they took
        label nSent_;
        scalar bytesSent_;


public:

    // Constructors

        sphHalo();


    // Member Functions

        //- The send map for the local particles (positions x, list radii),
        //- the images of the search and the mirror ghosts of the local
        //- particles (positions and parents), for the ranks' own particles
        //- (collective)
        void build
        (
            const UList<point>& x,
            const scalarField& radius,
            const UList<imageTransform>& images,
            const UList<point>& ghostPosition,
            const labelUList& ghostParent,
            const label dim
        );

        //- The same for other targets: every rank asks for the particles
        //- within reach of its box targetBox (its reach targetRadius, 0
        //- for query points: the particles' own radius counts)
        void build
        (
            const UList<point>& x,
            const scalarField& radius,
            const UList<imageTransform>& images,
            const UList<point>& ghostPosition,
            const labelUList& ghostParent,
            const label dim,
            const boundBox& targetBox,
            const scalar targetRadius
        );

        //- The same for several boxes of every rank, each with its reach
        void build
        (
            const UList<point>& x,
            const scalarField& radius,
            const UList<imageTransform>& images,
            const UList<point>& ghostPosition,
            const labelUList& ghostParent,
            const label dim,
            const UList<boundBox>& targetBoxes,
            const scalarList& targetRadii
        );

        //- Number of halo particles this rank receives
        label size() const;

        //- Send the fields with the flags along the map; with append the
        //- halo is made (after the local particles), else its fields are
        //- filled (collective)
        void exchange(sphCloud& cloud, const unsigned flags, const bool append);

        //- Fill the halo entries of a per-particle list (local entries
        //- first, sized local + halo) (collective)
        template<class Type>
        void fill(List<Type>& values, const label nLocal);

        //- Halo particles sent and bytes of field data, since the last
        //- reset
        label nSent() const
        {
            return nSent_;
        }

        scalar bytesSent() const
        {
            return bytesSent_;
        }

        void resetCounters()
        {
            nSent_ = 0;
            bytesSent_ = 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "sphHaloTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
