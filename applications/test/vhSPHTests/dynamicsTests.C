/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    The density solution (Newton-Raphson from the guess (57), rho h^d
    constant, lattice and near-wall densities), conservation (linear and
    angular momentum to round-off, energy second order in dt), viscosity
    (the dissipative potential: T_vis = d pi_dis/d v, no dissipation in
    rigid rotation, energy never rises, the budget, the decay rate nu k^2 of
    a shear wave) and results independent of the number of threads.

\*---------------------------------------------------------------------------*/

#include "modelHelpers.H"
#include "particleLattice.H"
#include "mathematicalConstants.H"
#include <omp.h>
#include "packedVectors.H"
#include <cstring>

using namespace Foam;
using namespace vhSPHTest;

namespace
{

std::string swProps
(
    const label dim,
    const std::string& extra = "",
    const word& kernel = "cubicSpline"
)
{
    return
        "nDimensions " + std::to_string(dim) + "; kernel " + kernel + ";"
        " smoothingLength variable; hRatio 1.3;"
        " density { tolerance 1e-12; maxIterations 30; }"
        " equationOfState { type shallowWater; rhoW 1000; }" + extra;
}

//- Random velocities of amplitude a (in the first dim directions)
void randomVelocities(sphCloud& cloud, const label dim, const scalar a, const label seed)
{
    Random rnd(seed);
    forAll(cloud.velocity, i)
    {
        for (label k = 0; k < dim; ++k)
        {
            cloud.velocity[i][k] = a*(2*rnd.sample01<scalar>() - 1);
        }
    }
}

scalar momentumScale(const sphCloud& c)
{
    scalar s = 0;
    forAll(c.mass, i) s += c.mass[i]*mag(c.velocity[i]);
    return s;
}

} // End anonymous namespace


TEST_CASE("Newton-Raphson converges in a few iterations from the guess (57)", "[density]")
{
    // A dam of 20 x 10 particles against a wall, periodic sides, released
    testModel tm
    (
        swProps(2, " periodic { y (0 0.5); }"),
        "back { type plane; point (0 0 0); normal (1 0 0); }"
    );
    fillLattice(tm.cloud(), 2, labelVector(20, 10, 1), 0.05, 1000);
    tm().initialise();
    INFO("initial solution: mean iterations " << tm().statistics().meanIterations);
    CHECK(tm().statistics().density.nUnconverged == 0);

    scalar sumMean = 0, worstConstancy = 0;
    label maxIter = 0, steps = 0;
    for (label step = 0; step < 200; ++step)
    {
        tm().step(tm().stableDeltaT(0.3));
        const sphModel::stepStatistics& st = tm().statistics();
        CHECK(st.density.nUnconverged == 0);
        sumMean += st.meanIterations;
        maxIter = max(maxIter, st.density.maxIterations);
        ++steps;

        const sphCloud& c = tm.cloud();
        forAll(c.density, i)
        {
            const scalar constancy =
                mag(c.density[i]*sqr(c.smoothingLength[i])/c.hConstant(i) - 1);
            worstConstancy = max(worstConstancy, constancy);
        }
    }
    const scalar meanIterations = sumMean/steps;
    WARN("Newton-Raphson on a moving dam (tolerance 1e-12): mean iterations per"
        " particle and step " << meanIterations << ", max " << maxIter
        << "; max |rho h^2/C - 1| = " << worstConstancy);
    CHECK(meanIterations < 2.5);
    CHECK(maxIter <= 6);
    CHECK(worstConstancy < 1e-12);

    // The front did move
    scalar xMax = 0;
    forAll(tm.cloud().position, i) xMax = max(xMax, tm.cloud().position[i].x());
    CHECK(xMax > 1.2);
}


TEST_CASE("a uniform lattice gives the prescribed density, and near a wall within 1%", "[density]")
{
    // Near a wall the lattice sum differs from the kernel's integral by the
    // midpoint rule's end correction, O((dx/h)^2): within 1% for the cubic
    // spline from hRatio 2, and falling with hRatio for every kernel
    const scalar dx = 0.02, rho0 = 1000;
    HashTable<scalarList> wallError;
    for (const scalar hRatio : {1.3, 1.6, 2.0})
    for (const word& kernel : kernelNames())
    {
        autoPtr<sphKernel> k = sphKernel::New(kernel, 2);
        const particleLattice lattice(2, particleLattice::type::square, dx, Zero);
        const scalar m = lattice.calibratedMass(*k, hRatio, rho0);
        const std::string hr = " hRatio " + std::to_string(hRatio) + ";";

        // Periodic in both directions: every particle is interior
        {
            testModel tm(swProps(2, hr + " periodic { x (0 0.4); y (0 0.4); }", kernel));
            fillLattice(tm.cloud(), 2, labelVector(20, 20, 1), dx, rho0);
            tm.cloud().mass = m;
            tm.cloud().density = 1.05*rho0;     // a poor guess
            tm().initialise();
            scalar worst = 0;
            forAll(tm.cloud().density, i)
            {
                worst = max(worst, mag(tm.cloud().density[i]/rho0 - 1));
            }
            INFO(kernel << ": interior density error " << worst);
            CHECK(worst < 1e-10);
        }

        // A wall at x = 0 (exact gamma, and the paper's fit for the cubic
        // spline), periodic in y
        for (const word& wc : {word("exact"), word("paperFit")})
        {
            if (wc == "paperFit" && kernel != "cubicSpline") continue;
            testModel tm
            (
                swProps(2, hr + " wallCorrection " + wc + "; periodic { y (0 0.4); }", kernel),
                "back { type plane; point (0 0 0); normal (1 0 0); }"
            );
            fillLattice(tm.cloud(), 2, labelVector(20, 20, 1), dx, rho0);
            tm.cloud().mass = m;
            tm().initialise();
            scalar worst = 0;
            forAll(tm.cloud().density, i)
            {
                if (tm.cloud().position[i].x() < 0.2)
                {
                    worst = max(worst, mag(tm.cloud().density[i]/rho0 - 1));
                }
            }
            WARN(kernel << ", hRatio " << hRatio << ", wallCorrection " << wc
                << ": largest density error near a plane wall " << worst);
            if (wc == "exact")
            {
                wallError(kernel).append(worst);
                if (kernel == "cubicSpline" && hRatio == 2.0)
                {
                    CHECK(worst < 0.01);
                }
            }
        }
    }
    forAllConstIters(wallError, iter)
    {
        const scalarList& e = iter.val();
        INFO(iter.key() << " near-wall errors at hRatio 1.3, 1.6, 2: " << e[0] << " " << e[1] << " " << e[2]);
        CHECK(e[1] < e[0]);
        CHECK(e[2] < e[1]);
    }
}


TEST_CASE("linear momentum is conserved to round-off in a periodic box", "[conservation]")
{
    testModel tm(swProps(2, " periodic { x (0 0.5); y (0 0.5); }"));
    fillLattice(tm.cloud(), 2, labelVector(20, 20, 1), 0.025, 1000, 0.2);
    randomVelocities(tm.cloud(), 2, 0.5, 7);
    tm().initialise();
    const vector P0 = tm().computeTotals().momentum;
    const scalar scale = momentumScale(tm.cloud());
    scalar worst = 0;
    for (label step = 0; step < 1000; ++step)
    {
        tm().step(tm().stableDeltaT(0.3));
        worst = max(worst, mag(tm().computeTotals().momentum - P0)/scale);
    }
    WARN("periodic box, 1000 steps: max |P - P0|/sum m|v| = " << worst);
    CHECK(worst < 1e-12);
}


TEST_CASE("angular momentum of a free cloud is conserved to round-off", "[conservation]")
{
    // A spinning, spreading disc of water without walls
    testModel tm(swProps(2));
    fillLattice(tm.cloud(), 2, labelVector(24, 24, 1), 0.05, 1000, 0.0, 1, point(-0.6, -0.6, 0));
    sphCloud& c = tm.cloud();
    DynamicList<label> keep;
    forAll(c.position, i)
    {
        if (mag(c.position[i]) < 0.55) keep.append(i);
    }
    c.reorder(keep);
    forAll(c.position, i)
    {
        c.id[i] = i;
        const point& x = c.position[i];
        c.velocity[i] = vector(-x.y(), x.x(), 0)*2.0;   // rigid rotation 2 rad/s
    }
    tm().initialise();
    const sphModel::totals t0 = tm().computeTotals();
    scalar scale = 0;
    forAll(c.position, i) scale += c.mass[i]*mag(c.position[i])*mag(c.velocity[i]);
    scalar worstL = 0, worstP = 0;
    for (label step = 0; step < 300; ++step)
    {
        tm().step(tm().stableDeltaT(0.3));
        const sphModel::totals t = tm().computeTotals();
        worstL = max(worstL, mag(t.angularMomentum - t0.angularMomentum)/scale);
        worstP = max(worstP, mag(t.momentum - t0.momentum)/momentumScale(c));
    }
    WARN("free spinning disc, 300 steps: max |L - L0|/sum m|x||v| = " << worstL
        << ", max |P - P0|/sum m|v| = " << worstP);
    // Round-off of the positions x += dt v accumulates over the steps
    CHECK(worstL < 1e-10);
    CHECK(worstP < 1e-12);
}


TEST_CASE("energy drift is small and second order in the time step", "[conservation]")
{
    // A dam break: 40 x 20 particles, a symmetry plane behind, periodic sides
    auto drift = [](const scalar co, scalar& relToKinetic, const bool adaptive)
    {
        testModel tm
        (
            swProps(2, " periodic { y (0 0.5); }"),
            "back { type symmetryPlane; point (0 0 0); normal (1 0 0); }"
        );
        fillLattice(tm.cloud(), 2, labelVector(40, 20, 1), 0.025, 1000);
        tm().initialise();
        const sphModel::totals t0 = tm().computeTotals();
        // a fixed step (the CFL step of the start, which stays stable as
        // the fluid spreads), so that halving maxCo halves every step
        const scalar dt0 = tm().stableDeltaT(co);
        scalar worst = 0, kinetic = 0, t = 0;
        while (t < 0.3 - 1e-12)
        {
            const scalar dt = adaptive ? tm().stableDeltaT(co) : dt0;
            tm().step(dt);
            t += dt;
            const sphModel::totals t = tm().computeTotals();
            worst = max(worst, mag(t.energy() - t0.energy()));
            kinetic = max(kinetic, t.kinetic);
        }
        relToKinetic = worst/kinetic;
        return worst/mag(t0.energy());
    };
    scalar k0, k1, k2, k3;
    const scalar e0 = drift(0.3, k0, true);
    const scalar e1 = drift(0.3, k1, false);
    const scalar e2 = drift(0.15, k2, false);
    const scalar e3 = drift(0.075, k3, false);
    WARN("dam break, energy drift over 0.3 s relative to E0 (and to the largest"
        " kinetic energy): CFL step at maxCo 0.3: " << e0 << " (" << k0 << ");"
        " fixed steps at maxCo 0.3: " << e1 << " (" << k1 << "), 0.15: " << e2
        << " (" << k2 << "), 0.075: " << e3 << " (" << k3 << "); observed orders "
        << std::log2(e1/e2) << ", " << std::log2(e2/e3));
    CHECK(e0 < 1e-4);
    CHECK(std::log2(e1/e2) > 1.7);
    CHECK(std::log2(e2/e3) > 1.7);
}


TEST_CASE("viscous forces are the velocity gradient of the dissipative potential", "[viscosity]")
{
    for (const label dim : {2, 3})
    {
        // with mirror ghosts at a plane, so that their viscous terms count
        testModel tm
        (
            swProps(dim),
            "side { type plane; point (0 0 0); normal (1 0 0); boundary mirror; }"
        );
        fillLattice
        (
            tm.cloud(), dim,
            dim == 2 ? labelVector(10, 10, 1) : labelVector(5, 5, 5),
            0.05, 1000, 0.2
        );
        randomVelocities(tm.cloud(), dim, 1.0, 3);
        tm().initialise();
        sphCloud& c = tm.cloud();
        const scalar nu = 0.01;

        vectorField a(c.size(), Zero);
        const scalar rate = tm().interactions().newtonianViscosity(c, tm().search(), tm().ghosts(), nu, c.velocity, a);
        const vectorField Tvis(-c.mass*a);

        // 2 pi_dis = sum v . T_vis (quadratic), and >= 0
        const scalar pi0 = tm().interactions().dissipativePotential(c, tm().search(), tm().ghosts(), nu, c.velocity);
        scalar vT = 0;
        forAll(c.velocity, i) vT += c.velocity[i] & Tvis[i];
        CHECK(rate >= 0);
        CHECK(mag(rate - 2*pi0) < 1e-12*rate);
        CHECK(mag(vT - 2*pi0) < 1e-10*rate);

        scalar maxT = 0;
        forAll(Tvis, i) maxT = max(maxT, mag(Tvis[i]));
        scalar worst = 0;
        for (const label i : {0, 7, 33, 60})
        {
            for (label k = 0; k < dim; ++k)
            {
                const scalar dv = 1e-6;
                vectorField U(c.velocity);
                U[i][k] += dv;
                const scalar piPlus = tm().interactions().dissipativePotential(c, tm().search(), tm().ghosts(), nu, U);
                U[i][k] -= 2*dv;
                const scalar piMinus = tm().interactions().dissipativePotential(c, tm().search(), tm().ghosts(), nu, U);
                const scalar fd = (piPlus - piMinus)/(2*dv);
                worst = max(worst, mag(fd - Tvis[i][k])/maxT);
            }
        }
        WARN(dim << "-D: max |d pi_dis/dv - T_vis|/max|T_vis| = " << worst);
        CHECK(worst < 1e-6);

        // Rigid motion (translation + rotation about z) of a free cloud
        // dissipates nothing (the mirror wall above is at rest, so there
        // it does)
        testModel free(swProps(dim));
        fillLattice
        (
            free.cloud(), dim,
            dim == 2 ? labelVector(10, 10, 1) : labelVector(5, 5, 5),
            0.05, 1000, 0.2
        );
        free().initialise();
        const sphCloud& fc = free.cloud();
        vectorField rigid(fc.size());
        forAll(rigid, i)
        {
            const point& x = fc.position[i];
            rigid[i] = vector(0.3 - 0.7*x.y(), -0.1 + 0.7*x.x(), 0);
        }
        const scalar piRigid = free().interactions().dissipativePotential(fc, free().search(), free().ghosts(), nu, rigid);
        INFO("rigid motion dissipative potential " << piRigid << " against " << pi0);
        CHECK(piRigid < 1e-20*pi0 + 1e-25);
    }
}


TEST_CASE("a shear wave decays at the rate nu k^2; energy never rises and the budget balances", "[viscosity]")
{
    const scalar nu = 0.01;
    const scalar L = 1, U0 = 0.05;
    const scalar k = constant::mathematical::twoPi/L;
    // A soft fluid (g = 0.01, c = 0.1 m/s): a particle lattice resists
    // shear with a stiffness of the order of the pressure (rows sliding past
    // each other change the kernel sums), which would add an elastic
    // oscillation to the viscous decay of a stiff one
    testModel tm
    (
        swProps(2, " periodic { x (0 1); y (0 1); } dissipation { type newtonian; nu 0.01; }"),
        "",
        vector(0, 0, -0.01)
    );
    fillLattice(tm.cloud(), 2, labelVector(32, 32, 1), L/32, 1000);
    sphCloud& c = tm.cloud();
    forAll(c.position, i)
    {
        c.velocity[i] = vector(U0*std::sin(k*c.position[i].y()), 0, 0);
    }
    tm().initialise();

    auto amplitude = [&]()
    {
        scalar s = 0, m = 0;
        forAll(c.position, i)
        {
            s += c.mass[i]*c.velocity[i].x()*std::sin(k*c.position[i].y());
            m += c.mass[i];
        }
        return 2*s/m;
    };

    const sphModel::totals t0 = tm().computeTotals();
    const scalar A0 = amplitude();
    scalar t = 0, Eprev = t0.energy(), worstRise = 0;
    DynamicList<scalar> ts, logA;
    while (t < 1.0 - 1e-12)
    {
        const scalar dt = min(tm().stableDeltaT(0.3), 1.0 - t);
        tm().step(dt);
        t += dt;
        const scalar E = tm().computeTotals().energy();
        worstRise = max(worstRise, (E - Eprev)/t0.kinetic);
        Eprev = E;
        ts.append(t);
        logA.append(std::log(amplitude()/A0));
    }
    // Least-squares slope of log A against t
    scalar st = 0, sa = 0, stt = 0, sta = 0;
    forAll(ts, i) { st += ts[i]; sa += logA[i]; stt += ts[i]*ts[i]; sta += ts[i]*logA[i]; }
    const label n = ts.size();
    const scalar rate = -(n*sta - st*sa)/(n*stt - st*st);
    const sphModel::totals t1 = tm().computeTotals();
    const scalar budget = mag(t1.energy() + t1.dissipated - t0.energy())/t1.dissipated;
    WARN("shear wave: decay rate " << rate << " against nu k^2 = " << nu*k*k
        << " (relative error " << rate/(nu*k*k) - 1 << "); largest energy rise in a"
        << " step " << worstRise << " of the kinetic energy; budget error "
        << budget << " of the dissipated energy " << t1.dissipated);
    CHECK(mag(rate/(nu*k*k) - 1) < 0.05);
    CHECK(worstRise <= 1e-12);
    CHECK(budget < 1e-2);
}


TEST_CASE("results do not depend on the number of threads", "[threads]")
{
    auto run = [](const int threads)
    {
        omp_set_num_threads(threads);
        testModel tm
        (
            swProps(2, " periodic { y (0 0.5); } dissipation { type artificialViscosity; alpha 0.1; }"),
            "back { type plane; point (0 0 0); normal (1 0 0); }"
        );
        fillLattice(tm.cloud(), 2, labelVector(40, 20, 1), 0.025, 1000, 0.1);
        tm().initialise();
        for (label step = 0; step < 60; ++step)
        {
            tm().step(tm().stableDeltaT(0.3));
        }
        return tm.cloud();
    };
    const int maxThreads = omp_get_max_threads();
    const sphCloud one = run(1);
    const sphCloud many = run(max(2, maxThreads));
    omp_set_num_threads(maxThreads);
    label differ = 0;
    forAll(one.position, i)
    {
        if
        (
            one.position[i] != many.position[i]
         || one.velocity[i] != many.velocity[i]
         || one.density[i] != many.density[i]
        )
        {
            ++differ;
        }
    }
    WARN("1 thread against " << max(2, maxThreads) << ": " << differ
        << " of " << one.size() << " particles differ in any bit");
    CHECK(differ == 0);
}


TEST_CASE("kept neighbour lists give the results of lists built every step", "[threads][lists]")
{
    // Verlet lists (neighbourSkin) are filtered each step to the pairs and
    // the order of a fresh build, so the results are bitwise those of
    // lists built every step, with any number of threads; here with a
    // periodic direction, a symmetry plane, a mirror wall (ghosts) and
    // the particles re-sorted every 7 steps
    struct result
    {
        sphCloud cloud;
        label builds;
        label updates;
        label ghosts;
    };
    auto run = [](const scalar skin, const int threads)
    {
        omp_set_num_threads(threads);
        testModel tm
        (
            swProps
            (
                2,
                " periodic { y (0 0.5); } reorderInterval 7; neighbourSkin "
              + std::to_string(skin)
              + "; dissipation { type artificialViscosity; alpha 0.1; }"
            ),
            "back { type plane; point (0 0 0); normal (1 0 0); }"
            " front { type plane; point (1.1 0 0); normal (-1 0 0); boundary mirror; }"
        );
        fillLattice(tm.cloud(), 2, labelVector(40, 20, 1), 0.025, 1000, 0.1);
        tm().setDomain(boundBox(point(-0.2, -0.1, -1), point(1.3, 0.6, 1)));
        tm().initialise();
        for (label step = 0; step < 80; ++step)
        {
            tm().step(tm().stableDeltaT(0.3));
        }
        return result
        {
            tm.cloud(), tm().times().listBuilds, tm().times().listUpdates,
            tm().ghosts().size()
        };
    };
    const int maxThreads = omp_get_max_threads();
    const result fresh = run(0, 1);
    const result kept = run(0.2, max(2, maxThreads));
    const result keptOne = run(0.2, 1);
    omp_set_num_threads(maxThreads);
    auto differ = [](const sphCloud& a, const sphCloud& b)
    {
        label count = 0;
        forAll(a.position, i)
        {
            count +=
                a.position[i] != b.position[i]
             || a.velocity[i] != b.velocity[i]
             || a.density[i] != b.density[i]
             || a.smoothingLength[i] != b.smoothingLength[i]
             || a.acceleration[i] != b.acceleration[i];
        }
        return count;
    };
    WARN
    (
        "lists built " << fresh.builds << " times in " << fresh.updates
     << " updates without a skin, " << kept.builds << " in " << kept.updates
     << " with skin 0.2; mirror ghosts at the end " << fresh.ghosts << " and "
     << kept.ghosts << "; particles differing in any bit: "
     << differ(fresh.cloud, kept.cloud) << " (kept, " << max(2, maxThreads)
     << " threads), " << differ(fresh.cloud, keptOne.cloud) << " (kept, 1 thread)"
    );
    CHECK(fresh.builds == fresh.updates);
    CHECK(fresh.ghosts > 0);
    CHECK(kept.builds < kept.updates/2);
    CHECK(kept.cloud.size() == fresh.cloud.size());
    CHECK(differ(fresh.cloud, kept.cloud) == 0);
    CHECK(differ(fresh.cloud, keptOne.cloud) == 0);
}


TEST_CASE("results do not depend on the storage order (the carried fields)", "[registry]")
{
    // Reordering moves only the fields the registry marks carried; the
    // rest are solved again each step.  If a field the step needs were not
    // carried, reordering every step, or starting from a shuffled cloud,
    // would change the result
    auto run = [](const label reorderInterval, const bool shuffle)
    {
        testModel tm
        (
            swProps
            (
                2,
                " periodic { y (0 0.5); } reorderInterval "
              + std::to_string(reorderInterval)
              + "; dissipation { type artificialViscosity; alpha 0.1; }"
            ),
            "back { type plane; point (0 0 0); normal (1 0 0); }"
            " front { type plane; point (1.2 0 0); normal (-1 0 0); boundary mirror; }"
        );
        fillLattice(tm.cloud(), 2, labelVector(40, 20, 1), 0.025, 1000, 0.1);
        if (shuffle)
        {
            labelList order(identity(tm.cloud().size()));
            Random rnd(99);
            forAll(order, i)
            {
                std::swap(order[i], order[i + rnd.position<label>(0, order.size() - 1 - i)]);
            }
            tm.cloud().reorder(order);
        }
        tm().initialise();
        for (label step = 0; step < 40; ++step)
        {
            tm().step(tm().stableDeltaT(0.3));
        }
        // back in id order
        sphCloud c(tm.cloud());
        labelList byId(c.size());
        forAll(c.id, i) byId[c.id[i]] = i;
        c.reorder(byId);
        return c;
    };
    const sphCloud never = run(0, false);
    const sphCloud every = run(1, false);
    const sphCloud shuffled = run(0, true);
    label differ = 0;
    for (const sphCloud* other : {&every, &shuffled})
    {
        forAll(never.position, i)
        {
            if
            (
                never.position[i] != other->position[i]
             || never.velocity[i] != other->velocity[i]
             || never.acceleration[i] != other->acceleration[i]
             || never.density[i] != other->density[i]
             || never.smoothingLength[i] != other->smoothingLength[i]
             || never.densityRate[i] != other->densityRate[i]
            )
            {
                ++differ;
            }
        }
    }
    WARN("reordered every step / shuffled against never reordered: " << differ
        << " of " << 2*never.size() << " particle states differ in any bit");
    CHECK(differ == 0);
}


// ************************************************************************* //


TEST_CASE("the pair viscosity in the force loop equals the separate loop", "[viscosity]")
{
    testModel tm
    (
        swProps(2, " periodic { y (0 0.5); }"),
        "back { type plane; point (0 0 0); normal (1 0 0); boundary mirror; }"
    );
    fillLattice(tm.cloud(), 2, labelVector(20, 20, 1), 0.025, 1000, 0.2);
    randomVelocities(tm.cloud(), 2, 1.0, 5);
    tm().initialise();
    sphCloud& c = tm.cloud();

    for (const bool signal : {false, true})
    {
    pairViscosity av;
    av.alpha = signal ? 1 : 0.3;
    av.beta = signal ? 2 : 0.5;
    av.signalVelocity = signal;
    vectorField aFused(c.size());
    scalarField rateFused(c.size());
    const scalar pFused = tm().interactions().internalForces
    (
        c, tm().search(), tm().ghosts(), tm().contacts(), tm().correction(),
        aFused, rateFused, scalarList(), av
    );

    vectorField aSplit(c.size());
    scalarField rateSplit(c.size());
    tm().interactions().internalForces
    (
        c, tm().search(), tm().ghosts(), tm().contacts(), tm().correction(),
        aSplit, rateSplit, scalarList()
    );
    const scalar pSplit = tm().interactions().artificialViscosity
    (
        c, tm().search(), tm().ghosts(), av, c.velocity, aSplit
    );

    scalar worst = 0, scale = 0;
    forAll(aFused, i)
    {
        worst = max(worst, mag(aFused[i] - aSplit[i]));
        scale = max(scale, mag(aSplit[i]));
    }
    INFO((signal ? "signal velocity" : "Monaghan 1992") << ": fused " << pFused << " split " << pSplit);
    CHECK(pSplit > 0);
    CHECK(mag(pFused - pSplit) < 1e-12*pSplit);
    CHECK(worst < 1e-12*scale);
    }
}


TEST_CASE("the state kept for a fault's write holds the components of the motion and gives the field back bit for bit", "[registry]")
{
    // 2-D: a plane at z = 0.05 and velocities with z -0.0 (held once);
    // a field whose z varies is held whole; 1-D holds x alone
    Random rnd(3);
    const label n = 1001;
    vectorField x(n), v(n), w(n);
    for (label i = 0; i < n; ++i)
    {
        x[i] = vector(rnd.sample01<scalar>(), rnd.sample01<scalar>(), 0.05);
        v[i] = vector(rnd.GaussNormal<scalar>(), 1e-300*rnd.GaussNormal<scalar>(), -0.0);
        w[i] = x[i];
    }
    w[500].z() = 0.05000000000000001;
    auto sameBits = [](const vectorField& a, const vectorField& b)
    {
        return a.size() == b.size()
            && std::memcmp(a.cdata(), b.cdata(), a.size()*sizeof(vector)) == 0;
    };
    packedVectors px, pv, pw, p1;
    px.pack(x, 2);
    pv.pack(v, 2);
    pw.pack(w, 2);
    p1.pack(vectorField(n, vector(0.25, 0, 0)), 1);
    CHECK(px.nHeld() == 2);
    CHECK(pv.nHeld() == 2);
    CHECK(pw.nHeld() == 3);
    CHECK(p1.nHeld() == 1);
    CHECK(px.byteSize() == size_t(2*n)*sizeof(scalar));
    CHECK(sameBits(px.unpacked(), x));
    CHECK(sameBits(pv.unpacked(), v));
    CHECK(sameBits(pw.unpacked(), w));
    CHECK(sameBits(p1.unpacked(), vectorField(n, vector(0.25, 0, 0))));
    // +0.0 where -0.0 was packed: not the same bits, so held whole
    vectorField v2(v);
    v2[7].z() = 0.0;
    packedVectors pv2;
    pv2.pack(v2, 2);
    CHECK(pv2.nHeld() == 3);
    CHECK(sameBits(pv2.unpacked(), v2));
    vectorField back(n);
    pv.unpack(back);
    CHECK(sameBits(back, v));
}
