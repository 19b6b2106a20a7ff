/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Namespace
    Foam::machineMemory

Description
    What memory there is for a cloud: the memory available to this machine
    (MemAvailable of /proc/meminfo) and the limit on the address space of
    this process (RLIMIT_AS), for the memory checks of vhSPHFoam
    (sphRunChecks) and sphSetParticles (sphSetupChecks).

SourceFiles
    machineMemory.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_machineMemory_H
#define vhSPH_machineMemory_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace machineMemory
{

//- The bytes available to this machine (MemAvailable); GREAT if unknown
scalar available();

//- The limit on the address space of this process in bytes (RLIMIT_AS);
//- GREAT if there is none
scalar addressSpaceLimit();

} // End namespace machineMemory
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
