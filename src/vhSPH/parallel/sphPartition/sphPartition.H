/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphPartition

Description
    Which rank computes which particle in a parallel run: an orthogonal
    recursive bisection of the domain.  The ranks are halved, and the
    region cut across its longest side where the particles divide in the
    same proportion, until every rank has a box of its own: compact regions
    (a small halo) with about as many particles each (balance(): from 256
    samples of every rank's particles, weighted by its count).  The dam
    break that carries the water from one side to the other keeps its ranks
    balanced: when the largest share passes 1.1 times the mean, the cuts
    are made again.  A particle that leaves its rank's region moves
    (migrate()) with every field the registry marks carried.

    The cuts are stored in preorder, one (direction, value) per internal
    node; the shape of the tree follows from the number of ranks alone
    (a node of n ranks has n/2 on its lower side).

    This is the computing partition only.  The processor directories keep
    the background mesh's decomposition (decomposePar): a particle is
    written by the processor whose cells hold it (sphCase), so that
    reconstructPar and foamToVTK read the result as any OpenFOAM case.

SourceFiles
    sphPartition.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphPartition_H
#define vhSPH_sphPartition_H

#include "sphCloud.H"
#include "labelList.H"
#include "scalarList.H"
#include "point.H"
#include <utility>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sphPartition Declaration
\*---------------------------------------------------------------------------*/

class sphPartition
{
    // Private Data

        //- Number of directions of motion
        label dim_;

        //- The cuts, in preorder: direction and value (lower side: x < value)
        labelList cutDirection_;
        scalarList cutValue_;


    // Private Member Functions

        //- Cut the samples [begin, end) (weighted) for nRanks ranks, from
        //- node on; returns the node after this subtree
        label cut
        (
            List<std::pair<point, scalar>>& samples,
            const label begin,
            const label end,
            const label nRanks,
            label node
        );


public:

    // Constructors

        //- For the directions of motion; every particle on the master
        //- until balance() or setCuts()
        explicit sphPartition(const label dim);


    // Member Functions

        //- The rank whose region holds a position
        label owner(const point& x) const;

        //- The cuts (nProcs - 1 of them)
        const labelList& cutDirections() const
        {
            return cutDirection_;
        }

        const scalarList& cutValues() const
        {
            return cutValue_;
        }

        //- Set the cuts (from a written state); false when they do not fit
        //- the number of ranks
        bool setCuts(const labelList& directions, const scalarList& values);

        //- Cuts that give every rank about the same number of the cloud's
        //- local particles (collective)
        void balance(const sphCloud& cloud);

        //- Send every local particle whose region is another rank's there,
        //- with its carried fields, and take in those sent here
        //- (collective); returns the number sent from here
        label migrate(sphCloud& cloud) const;

        //- The largest rank's number of particles over the mean
        //- (collective)
        static scalar imbalance(const label nLocal);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
