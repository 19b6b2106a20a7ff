/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphRunChecks

Description
    What can go wrong in a run, how to tell, and what to do about it: the
    sub-dictionary checks of constant/sphProperties,
    \verbatim
        checks
        {
            nonFinite           fatal;  // NaN/Inf in a particle field
            densityNotConverged warn;   // Newton-Raphson left a residual
            wallCrossing        fatal;  // a particle behind a wall
            outsideMesh         fatal;  // a particle left the mesh
            unstableDeltaT      fatal;  // a fixed deltaT above the CFL step
            minDeltaTRatio      1e-4;   // fatal below this times the 1st step
        }
    \endverbatim
    Each check gives faults (an action and a message naming the particle,
    its id, position and the wall or field at fault); the case acts on them
    (sphCase: warn and go on, or write the last good state and stop).  The
    times, the walls' ends, the memory a cloud needs (before it is read),
    and the initial cloud are checked before the first step, with fatal
    errors naming the file, the entry and the particle or wall.

SourceFiles
    sphRunChecks.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphRunChecks_H
#define vhSPH_sphRunChecks_H

#include "sphModel.H"
#include "Enum.H"
#include "Time.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sphRunChecks Declaration
\*---------------------------------------------------------------------------*/

class sphRunChecks
{
public:

    //- What a check does on a fault
    enum class action { fatal, warn };

    //- Their names in the checks dictionary
    static const Enum<action> actionNames;

    //- A fault found by a check
    struct fault
    {
        action what;
        string message;
    };


private:

    // Private Data

        action nonFinite_;
        action densityNotConverged_;
        action wallCrossing_;
        action outsideMesh_;
        action unstableDeltaT_;
        scalar minDeltaTRatio_;

        //- Whether the fixed step is above the stable step (warned once
        //- until it is below again)
        bool aboveStableStep_;

        //- Particles found behind a wall, summed over steps
        label wallCrossings_;

        //- Largest number behind a wall at once
        label maxBehindWall_;


public:

    // Constructors

        //- From the sub-dictionary checks of sphProperties (defaults when
        //- absent)
        explicit sphRunChecks(const dictionary& sphProperties);


    // Member Functions

        action wallCrossing() const
        {
            return wallCrossing_;
        }

        //- Whether a fault may need the state before a step to be written
        bool needsLastGoodState() const;

        label wallCrossings() const
        {
            return wallCrossings_;
        }

        void setWallCrossings(const label n)
        {
            wallCrossings_ = n;
        }


        // Before the run

            //- The times of system/controlDict: endTime not before the
            //- start time (FatalIOError naming the entry)
            static void checkTimes(const Time& runTime);

            //- A parallel run with writeFormat ascii and writePrecision
            //- below 17: decomposePar and reconstructPar write the
            //- particles' exactPositions to writePrecision digits, so a
            //- start from decomposePar's directories is not the serial
            //- run's start bit for bit (warning naming the entries)
            static void checkExactPositionsPrecision(const Time& runTime);

            //- The initial cloud of directory dir (nTotal particles on all
            //- processors): masses and densities positive, every particle
            //- inside the mesh (cells >= 0), none behind a wall and none on
            //- a wall (closer than sphWalls::minClearance() of its
            //- spacing; only for a set-up's cloud, setUp, not a restart).
            //- FatalError naming the file, the particle, the wall
            static void checkInitialCloud
            (
                const sphModel& model,
                const labelList& cells,
                const fileName& dir,
                const boundBox& meshBounds,
                const label nTotal,
                const bool setUp = true
            );

            //- Bytes a particle needs at the peak of a run: its fields,
            //- its neighbour list, the search, the state kept for a fault's
            //- write and the step's temporaries
            static scalar bytesPerParticle(const sphModel& model);

            //- The memory the n particles of file (on this processor) need,
            //- before they are read, against what there is (summed over the
            //- processors of this machine); fatal when it does not fit
            static void checkMemory
            (
                const sphModel& model,
                const label n,
                const fileName& file
            );

            //- After the initial density solution: particles without a
            //- neighbour within their support (fatal when none has one, as
            //- in a cloud of one particle; a warning otherwise)
            static void checkNeighbours
            (
                const sphModel& model,
                const fileName& dir
            );


        // After a step

            //- The first of the cloud's first n particles with a position,
            //- velocity, acceleration, density or pressure that is not
            //- finite, or a density not positive (n if none; a parallel
            //- scan): the first whose density or h is such if there is one
            //- (the density comes first in a step, and the forces carry a
            //- bad one to the neighbours: that particle is where it began);
            //- nBad, how many have such a value
            static label firstNonFinite
            (
                const sphCloud& cloud,
                const label n,
                label& nBad
            );

            //- Which of those of particle i are (position, U, acceleration,
            //- rho, p)
            static wordList nonFiniteFields
            (
                const sphCloud& cloud,
                const label i
            );

            //- Non-finite values, the density solution, walls, the mesh
            void checkStep
            (
                const sphModel& model,
                const boundBox& meshBounds,
                const word& timeName,
                DynamicList<fault>& faults
            );

            //- The particle the drift took out of the domain (or to a
            //- non-finite position)
            fault leftDomain
            (
                const sphModel& model,
                const boundBox& meshBounds,
                const word& timeName
            ) const;

            //- Particles the model put back behind gamma walls (wallCrossing
            //- warn): counted, and a warning
            void countReflected
            (
                const sphModel& model,
                const word& timeName,
                DynamicList<fault>& faults
            );

            //- Whether a fixed step dt (adjustTimeStep no) is above the
            //- stable step of the model (maxCo h/(c + |v|), the contact
            //- barrier's and the viscous limit); the fault, naming the
            //- particle that sets it and the entry deltaT, if it is
            bool unstableDeltaT
            (
                const sphModel& model,
                const scalar dt,
                const scalar stableDeltaT,
                const scalar maxCo,
                const word& timeName,
                DynamicList<fault>& faults
            );

            //- Whether the step dt collapsed below minDeltaTRatio times the
            //- reference step; the fault if it did
            bool collapsed
            (
                const scalar dt,
                const scalar reference,
                const word& timeName,
                DynamicList<fault>& faults
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
