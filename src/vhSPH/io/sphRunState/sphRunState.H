/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphRunState

Description
    What an exact restart needs beyond the particle fields, written as
    <time>/uniform/vhSPHState: the exact time and step index, the last step
    and the reference step, the energy dissipated and its last rate (and
    the bed friction's part of it, written when there is friction), the
    initial energy (for the energy budget), the wall crossings so far and,
    in parallel, the cuts of the ranks' regions; with open boundaries,
    their account of the mass and their buffers' state.

SourceFiles
    sphRunState.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphRunState_H
#define vhSPH_sphRunState_H

#include "dictionary.H"
#include "labelList.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class sphRunState Declaration
\*---------------------------------------------------------------------------*/

struct sphRunState
{
    scalar time = 0;
    label timeIndex = 0;
    scalar deltaT = 0;
    scalar referenceDeltaT = 0;
    scalar dissipatedEnergy = 0;
    scalar dissipationRate = 0;
    scalar frictionWork = 0;
    bool friction = false;
    scalar initialEnergy = 0;
    label wallCrossings = 0;
    label nParticles = 0;

    //- A parallel run: the cuts of the ranks' regions (sphPartition), so
    //- that a restart on as many ranks computes as the run did
    labelList cutDirections;
    scalarList cutValues;

    //- Open boundaries: the account of the mass and each boundary's state
    //- (sphOpenBoundaries; empty without them)
    dictionary openBoundaries;

    //- As a dictionary (the file's contents)
    dictionary dict() const;

    //- From the dictionary of a written state
    static sphRunState read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
