/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphTimeControls

Description
    The time step of an SPH run, from the entries of system/controlDict:
    \verbatim
        deltaT          1e-3;   // the first step, or the fixed step
        adjustTimeStep  yes;    // the CFL step of eq. (62)
        maxCo           0.3;    // its Courant number
        maxDeltaT       1;      // a cap
        writeControl    adjustableRunTime;  // steps end on write times
    \endverbatim
    read() is called before every step, as OpenFOAM's readTimeControls.H
    does, so that a controlDict changed during a run (runTimeModifiable)
    takes effect at the next step.  With adjustTimeStep the step is the
    model's stable step, at most 1.2 times the last; steps end exactly on
    the write times (absolute multiples of writeInterval, as the decimal
    they are written as) and on endTime.

    Time::adjustDeltaT is not used: it spreads the time to the next write
    over a whole number of steps, which may lengthen the step up to twice
    the one asked for (past the CFL limit), and it counts write times from
    the start time in floating point, so that a run restarted from a time
    that is not a multiple of writeInterval would write at other times and
    not continue the uninterrupted run exactly.

SourceFiles
    sphTimeControls.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphTimeControls_H
#define vhSPH_sphTimeControls_H

#include "sphModel.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class sphTimeControls Declaration
\*---------------------------------------------------------------------------*/

class sphTimeControls
{
    // Private Data

        const Time& runTime_;

        //- controlDict entries
        bool adjustTimeStep_;
        scalar maxCo_;
        scalar maxDeltaT_;

        //- The last step, and the reference step (the CFL step of the
        //- cloud at rest at the reference density) a collapse is measured
        //- against
        scalar lastDeltaT_;
        scalar referenceDeltaT_;

        //- The model's stable step when the last step was chosen
        scalar stableDeltaT_;


public:

    // Constructors

        //- Read the controls of runTime's controlDict
        explicit sphTimeControls(const Time& runTime);


    // Member Functions

        //- Read adjustTimeStep, maxCo and maxDeltaT from controlDict again
        void read();

        bool adjustTimeStep() const
        {
            return adjustTimeStep_;
        }

        scalar maxCo() const
        {
            return maxCo_;
        }

        scalar lastDeltaT() const
        {
            return lastDeltaT_;
        }

        scalar referenceDeltaT() const
        {
            return referenceDeltaT_;
        }

        //- Continue from a written state
        void restart(const scalar lastDeltaT, const scalar referenceDeltaT)
        {
            lastDeltaT_ = lastDeltaT;
            referenceDeltaT_ = referenceDeltaT;
        }

        //- The next step for the model (reads the controls first)
        scalar nextDeltaT(const sphModel& model);

        //- The model's stable step when the last step was chosen
        scalar stableDeltaT() const
        {
            return stableDeltaT_;
        }

        //- The Courant number of a step dt: maxCo dt over the stable step
        scalar courantNumber(const scalar dt) const
        {
            return dt*maxCo_/max(stableDeltaT_, VSMALL);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
