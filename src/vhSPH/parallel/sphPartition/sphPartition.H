/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphPartition

Description
    Which rank computes which particle in a parallel run: rank r owns the
    particles whose Morton key (in the box of the domain, the background
    mesh's bounds) lies in [s_r, s_r+1).  The splitters s are chosen so that
    every rank has about as many particles (balance(): from 64 samples of
    every rank's sorted keys, weighted by its count), whatever moves where:
    the dam break that carries the water from one side to the other keeps
    its ranks balanced.  A particle whose key leaves its rank's range moves
    (migrate()) with every field the registry marks carried.

    This is the computing partition only.  The processor directories keep
    the background mesh's decomposition (decomposePar): a particle is
    written by the processor whose cells hold it (sphCaseWriter), so that
    reconstructPar and foamToVTK read the result as any OpenFOAM case.

SourceFiles
    sphPartition.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphPartition_H
#define vhSPH_sphPartition_H

#include "sphCloud.H"
#include "boundBox.H"
#include "labelList.H"
#include <cstdint>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sphPartition Declaration
\*---------------------------------------------------------------------------*/

class sphPartition
{
    // Private Data

        //- The box of the keys, and the directions of motion
        boundBox domain_;
        label dim_;

        //- Key ranges: rank r owns [splitters_[r], splitters_[r+1])
        List<uint64_t> splitters_;


public:

    // Constructors

        //- For a domain and the directions of motion; one rank owns all
        //- until balance() or setSplitters()
        sphPartition(const boundBox& domain, const label dim);


    // Member Functions

        //- The key of a position
        uint64_t key(const point& x) const;

        //- The rank that owns a key
        label owner(const uint64_t key) const;

        //- The splitters (nProcs + 1 of them)
        const List<uint64_t>& splitters() const
        {
            return splitters_;
        }

        //- Set the splitters (from a written state); false when they do
        //- not fit the number of ranks
        bool setSplitters(const List<uint64_t>& s);

        //- Splitters that give every rank about the same number of the
        //- cloud's local particles (collective)
        void balance(const sphCloud& cloud);

        //- Send every local particle whose key another rank owns there,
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
