/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphCase

Description
    An sphModel in an OpenFOAM case: reads constant/sphProperties,
    constant/g, constant/sphWalls and the cloud of the start time; checks
    the input; sets the time step (CFL, eq. 62, with maxCo and maxDeltaT of
    system/controlDict, hitting write times); evolves; logs each step and
    the totals at each write; writes whole time directories (sphCloudIO);
    restarts exactly from any written time.

    controlDict entries used: endTime, deltaT (first/fixed step),
    writeControl, writeInterval, adjustTimeStep, maxCo, maxDeltaT,
    writeFormat, writePrecision, startFrom/startTime, stopAt.

    The run-time checks (sub-dictionary checks of sphProperties):
    \verbatim
        checks
        {
            nonFinite           fatal;  // NaN/Inf in a particle field
            densityNotConverged warn;   // Newton-Raphson left a residual
            wallCrossing        fatal;  // a particle behind a wall
            outsideMesh         fatal;  // a particle left the mesh
            minDeltaTRatio      1e-4;   // fatal below this times the 1st step
        }
    \endverbatim
    A fatal check writes the state of the step before the fault as a normal
    time directory (for inspection and restart) and stops with an error
    naming the particle, its id and position; warn reports and goes on.

SourceFiles
    sphCase.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphCase_H
#define vhSPH_sphCase_H

#include "sphModel.H"
#include "sphCloudIO.H"
#include "sphMeshFields.H"
#include "fvMesh.H"
#include "IOdictionary.H"
#include "clockTime.H"
#include "sphModelObject.H"
#include "indexedOctree.H"
#include "treeDataCell.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class sphCase Declaration
\*---------------------------------------------------------------------------*/

class sphCase
{
public:

    //- What a run-time check does on a fault
    enum class checkAction { fatal, warn };


private:

    // Private Data

        Time& runTime_;
        const fvMesh& mesh_;

        //- constant/sphProperties
        IOdictionary properties_;

        //- constant/sphWalls (empty when absent)
        IOdictionary wallsDict_;

        //- Gravity (constant/g)
        vector g_;

        //- Cloud name
        word cloudName_;

        //- The model
        autoPtr<sphModel> model_;

        //- Its entry in the registry (for function objects)
        autoPtr<sphModelObject> registration_;

        //- Reading and writing the cloud
        sphCloudIO io_;

        //- Fields on the background mesh at write times (meshFields)
        autoPtr<sphMeshFields> meshFields_;

        //- Time-step controls
        bool adjustTimeStep_;
        scalar maxCo_;
        scalar maxDeltaT_;

        //- The last step taken, and the first
        scalar lastDeltaT_;
        scalar firstDeltaT_;

        //- Checks
        checkAction nonFinite_;
        checkAction densityNotConverged_;
        checkAction wallCrossing_;
        checkAction outsideMesh_;
        scalar minDeltaTRatio_;

        //- Cells of the background mesh, for locating particles (face-plane
        //- inside tests: exact for convex cells, cheap)
        mutable autoPtr<indexedOctree<treeDataCell>> cellTree_;

        //- Time directories written by this run (for purgeWrite)
        DynamicList<word> written_;

        //- Particles found behind a wall, summed over steps
        label wallCrossings_;

        //- Largest number behind a wall at once
        label maxBehindWall_;

        //- Totals at the start
        sphModel::totals initialTotals_;

        //- The positions and velocities of the previous step; a check that
        //- fails writes that state (its densities and forces solved again)
        struct stateBackup
        {
            vectorField position, velocity;
            scalar time = 0;
            label timeIndex = 0;
            scalar deltaT = 0;
            scalar dissipated = 0;
            bool valid = false;
        } backup_;


    // Private Member Functions

        //- Read gravity from constant/g (zero if absent)
        vector readGravity() const;

        //- Read the cloud and start the model
        void start();

        //- Check the initial cloud: sizes, values, walls, mesh
        void checkInitialCloud() const;

        //- State the memory the cloud needs; fail if it is not available
        void checkMemory(const label n) const;

        //- Cell of each particle (-1 outside the mesh)
        labelList findCells() const;

        //- The cell of a point that lies on a face, to round-off (or -1)
        label findCellOnFace(const point& p) const;

        //- After a step: non-finite values, walls, mesh, density
        void checkStep();

        //- Report a fault: write the state of the previous step and stop,
        //- or warn
        void fault(const checkAction action, const string& message);

        //- Keep the state before a step
        void saveBackup();

        //- Write the time directory of the current time
        void writeCloud();

        //- Print the totals
        void printTotals(const sphModel::totals& t) const;


public:

    //- Runtime type information
    ClassName("sphCase");


    // Constructors

        sphCase(Time& runTime, const fvMesh& mesh);


    // Member Functions

        sphModel& model() { return *model_; }
        const sphModel& model() const { return *model_; }
        const word& cloudName() const { return cloudName_; }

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
