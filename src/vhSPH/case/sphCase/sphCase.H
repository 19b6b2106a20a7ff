/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphCase

Description
    An sphModel in an OpenFOAM case: the short orchestration of
      - sphCaseInput     constant/sphProperties, sphWalls, g: the model
      - sphCloudIO       the cloud of the start time, read and checked
      - sphTimeControls  the step (CFL, eq. 62; maxCo, maxDeltaT; write
                         times hit), re-read from controlDict every step
      - sphRunChecks     the checks after each step and what they do
      - sphCaseWriter    whole time directories, atomically
      - sphCellLocator   the cell of each particle
      - sphOpenBoundaries  inflow and outflow, at the start of each step
    and the log: the model's line each step, the totals at each write.
    A run restarts exactly from any written time.

    A fatal fault writes the state of the step before the fault as a normal
    time directory (for inspection and restart) and stops with an error
    naming the particle, its id and position; warn reports and goes on.

SourceFiles
    sphCase.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphCase_H
#define vhSPH_sphCase_H

#include "packedVectors.H"
#include "sphCaseInput.H"
#include "sphCloudIO.H"
#include "sphMeshFields.H"
#include "sphCaseWriter.H"
#include "sphCellLocator.H"
#include "sphTimeControls.H"
#include "sphRunChecks.H"
#include "sphModelObject.H"
#include "sphOpenBoundaries.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class sphCase Declaration
\*---------------------------------------------------------------------------*/

class sphCase
{
    // Private Data

        Time& runTime_;
        const fvMesh& mesh_;

        //- The case's inputs and the model made from them
        sphCaseInput input_;
        autoPtr<sphModel> model_;

        //- Its entry in the registry (for function objects)
        sphModelObject registration_;

        //- Inflow and outflow (openBoundaries of sphProperties)
        sphOpenBoundaries openBoundaries_;

        //- Reading and writing
        sphCloudIO io_;
        sphMeshFields meshFields_;
        sphCaseWriter writer_;
        sphCellLocator cells_;

        //- The time step and the checks
        sphTimeControls timeControls_;
        sphRunChecks checks_;

        //- Energy at the start (for the budget in the log)
        scalar initialEnergy_;

        //- The positions and velocities before the step, by particle id
        //- (a step may store the particles in another order, or move them
        //- to other ranks); a fatal fault writes that state (its densities
        //- and forces solved again); in 1-D and 2-D only the components
        //- of the motion are held (packedVectors)
        struct lastGoodState
        {
            packedVectors position, velocity;
            labelList id;
            scalar time = 0;
            label timeIndex = 0;
            scalar deltaT = 0;
            scalar dissipated = 0;
            scalar frictionWork = 0;
            bool valid = false;
        } lastGood_;


    // Private Member Functions

        //- Read the cloud of the start time and start the model
        void start();

        //- What an exact restart of the current state needs
        sphRunState runState() const;

        //- Write the time directory of the current time
        void writeTime();

        //- Warn, or write the last good state and stop (every rank, when
        //- one has a fatal fault)
        void act(const UList<sphRunChecks::fault>& faults);

        //- The message of the lowest rank that has one (collective)
        static string firstMessage(const string& local, const bool has);

        //- Write the state before the step that failed (or say that it is
        //- the start, already written)
        void writeLastGoodState();

        //- Print the totals
        void printTotals() const;


public:

    //- Runtime type information
    ClassName("sphCase");


    // Constructors

        sphCase(Time& runTime, const fvMesh& mesh);


    // Member Functions

        sphModel& model() { return *model_; }
        const sphModel& model() const { return *model_; }
        const word& cloudName() const { return input_.cloudName(); }

        //- Set the next time step (before ++runTime)
        void setDeltaT();

        //- Advance the cloud by the current time step (after ++runTime)
        void evolve();

        //- Write at write times (and at the end)
        void write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
