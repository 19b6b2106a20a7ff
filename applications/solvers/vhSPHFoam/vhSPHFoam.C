/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Application
    vhSPHFoam

Group
    grpLagrangianSolvers

Description
    Variable-h Hamiltonian SPH (Bonet and Rodriguez-Paz, J. Comput. Phys.
    2005) on a particle cloud: density from the kernel sum solved by
    Newton-Raphson with h tied to the density, the wall correction and its
    contact force, forces that are the exact derivative of the internal
    energy, viscosity from a dissipative potential, leap-frog with CFL time
    steps.  Shallow-water, Tait and ideal-gas fluids; constant-h standard
    SPH for comparison.

    Reads constant/sphProperties, constant/g, constant/sphWalls and
    <startTime>/lagrangian/<cloudName>/; writes time directories that
    foamToVTK, paraFoam, decomposePar and reconstructPar read.  Runs in
    parallel as any OpenFOAM solver (decomposePar, mpirun -np N vhSPHFoam
    -parallel, reconstructPar): each rank computes particles of a balanced
    share of the domain, and writes those in its part of the mesh.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "sphDictionaryChecks.H"
#include "Time.H"
#include "fvMesh.H"
#include "columnFvMesh.H"
#include "sphCase.H"
#include "sphTime.H"
#include "HashTable.H"
#include "PstreamReduceOps.H"
#include <new>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Variable-h Hamiltonian SPH (Bonet and Rodriguez-Paz 2005)"
        " on the particle cloud of constant/sphProperties"
    );
    #include "setRootCase.H"
    #include "checkControlDict.H"
    #include "checkProcessorTimes.H"
    #include "createSphTime.H"
    #include "createMesh.H"
    try
    {
        #include "createFields.H"

        Info<< "\nStarting time loop\n" << endl;

        // (reduced: a SIGTERM between Time's reduction of the signal flags
        // and its check of them ends the run on that rank alone)
        while (returnReduce(runTime.run(), andOp<bool>()))
        {
            sph.setDeltaT();

            ++runTime;

            Info<< "Time = " << runTime.timeName() << nl << endl;

            sph.evolve();

            sph.write();

            runTime.printExecutionTime(Info);
        }
    }
    catch (const std::bad_alloc&)
    {
        FatalErrorInFunction
            << "Out of memory at time " << runTime.timeName()
            << ": the cloud needs more memory than the machine (or the limit"
            << " on the address space) allows; nothing more was written"
            << nl << exit(FatalError);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
