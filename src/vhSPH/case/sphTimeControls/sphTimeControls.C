/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphTimeControls.H"
#include "sphDictionaryChecks.H"
#include "Switch.H"
#include <cstdio>
#include <cstdlib>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphTimeControls::sphTimeControls(const Time& runTime)
:
    runTime_(runTime),
    adjustTimeStep_(false),
    maxCo_(0.3),
    maxDeltaT_(GREAT),
    lastDeltaT_(0),
    referenceDeltaT_(0),
    stableDeltaT_(GREAT)
{
    read();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphTimeControls::read()
{
    const dictionary& cd = runTime_.controlDict();
    adjustTimeStep_ = cd.getOrDefault<Switch>("adjustTimeStep", false);
    maxCo_ = sphDict::getInRangeOrDefault(cd, "maxCo", 0.3, 1e-6, 1);
    maxDeltaT_ = sphDict::getPositiveOrDefault(cd, "maxDeltaT", GREAT);
    if (!(runTime_.deltaTValue() > 0))
    {
        sphDict::badValue
        (
            cd, "deltaT", "a positive number", Foam::name(runTime_.deltaTValue())
        );
    }
}


Foam::scalar Foam::sphTimeControls::nextDeltaT(const sphModel& model)
{
    read();

    stableDeltaT_ = model.stableDeltaT(maxCo_);
    scalar dt = runTime_.deltaTValue();
    if (adjustTimeStep_)
    {
        dt = min(stableDeltaT_, maxDeltaT_);
        if (lastDeltaT_ > 0)
        {
            dt = min(dt, 1.2*lastDeltaT_);
        }
    }

    // Hit write times (absolute multiples of writeInterval) and the end
    const scalar t = runTime_.value();
    const dictionary& cd = runTime_.controlDict();
    if (cd.get<word>("writeControl") == "adjustableRunTime")
    {
        const scalar interval = cd.get<scalar>("writeInterval");
        const scalar k = std::floor(t/interval + 1e-9);

        // The next write time as the double nearest its decimal value (so
        // that 3 x 0.05 is the 0.15 an endTime or startTime of 0.15 is, and
        // a run stopped there and restarted takes the same steps)
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%.15g", (k + 1)*interval);
        const scalar remaining = std::strtod(buf, nullptr) - t;
        if (dt >= remaining*(1 - 1e-9))
        {
            dt = remaining;
        }
        else if (dt > 0.5*remaining)
        {
            dt = 0.5*remaining;
        }
    }
    const scalar toEnd = runTime_.endTime().value() - t;
    if (toEnd > 0 && dt >= toEnd*(1 - 1e-9))
    {
        dt = toEnd;
    }

    if (referenceDeltaT_ == 0)
    {
        const scalar reference = model.referenceDeltaT(maxCo_);
        referenceDeltaT_ = reference < GREAT ? reference : dt;
    }

    lastDeltaT_ = dt;
    return dt;
}


// ************************************************************************* //
