/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "contactBarrier.H"
#include "particleRelations.H"
#include "sphDictionaryChecks.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactBarrier::contactBarrier
(
    const dictionary& dict,
    const bool variableH,
    const scalar rhoRef,
    const scalar cRef,
    const label dim
)
:
    fraction_(sphDict::getInRangeOrDefault(dict, "wallBarrier", 0.25, 0, 1)),
    K_(sqr(cRef)),
    variableH_(variableH),
    rhoRef_(rhoRef),
    dim_(dim)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::scalar Foam::contactBarrier::inverseOmega
(
    const scalar y,
    const scalar r0
) const
{
    if (y >= r0)
    {
        return GREAT;
    }
    // omega^2 = phi''(y) = K (2 r0^2/y^4 + 4 s r0/y^3)
    const scalar s = r0/y - 1;
    return 1/std::sqrt(K_*(2*r0*r0/(y*y*y*y) + 4*s*r0/(y*y*y)));
}


inline Foam::scalar Foam::contactBarrier::reach
(
    const sphCloud& cloud,
    const label i
) const
{
    const scalar h =
        variableH_
      ? particleRelations::hFromDensity(cloud.hConstant(i), rhoRef_, dim_)
      : cloud.smoothingLength[i];
    return fraction_*h;
}


Foam::scalar Foam::contactBarrier::addAcceleration
(
    const sphCloud& cloud,
    const wallContacts& contacts,
    vectorField& accel
) const
{
    if (!active() || contacts.empty())
    {
        return 0;
    }
    scalar energy = 0;
    const label n = contacts.offsets.size() - 1;   // the local particles
    for (label i = 0; i < n; ++i)
    {
        const label first = contacts.offsets[i];
        const label last = contacts.offsets[i + 1];
        if (first == last)
        {
            continue;
        }
        const scalar r0 = reach(cloud, i);
        for (label c = first; c < last; ++c)
        {
            const scalar y = distance(contacts.distance[c], r0);
            if (y < r0)
            {
                // phi = K s^2, s = r0/y - 1; -dphi/dy = 2 K s r0/y^2
                const scalar s = r0/y - 1;
                energy += cloud.mass[i]*K_*s*s;
                accel[i] += (2*K_*s*r0/(y*y))*contacts.normal[c];
            }
        }
    }
    return energy;
}


Foam::scalar Foam::contactBarrier::energy
(
    const sphCloud& cloud,
    const wallContacts& contacts
) const
{
    vectorField scratch(cloud.size(), Zero);
    return addAcceleration(cloud, contacts, scratch);
}


Foam::scalar Foam::contactBarrier::timeScale
(
    const sphCloud& cloud,
    const wallContacts& contacts,
    const scalar maxCo
) const
{
    scalar dt = GREAT;
    if (!active() || contacts.empty())
    {
        return dt;
    }
    const label n = contacts.offsets.size() - 1;   // the local particles
    for (label i = 0; i < n; ++i)
    {
        const label first = contacts.offsets[i];
        const label last = contacts.offsets[i + 1];
        if (first == last)
        {
            continue;
        }
        const scalar r0 = reach(cloud, i);
        const vector& v = cloud.velocity[i];

        // The particle's own CFL step bounds how far it goes in the step
        // (the step is at most that)
        const scalar dtParticle =
            maxCo*cloud.smoothingLength[i]/max(cloud.soundSpeed[i] + mag(v), VSMALL);
        for (label c = first; c < last; ++c)
        {
            const scalar closing = -min(v & contacts.normal[c], scalar(0));
            const scalar y0 = contacts.distance[c];

            // The stable step maxCo/omega at the depth a step dt reaches,
            // so that a particle entering the barrier's range during the
            // step is counted
            auto stableStep = [&](const scalar step)
            {
                return maxCo*inverseOmega(distance(y0 - closing*step, r0), r0);
            };

            // The largest step that is stable at the depth it reaches: the
            // root of stableStep(step) = step, stableStep falling with the
            // step, bisected between the bound at the particle's CFL step
            // (which holds) and that step.  (The bound at the CFL step
            // alone collapses the step for a particle a little more than
            // its CFL move from the barrier, there for as long as it takes
            // to cross that gap at steps that move it almost nothing.)
            scalar step = stableStep(dtParticle);
            if (step < dtParticle && closing > 0)
            {
                scalar above = dtParticle;
                for (label iter = 0; iter < 60 && above - step > 1e-3*step; ++iter)
                {
                    const scalar mid = 0.5*(step + above);
                    if (stableStep(mid) >= mid)
                    {
                        step = mid;
                    }
                    else
                    {
                        above = mid;
                    }
                }
            }
            dt = min(dt, step/maxCo);
        }
    }
    return dt;
}


// ************************************************************************* //
