/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    Bed friction (sphFriction): a uniform flow on a periodic line decays
    as the exact solution u0/(1 + k u0 t) of du/dt = -k|u|u (Manning and
    Chezy), and the friction work is the kinetic energy lost, to
    round-off; over a sloshing basin the budget energy + friction work
    closes with the drift second order in dt, and the work never
    decreases; no friction and type none step alike, bit for bit; and the
    wrong uses of friction are fatal.

\*---------------------------------------------------------------------------*/

#include "modelHelpers.H"
#include <functional>

using namespace Foam;
using namespace vhSPHTest;

namespace
{

std::string frictionProps
(
    const label dim,
    const std::string& friction,
    const std::string& extra = ""
)
{
    return
        "nDimensions " + std::to_string(dim) + "; kernel cubicSpline;"
        " smoothingLength variable; hRatio 1.3;"
        " density { tolerance 1e-15; maxIterations 60; }"
        " equationOfState { type shallowWater; rhoW 1000; }"
        " friction { " + friction + " }" + extra;
}

} // End anonymous namespace


TEST_CASE("friction: a uniform flow decays as the exact solution, its work the kinetic energy lost", "[friction]")
{
    // A periodic line of depth 0.2 m moving at 1.5 m/s: no pressure force,
    // so du/dt = -k|u|u alone, k = g n^2/d^(4/3) or g/(C^2 d)
    const scalar g = 9.81, d = 0.2, u0 = 1.5;
    for
    (
        const std::pair<std::string, std::function<scalar(scalar)>>& law :
        {
            std::make_pair
            (
                std::string("type manning; n 0.04;"),
                std::function<scalar(scalar)>
                ([g](scalar h) { return g*sqr(0.04)/std::pow(h, 4.0/3.0); })
            ),
            std::make_pair
            (
                std::string("type chezy; C 15;"),
                std::function<scalar(scalar)>
                ([g](scalar h) { return g/(sqr(15.0)*h); })
            )
        }
    )
    {
        testModel tm
        (
            frictionProps(1, law.first, " periodic { x 1; }"),
            "", vector(0, 0, -g),
            boundBox(point(0, -1, -1), point(1, 1, 1))
        );
        fillLattice(tm.cloud(), 1, labelVector(40, 1, 1), 0.025, 1000*d);
        for (vector& v : tm.cloud().velocity) v = vector(u0, 0, 0);
        tm().initialise();
        const sphModel::totals t0 = tm().computeTotals();
        const scalar depth = tm().cloud().density[0]/1000;
        const scalar k = law.second(depth);      // of the SPH depth
        const scalar dt = 0.02;
        scalar worstU = 0, worstW = 0;
        for (label n = 1; n <= 50; ++n)
        {
            tm().step(dt);
            const scalar exact = u0/(1 + k*u0*n*dt);
            for (const vector& v : tm().cloud().velocity)
            {
                worstU = max(worstU, mag(v.x() - exact)/exact);
            }
            const sphModel::totals t = tm().computeTotals();
            worstW = max(worstW, mag(t0.kinetic - t.kinetic - t.frictionWork)/t0.kinetic);
        }
        WARN(law.first.c_str() << " k u0 = " << k*u0 << "/s, 1 s in steps of 0.02:"
            " largest relative error of u " << worstU << "; kinetic energy lost"
            " minus the friction work, of the kinetic energy " << worstW);
        CHECK(worstU < 1e-12);
        CHECK(worstW < 1e-12);
        CHECK(tm().computeTotals().frictionWork > 0.3*t0.kinetic);
    }
}


TEST_CASE("friction: the energy budget closes with the friction work, drift second order in dt", "[friction][conservation]")
{
    // Water of uniform depth over a slope in a 1-D basin between mirror
    // walls: it sloshes, and friction takes a part of the energy
    auto drift = [](const std::string& friction, const scalar co, scalar& work, bool& monotone)
    {
        testModel tm
        (
            frictionProps(1, friction, " bed { type plane; gradient (0.05 0 0); }"),
            "left { type plane; point (0 0 0); normal (1 0 0); boundary mirror; }"
            " right { type plane; point (2 0 0); normal (-1 0 0); boundary mirror; }",
            vector(0, 0, -9.81),
            boundBox(point(-0.1, -1, -1), point(2.1, 1, 1))
        );
        fillLattice(tm.cloud(), 1, labelVector(80, 1, 1), 0.025, 100);
        tm().initialise();
        const sphModel::totals t0 = tm().computeTotals();
        const scalar dt = tm().stableDeltaT(co);
        scalar worst = 0, t = 0, last = 0;
        monotone = true;
        for (label n = 0; n < label(0.5/dt); ++n)
        {
            tm().step(dt);
            t += dt;
            const sphModel::totals tn = tm().computeTotals();
            worst = max(worst, mag(tn.energy() + tn.dissipated - t0.energy()));
            monotone = monotone && tn.frictionWork >= last && tn.dissipated == tn.frictionWork;
            last = tn.frictionWork;
        }
        work = last;
        return worst;
    };
    const std::string manning("type manning; n 0.05;");
    scalar w0, w1, w2, wNone;
    bool m0, m1, m2, mNone;
    const scalar e0 = drift(manning, 0.3, w0, m0);
    const scalar e1 = drift(manning, 0.15, w1, m1);
    const scalar e2 = drift(manning, 0.075, w2, m2);
    const scalar eNone = drift("type none;", 0.3, wNone, mNone);
    WARN("1-D basin over a slope, depth 0.1 m, Manning n 0.05, about 0.5 s: largest"
        " |E + W - E0| at maxCo 0.3, 0.15, 0.075 (fixed steps): " << e0 << ", "
        << e1 << ", " << e2 << " (orders " << std::log2(e0/e1) << ", "
        << std::log2(e1/e2) << "), without friction " << eNone << " at 0.3;"
        " friction work W " << w0 << ", " << w1 << ", " << w2);
    CHECK(e0 < 2*eNone);
    CHECK(e0 < 1e-2*w0);
    CHECK(std::log2(e0/e1) > 1.7);
    CHECK(std::log2(e1/e2) > 1.7);
    CHECK(m0);
    CHECK(m1);
    CHECK(m2);
}


TEST_CASE("friction: none steps as no friction entry, bit for bit", "[friction]")
{
    auto run = [](const std::string& props)
    {
        testModel tm(props, "", vector(0, 0, -9.81), boundBox(point(0, 0, -1), point(1, 1, 1)));
        fillLattice(tm.cloud(), 2, labelVector(12, 12, 1), 0.05, 300, 0.2);
        tm().initialise();
        for (label n = 0; n < 20; ++n) tm().step(tm().stableDeltaT(0.3));
        return vectorField(tm().cloud().velocity);
    };
    const std::string base =
        "nDimensions 2; kernel cubicSpline; hRatio 1.3;"
        " equationOfState { type shallowWater; rhoW 1000; }"
        " periodic { x 1; y 1; }";
    const vectorField a(run(base)), b(run(base + " friction { type none; }"));
    REQUIRE(a.size() == b.size());
    label differ = 0;
    forAll(a, i)
    {
        if (a[i] != b[i]) ++differ;
    }
    CHECK(differ == 0);
}


TEST_CASE("friction is for shallow water, with n >= 0 and C > 0", "[friction][input]")
{
    CHECK_THROWS
    (
        testModel
        (
            "nDimensions 2; equationOfState { type tait; rho0 1000; c0 10; gamma 7; }"
            " friction { type manning; n 0.03; }"
        )
    );
    CHECK_THROWS(testModel(frictionProps(2, "type manning; n -0.01;")));
    CHECK_THROWS(testModel(frictionProps(2, "type manning;")));
    CHECK_THROWS(testModel(frictionProps(2, "type manning; n 0.03; C 1;")));
    CHECK_THROWS(testModel(frictionProps(2, "type chezy; C 0;")));
    CHECK_THROWS(testModel(frictionProps(2, "type chezy; C -3;")));
    CHECK_THROWS(testModel(frictionProps(2, "type darcy; f 0.02;")));
    CHECK_THROWS(testModel(frictionProps(2, "type manning; n { type raster; file \"/nonexistent/n.asc\"; }")));
    CHECK_NOTHROW(testModel(frictionProps(2, "type manning; n 0;")));
    CHECK_NOTHROW(testModel(frictionProps(2, "type chezy; C 40;")));
}


// ************************************************************************* //
