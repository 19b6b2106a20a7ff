/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "exactWallCorrection.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(exactWallCorrection, 0);
    addToRunTimeSelectionTable(wallCorrection, exactWallCorrection, dictionary);
}

// Coarse knots of the cumulative integral: eps = k*coarseStep
static constexpr Foam::scalar coarseStep = 0.25;
static constexpr Foam::label nCoarse = 8;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::exactWallCorrection::exactWallCorrection
(
    const dictionary& dict,
    const sphKernel& kernel
)
:
    wallCorrection(),
    kernel_(kernel),
    rule_(20),
    gammaCoarse_(nCoarse + 1)
{
    gammaCoarse_[0] = 0.5;
    for (label k = 0; k < nCoarse; ++k)
    {
        gammaCoarse_[k + 1] =
            gammaCoarse_[k] + integralF(k*coarseStep, (k + 1)*coarseStep);
    }

    tabulate();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::exactWallCorrection::marginal(const scalar s) const
{
    const scalar a = mag(s);
    if (a >= 2)
    {
        return 0;
    }

    const scalar sigma = kernel_.sigma();
    const sphKernel& k = kernel_;

    switch (kernel_.dim())
    {
        case 1:
        {
            return sigma*k.f(a);
        }
        case 2:
        {
            // Along the line at distance a: q = sqrt(a^2 + t^2)
            auto integrand = [&](const scalar t)
            {
                return k.f(sqrt(a*a + t*t));
            };
            const scalar tEnd = sqrt(4 - a*a);
            scalar sum = 0;
            if (a < 1)
            {
                const scalar tKink = sqrt(1 - a*a);
                sum = rule_.integrate(integrand, 0, tKink, 4)
                    + rule_.integrate(integrand, tKink, tEnd, 4);
            }
            else
            {
                sum = rule_.integrate(integrand, 0, tEnd, 4);
            }
            return 2*sigma*sum;
        }
        default:
        {
            auto integrand = [&](const scalar r)
            {
                return k.f(r)*r;
            };
            scalar sum = 0;
            if (a < 1)
            {
                sum = rule_.integrate(integrand, a, 1, 1)
                    + rule_.integrate(integrand, 1, 2, 1);
            }
            else
            {
                sum = rule_.integrate(integrand, a, 2, 1);
            }
            return constant::mathematical::twoPi*sigma*sum;
        }
    }
}


Foam::scalar Foam::exactWallCorrection::integralF
(
    const scalar a,
    const scalar b
) const
{
    if (b <= a)
    {
        return 0;
    }
    auto F = [&](const scalar s) { return marginal(s); };

    // Split at s = 1, where f changes piece
    if (a < 1 && b > 1)
    {
        return rule_.integrate(F, a, 1, 2) + rule_.integrate(F, 1, b, 2);
    }
    return rule_.integrate(F, a, b, 2);
}


void Foam::exactWallCorrection::reference
(
    const scalar eps,
    scalar& gamma,
    scalar& gammaPrime
) const
{
    const scalar a = min(mag(eps), scalar(2));
    label k = label(a/coarseStep);
    if (k > nCoarse) k = nCoarse;

    const scalar g = gammaCoarse_[k] + integralF(k*coarseStep, a);

    gamma = eps < 0 ? 1 - g : g;
    gammaPrime = marginal(a);
}


// ************************************************************************* //
