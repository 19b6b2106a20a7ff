/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    Equations of state (shallowWater, tait, idealGas): p = rho^2 dpi/drho
    and c^2 = dp/drho against central differences (the thermodynamic
    relations the energy budget rests on); the field loops (correct,
    internalEnergy, written once in equationOfStateFields) give the values
    of one density, bit for bit, and the sum in particle order.

\*---------------------------------------------------------------------------*/

#include "testHelpers.H"
#include "equationOfState.H"
#include "scalarField.H"

using namespace Foam;
using namespace vhSPHTest;

TEST_CASE("equations of state: p = rho^2 dpi/drho, c^2 = dp/drho, and their field loops", "[eos]")
{
    const vector g(0, 0, -9.81);
    const std::string models[] =
    {
        "equationOfState { type shallowWater; rhoW 1000; }",
        "equationOfState { type tait; rho0 1000; c0 20; gamma 7; pBackground 50; }",
        "equationOfState { type idealGas; gamma 1.4; p0 1e5; rho0 1.2; }"
    };
    const scalar rho0s[] = {1000, 1000, 1.2};
    for (label k = 0; k < 3; ++k)
    {
        const autoPtr<equationOfState> eos
        (
            equationOfState::New(makeDict(models[k]), g)
        );
        INFO(models[k]);
        const scalar rho0 = rho0s[k];
        CHECK(eos->referenceDensity() == rho0);

        // densities from 0.5 to 1.5 of the reference
        const label n = 41;
        scalarField rho(n), mass(n);
        for (label i = 0; i < n; ++i)
        {
            rho[i] = rho0*(0.5 + scalar(i)/(n - 1));
            mass[i] = 0.01*(1 + i % 3);
        }
        // (differences of pi cancel to the largest pressure's round-off)
        scalar pScale = 0;
        for (label i = 0; i < n; ++i)
        {
            pScale = max(pScale, std::abs(eos->p(rho[i])));
        }
        for (label i = 0; i < n; ++i)
        {
            const scalar r = rho[i];
            const scalar e = 1e-5*r;
            const scalar dpi = (eos->pi(r + e) - eos->pi(r - e))/(2*e);
            const scalar dp = (eos->p(r + e) - eos->p(r - e))/(2*e);
            CHECK(relDiff(eos->p(r), r*r*dpi, pScale) < 1e-8);
            CHECK(relDiff(sqr(eos->c(r)), dp) < 1e-8);
        }

        // the loops: the values of one density, and the sum in order
        scalarField p, c;
        eos->correct(rho, p, c);
        REQUIRE(p.size() == n);
        REQUIRE(c.size() == n);
        label nSame = 0;
        scalar sum = 0;
        for (label i = 0; i < n; ++i)
        {
            nSame += (p[i] == eos->p(rho[i]) && c[i] == eos->c(rho[i]));
            if (i < n - 5)
            {
                sum += mass[i]*eos->pi(rho[i]);
            }
        }
        CHECK(nSame == n);
        CHECK(eos->internalEnergy(mass, rho, n - 5) == sum);
        CHECK(eos->internalEnergy(mass, rho, 0) == 0);
    }
}


// ************************************************************************* //
