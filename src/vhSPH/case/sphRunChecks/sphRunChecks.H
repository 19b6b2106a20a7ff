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
            minDeltaTRatio      1e-4;   // fatal below this times the 1st step
        }
    \endverbatim
    Each check gives faults (an action and a message naming the particle,
    its id, position and the wall or field at fault); the case acts on them
    (sphCase: warn and go on, or write the last good state and stop).  The
    initial cloud and the memory it needs are checked before the first step,
    with fatal errors naming the file.

SourceFiles
    sphRunChecks.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphRunChecks_H
#define vhSPH_sphRunChecks_H

#include "sphModel.H"
#include "Enum.H"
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
        scalar minDeltaTRatio_;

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

            //- The initial cloud of directory dir (nTotal particles on all
            //- processors): masses and densities positive, every particle
            //- inside the mesh (cells >= 0) and none behind a wall.
            //- FatalError naming the file or wall
            static void checkInitialCloud
            (
                const sphModel& model,
                const labelList& cells,
                const fileName& dir,
                const boundBox& meshBounds,
                const label nTotal
            );

            //- The memory n particles need against what there is; fatal
            //- when it does not fit
            static void checkMemory(const sphModel& model, const label n);


        // After a step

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
