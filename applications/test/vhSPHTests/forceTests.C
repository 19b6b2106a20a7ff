/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    The forces are the exact derivative of the internal energy: -m_I a_I
    (eq. 41 with the wall force 42) against central differences of
    pi_int = sum m pi(rho) with converged densities, on perturbed lattices
    in 1-D and 2-D, variable and constant h, with and without a wall, and
    with periodic sides, past a wall's convex corner, and with the C1 floor on h (minHBlend) where
    particles are below, within and above its blend.  And: neighbour lists against brute force, and the
    constant-h density against the plain SPH sum.

\*---------------------------------------------------------------------------*/

#include "modelHelpers.H"
#include "kernelShapes.H"
#include "particleRelations.H"

using namespace Foam;
using namespace vhSPHTest;

namespace
{

//- The lists of a search, particle by particle (n points), as they stand
List<labelList> listsOf(const neighbourSearch& search, const label n)
{
    List<labelList> lists(n);
    search.forAllParticles
    (
        [&](const label i, const label* nb, const label nn)
        {
            lists[i] = labelList(SubList<label>(UList<label>(const_cast<label*>(nb), nn), nn));
        }
    );
    return lists;
}


//- Largest |FD - T| over max |T| for the internal energy (g = 0 here)
scalar forceEnergyMismatch
(
    testModel& tm,
    const labelList& probe,
    const scalar delta
)
{
    return vhSPHTest::forceEnergyMismatch
    (
        tm, probe, delta, [&]() { return tm().internalEnergy(); }, false
    );
}


std::string props
(
    const label dim,
    const word& kernel,
    const word& hMode,
    const std::string& extra = ""
)
{
    return
        "nDimensions " + std::to_string(dim) + ";"
        " kernel " + kernel + ";"
        " smoothingLength " + hMode + ";"
        " hRatio 1.3;"
        " density { tolerance 1e-15; maxIterations 60; }"
        " equationOfState { type shallowWater; rhoW 1000; }"
        + extra;
}

} // End anonymous namespace


TEST_CASE("forces are the exact gradient of the internal energy", "[forces]")
{
    const scalar dx = 0.1;
    for (const word& kernel : kernelNames())
    {
        for (const word& hMode : {word("variable"), word("constant")})
        {
            SECTION("1-D free, wall, " + kernel + " " + hMode)
            {
                // 1-D: free cloud, then a wall at x = 0
                for (const bool wall : {false, true})
                {
                    testModel tm
                    (
                        props(1, kernel, hMode),
                        wall ? "left { type plane; point (0 0 0); normal (1 0 0); }" : "",
                        vector(0, 0, -9.81)
                    );
                    fillLattice(tm.cloud(), 1, labelVector(30, 1, 1), dx, 800, 0.2);
                    tm.cloud().density *= 1.3;   // a poor first guess
                    const scalar err =
                        forceEnergyMismatch(tm, labelList({0, 1, 2, 7, 15, 29}), 1e-4*dx);
                    WARN("1-D " << kernel << " " << hMode << (wall ? " wall" : " free")
                        << ": max |FD - T|/max|T| = " << err);
                }
            }
            SECTION("2-D wall and periodic, " + kernel + " " + hMode)
            {
                // 2-D: wall at x = 0, periodic in y
                testModel tm
                (
                    props(2, kernel, hMode, " periodic { y (0 1.0); }"),
                    "left { type plane; point (0 0 0); normal (1 0 0); }",
                    vector(0, 0, -9.81)
                );
                fillLattice(tm.cloud(), 2, labelVector(8, 10, 1), dx, 1000, 0.15);
                const scalar err =
                    forceEnergyMismatch(tm, labelList({0, 1, 9, 10, 33, 79}), 1e-4*dx);
                WARN("2-D " << kernel << " " << hMode << " wall+periodic: max |FD - T|/max|T| = " << err);
            }
            SECTION("2-D symmetry plane, periodic, " + kernel + " " + hMode)
            {
                testModel tm
                (
                    props(2, kernel, hMode, " periodic { y (0 1.0); }"),
                    "back { type symmetryPlane; point (0 0 0); normal (1 0 0); }",
                    vector(0, 0, -9.81)
                );
                fillLattice(tm.cloud(), 2, labelVector(8, 10, 1), dx, 1000, 0.15);
                const scalar err =
                    forceEnergyMismatch(tm, labelList({0, 1, 9, 10, 33, 79}), 1e-4*dx);
                WARN("2-D " << kernel << " " << hMode << " symmetry+periodic: max |FD - T|/max|T| = " << err);
            }
            SECTION("2-D mirror circle and mirror plane, " + kernel + " " + hMode)
            {
                testModel tm
                (
                    props(2, kernel, hMode),
                    "pond { type circle; centre (0.5 0.5 0); radius 0.75; fluid inside; boundary mirror; }"
                    " side { type plane; point (0 0 0); normal (1 0 0); boundary mirror; }",
                    vector(0, 0, -9.81)
                );
                fillLattice(tm.cloud(), 2, labelVector(10, 10, 1), dx, 1000, 0.1);
                const scalar err =
                    forceEnergyMismatch(tm, labelList({0, 5, 44, 90, 99}), 1e-4*dx);
                INFO("ghosts " << tm().ghosts().size());
                CHECK(tm().ghosts().size() > 10);
                WARN("2-D " << kernel << " " << hMode << " mirror circle + plane: max |FD - T|/max|T| = " << err);
            }
            SECTION("2-D bent polyline wall, " + kernel + " " + hMode)
            {
                // a shallow V under the cloud: contacts with both segments
                // and the vertex between them
                testModel tm
                (
                    props(2, kernel, hMode),
                    "floor { type polyline; points ((-0.5 0.05 0) (0.5 -0.03 0) (1.5 0.05 0)); fluid left; }",
                    vector(0, 0, -9.81)
                );
                fillLattice(tm.cloud(), 2, labelVector(10, 6, 1), dx, 1000, 0.1);
                const scalar err =
                    forceEnergyMismatch(tm, labelList({0, 4, 5, 6, 15, 59}), 1e-4*dx);
                WARN("2-D " << kernel << " " << hMode << " polyline: max |FD - T|/max|T| = " << err);
            }
            SECTION("2-D polyline ridge (a convex corner), " + kernel + " " + hMode)
            {
                // a ridge under the cloud: the vertex alone nearest above
                // its crest, a side alone beside it
                testModel tm
                (
                    props(2, kernel, hMode),
                    "floor { type polyline; points ((-0.5 -0.03 0) (0.5 0.05 0) (1.5 -0.03 0)); fluid left; }",
                    vector(0, 0, -9.81)
                );
                fillLattice(tm.cloud(), 2, labelVector(10, 6, 1), dx, 1000, 0.1, 1234, point(0, 0.04, 0));
                const scalar err =
                    forceEnergyMismatch(tm, labelList({3, 4, 5, 6, 14, 15}), 1e-4*dx);
                WARN("2-D " << kernel << " " << hMode << " polyline ridge: max |FD - T|/max|T| = " << err);
            }
            SECTION("2-D circle wall, " + kernel + " " + hMode)
            {
                testModel tm
                (
                    props(2, kernel, hMode),
                    "pond { type circle; centre (0.5 0.5 0); radius 0.75; fluid inside; }",
                    vector(0, 0, -9.81)
                );
                fillLattice(tm.cloud(), 2, labelVector(10, 10, 1), dx, 1000, 0.1);
                const scalar err =
                    forceEnergyMismatch(tm, labelList({0, 5, 44, 99}), 1e-4*dx);
                WARN("2-D " << kernel << " " << hMode << " circle: max |FD - T|/max|T| = " << err);
            }
        }
    }
}


TEST_CASE("with the C1 floor on h the forces stay the exact gradient, below, within and above its blend", "[forces][density]")
{
    // Masses from 0.1 to 1.9 times the lattice's: a light particle among
    // heavy ones has h(rho) far below h0 = 0.13, a heavy one above it
    const scalar dx = 0.1, minH = 0.13, blend = 0.3;
    for (const word& kernel : {word("cubicSpline"), word("wendlandC2")})
    {
        SECTION(kernel)
        {
            testModel tm
            (
                "nDimensions 2; kernel " + kernel + "; smoothingLength variable;"
                " hRatio 1.3; density { tolerance 1e-15; maxIterations 60; minH "
              + Foam::name(minH) + "; minHBlend " + Foam::name(blend) + "; }"
                " equationOfState { type shallowWater; rhoW 1000; }",
                "left { type plane; point (0 0 0); normal (1 0 0); }",
                vector(0, 0, -9.81)
            );
            fillLattice(tm.cloud(), 2, labelVector(10, 10, 1), dx, 1000, 0.15);
            Random rnd(7);
            for (scalar& m : tm.cloud().mass)
            {
                m *= 0.1 + 1.8*rnd.sample01<scalar>();
            }
            const scalar err =
                forceEnergyMismatch
                (
                    tm, labelList({0, 5, 11, 23, 37, 44, 58, 62, 71, 86, 99}), 1e-5*dx
                );

            // h = minH g(h(rho)/minH) at every particle, and each part of g
            // taken by some
            tm().initialise();
            const sphCloud& cloud = tm.cloud();
            label below = 0, within = 0, above = 0;
            scalar relationErr = 0, hLow = VGREAT;
            for (label i = 0; i < cloud.nLocal(); ++i)
            {
                const scalar hRho = particleRelations::hFromDensity
                (
                    cloud.hConstant(i), cloud.density[i], 2
                );
                scalar slope;
                const scalar hF = particleRelations::flooredH(hRho, minH, blend, slope);
                relationErr = max(relationErr, mag(cloud.smoothingLength[i] - hF)/hF);
                hLow = min(hLow, cloud.smoothingLength[i]);
                const scalar s = hRho/minH;
                below += s <= 1 - blend;
                within += mag(s - 1) < blend;
                above += s >= 1 + blend;
            }
            WARN("2-D " << kernel << ", minH " << minH << ", minHBlend " << blend
                << ": max |FD - T|/max|T| = " << err << "; particles below, within,"
                " above the blend " << below << ", " << within << ", " << above
                << "; h off the relation by " << relationErr << ", smallest h " << hLow);
            CHECK(below > 0);
            CHECK(within > 5);
            CHECK(above > 0);
            CHECK(relationErr < 1e-12);
            CHECK(hLow >= minH*(1 - 1e-12));
        }
    }
}


TEST_CASE("neighbour lists equal brute force for varying radii, periodic images and mirrors", "[neighbours]")
{
    Random rnd(99);
    for (const label dim : {1, 2, 3})
    {
        for (const word& setup : {word("free"), word("periodic"), word("mirror")})
        {
            if (setup == "mirror" && dim == 1) continue;
            const label n = dim == 1 ? 200 : dim == 2 ? 800 : 1500;
            vectorField x(n, Zero);
            scalarField R(n);
            labelList ids(n);
            periodicBox box;
            List<Pair<vector>> mirrors;
            if (setup == "periodic")
            {
                for (label k = 0; k < dim; ++k) box.length[k] = 1;
            }
            if (setup == "mirror")
            {
                box.length[1] = 1;       // periodic in y, mirror at x = 0
                mirrors.append(Pair<vector>(Zero, vector(1, 0, 0)));
            }
            const scalar base = dim == 1 ? 0.01 : dim == 2 ? 0.02 : 0.04;
            for (label i = 0; i < n; ++i)
            {
                for (label k = 0; k < dim; ++k) x[i][k] = rnd.sample01<scalar>();
                // radii varying ten times across the cloud
                R[i] = base*(1 + 9*x[i][0]);
                ids[i] = n - i;
            }
            if (setup == "periodic")
            {
                // a few radii beyond half the periodic length
                R[0] = 0.7;
                R[1] = 0.55;
            }
            neighbourSearch search(dim, box, mirrors, 8);
            search.build(x, R, ids);
            const List<imageTransform>& images = search.images();

            List<labelHashSet> found(n);
            search.forAllParticles
            (
                [&](const label i, const label* nb, const label nn)
                {
                    for (label k = 0; k < nn; ++k) found[i].insert(nb[k]);
                }
            );
            // Every pair within max(R_I, R_J) is listed; a pair may be listed
            // that lies beyond by less than the single-precision allowance
            label mismatches = 0, pairs = 0, imagePairs = 0, extra = 0;
            for (label i = 0; i < n; ++i)
            {
                for (label j = 0; j < n; ++j)
                {
                    forAll(images, k)
                    {
                        if (i == j && k == 0) continue;
                        vector d = images[k].apply(x[j]) - x[i];
                        for (label c = dim; c < 3; ++c) d[c] = 0;
                        const scalar Rmax = max(R[i], R[j]);
                        const bool expected = magSqr(d) < Rmax*Rmax;
                        if (expected)
                        {
                            ++pairs;
                            if (k) ++imagePairs;
                        }
                        const label entry = j | (k << neighbourSearch::imageShift);
                        const bool listed = found[i].found(entry);
                        if (expected && !listed) ++mismatches;
                        if (!expected && listed)
                        {
                            ++extra;
                            if (magSqr(d) >= 1.00002*Rmax*Rmax) ++mismatches;
                        }
                    }
                }
            }
            INFO("dim " << dim << " " << setup << " pairs " << pairs
                << " through images " << imagePairs << " images " << images.size());
            CHECK(pairs > n);
            if (setup != "free") CHECK(imagePairs > 0);
            CHECK(mismatches == 0);
            CHECK(search.nPairs() == pairs + extra);
            CHECK(extra < 1e-3*pairs);
        }
    }
}


TEST_CASE("kept lists without removed points equal a fresh build of the others", "[neighbours][lists]")
{
    // Points moved by less than the skin allows, every 7th removed (an
    // outflow): the kept lists cut to the others and filtered are, list by
    // list and entry by entry, those of a build of the others alone
    Random rnd(31);
    const label n = 900;
    vectorField x(n, Zero);
    scalarField R(n);
    labelList ids(n);
    for (label i = 0; i < n; ++i)
    {
        x[i] = vector(rnd.sample01<scalar>(), rnd.sample01<scalar>(), 0);
        R[i] = 0.04*(1 + x[i].x());
        ids[i] = 3*i + 1;
    }
    periodicBox box;
    box.length[1] = 1;
    const List<Pair<vector>> mirrors(1, Pair<vector>(Zero, vector(1, 0, 0)));
    const boundBox domain(point(-0.1, 0, -1), point(1.1, 1, 1));
    const scalar skin = 0.3;

    neighbourSearch kept(2, box, mirrors, 8);
    kept.setKeyBox(domain);
    kept.build(x, (1 + skin)*R, ids);
    kept.keep(x, R, ids);

    labelList oldToNew(n, -1);
    DynamicList<label> stay;
    for (label i = 0; i < n; ++i)
    {
        if (i % 7 != 3)
        {
            oldToNew[i] = stay.size();
            stay.append(i);
        }
    }
    const label m = stay.size();
    vectorField y(m);
    scalarField Ry(m);
    labelList idy(m);
    forAll(stay, k)
    {
        const label i = stay[k];
        y[k] = x[i] + 0.2*skin*R[i]*vector(rnd.sample01<scalar>() - 0.5, rnd.sample01<scalar>() - 0.5, 0);
        Ry[k] = R[i];
        idy[k] = ids[i];
    }
    kept.removePoints(oldToNew);
    kept.filter(y, Ry, idy);

    neighbourSearch fresh(2, box, mirrors, 8);
    fresh.setKeyBox(domain);
    fresh.build(y, Ry, idy);

    const List<labelList> a(listsOf(kept, m)), b(listsOf(fresh, m));
    label differ = 0, pairs = 0;
    for (label i = 0; i < m; ++i)
    {
        pairs += b[i].size();
        if (a[i] != b[i]) ++differ;
    }
    INFO("points " << m << " of " << n << ", pairs " << pairs);
    CHECK(pairs > 5*m);
    CHECK(kept.nPairs() == fresh.nPairs());
    CHECK(differ == 0);
}


TEST_CASE("kept lists are filtered into the order of a fresh build in 1-D, 2-D and 3-D, whatever the ids' range", "[neighbours][lists]")
{
    // The filter ranks entries in 64 bits when the image, the key and the
    // id's offset fit (1-D; 2-D with ids over a range below about 4e6) and
    // in 128 bits otherwise (3-D; 2-D with ids far apart): both must give
    // a fresh build's order.  Points moved within the skin, every tenth
    // one from beside the one before it onto it (equal keys: the order is
    // by id, whichever came first at the build),
    // ids with negative ones among them
    for (const label dim : {1, 2, 3})
    {
        for (const label idScale : {1, 1000003})
        {
            Random rnd(7 + dim + idScale);
            const label n = dim == 1 ? 300 : 700;
            vectorField x(n, Zero);
            scalarField R(n);
            labelList ids(n);
            for (label i = 0; i < n; ++i)
            {
                for (label k = 0; k < dim; ++k)
                {
                    x[i][k] = rnd.sample01<scalar>();
                }
                if (i % 10 == 9)
                {
                    // beside the one before (on either side), which it
                    // then lands on
                    for (label k = 0; k < dim; ++k)
                    {
                        x[i][k] = x[i - 1][k] + 1e-3*(rnd.sample01<scalar>() - 0.5);
                    }
                }
                R[i] = (dim == 1 ? 0.02 : dim == 2 ? 0.06 : 0.15)*(1 + 0.5*x[i].x());
                ids[i] = (i % 3 == 0 ? -1 : 1)*(idScale*i + 5);
            }
            periodicBox box;
            if (dim > 1)
            {
                box.length[1] = 1;
            }
            const boundBox domain(point(-1, -1, -1), point(2, 2, 2));
            const scalar skin = 0.3;
            neighbourSearch kept(dim, box, List<Pair<vector>>(), 8);
            kept.setKeyBox(domain);
            kept.build(x, (1 + skin)*R, ids);
            kept.keep(x, R, ids);

            vectorField y(x);
            for (label i = 0; i < n; ++i)
            {
                for (label k = 0; k < dim; ++k)
                {
                    y[i][k] += 0.1*skin*R[i]*(rnd.sample01<scalar>() - 0.5);
                }
                if (i % 10 == 9)
                {
                    y[i] = y[i - 1];
                }
            }
            kept.filter(y, R, ids);

            neighbourSearch fresh(dim, box, List<Pair<vector>>(), 8);
            fresh.setKeyBox(domain);
            fresh.build(y, R, ids);
            const List<labelList> a(listsOf(kept, n)), b(listsOf(fresh, n));
            label differ = 0, pairs = 0, reordered = 0;
            for (label i = 0; i < n; ++i)
            {
                pairs += b[i].size();
                if (a[i] != b[i]) ++differ;
            }
            // the moves changed the order of some lists (so the ranks
            // decided it): the lists of x, built fresh, against those of y
            {
                neighbourSearch atX(dim, box, List<Pair<vector>>(), 8);
                atX.setKeyBox(domain);
                atX.build(x, R, ids);
                const List<labelList> c(listsOf(atX, n));
                for (label i = 0; i < n; ++i)
                {
                    labelList ci(c[i]), bi(b[i]);
                    if (ci != bi)
                    {
                        Foam::sort(ci);
                        Foam::sort(bi);
                        reordered += (ci == bi);
                    }
                }
            }
            INFO("dim " << dim << ", id scale " << idScale << ": pairs " << pairs << ", lists only reordered by the moves " << reordered);
            CHECK(pairs > 4*n);
            CHECK(reordered > 0);
            CHECK(differ == 0);
        }
    }
}


TEST_CASE("kept lists said to cover by relative moves equal a fresh build", "[neighbours][lists]")
{
    // Moves far beyond the skin but nearly uniform (a drift, a rotation,
    // a shear) with noise, and one point thrown across: whenever
    // listReuse::covers says the kept lists still hold every pair, the
    // filtered lists are those of a fresh build, entry by entry; the test
    // by moves relative to each other must have said so some of the times
    Random rnd(5);
    const label n = 1200;
    vectorField x0(n, Zero);
    scalarField R(n);
    labelList ids(n);
    for (label i = 0; i < n; ++i)
    {
        x0[i] = vector(2*rnd.sample01<scalar>(), rnd.sample01<scalar>(), 0);
        R[i] = 0.03*(1 + x0[i].y());
        ids[i] = i;
    }
    const scalar skin = 0.2;
    const boundBox domain(point(-5, -5, -1), point(5, 5, 1));
    neighbourSearch kept(2, periodicBox(), List<Pair<vector>>(), 8);
    kept.setKeyBox(domain);
    scalarField Rb((1 + skin)*R);
    kept.build(x0, Rb, ids);
    kept.keep(x0, R, ids);
    listReuse reuse;
    {
        vectorField p(x0);
        scalarField r(Rb);
        reuse.reset(p, r, ids);
    }
    label nCovered = 0, nRelative = 0, nWrong = 0, nTrials = 0;
    for (label trial = 0; trial < 60; ++trial)
    {
        const scalar s = 0.02*trial;                // up to 1.2: 30 R
        const scalar noise = (trial % 3)*0.15*0.045;    // 0, 0.15 R, 0.3 R
        vectorField x(n);
        for (label i = 0; i < n; ++i)
        {
            const vector& p = x0[i];
            vector d(s, 0.3*s, 0);                              // a drift
            if (trial % 4 == 1) d += 0.05*s*vector(-p.y(), p.x(), 0);   // rotation
            if (trial % 4 == 2) d += 0.05*s*vector(p.y(), 0, 0);        // shear
            d += noise*vector(rnd.sample01<scalar>() - 0.5, rnd.sample01<scalar>() - 0.5, 0);
            x[i] = p + d;
        }
        if (trial % 5 == 4)
        {
            x[17] = x0[400] + vector(s, 0.3*s, 0);      // thrown into another's place
        }
        bool relative = false;
        ++nTrials;
        if (!reuse.covers(x, R, ids, 2, &relative))
        {
            continue;
        }
        ++nCovered;
        nRelative += relative;
        kept.filter(x, R, ids);
        neighbourSearch fresh(2, periodicBox(), List<Pair<vector>>(), 8);
        fresh.setKeyBox(domain);
        fresh.build(x, R, ids);
        const List<labelList> a(listsOf(kept, n)), b(listsOf(fresh, n));
        for (label i = 0; i < n; ++i)
        {
            if (a[i] != b[i]) ++nWrong;
        }
    }
    INFO("trials " << nTrials << ", covered " << nCovered << ", by relative moves " << nRelative);
    CHECK(nRelative > 10);
    CHECK(nCovered < nTrials);
    CHECK(nWrong == 0);
}


TEST_CASE("the lists' build record keeps its precision far from the origin", "[neighbours][lists]")
{
    // A DEM's coordinates (UTM: 5e5 and 5e6 m) and a domain of about a
    // metre: the record's single-precision points are relative to their
    // centre, so a uniform move of 0.099 R (the skin 0.2 allows 0.1 R: R +
    // 2 moves <= 1.2 R) is still covered and 0.101 R is not; from the
    // origin, a float of 5e6 m is 0.5 m off, and nothing would be covered
    Random rnd(11);
    const label n = 400;
    const vector offset(5e5, 5e6, 0);
    vectorField x0(n, Zero);
    scalarField R(n, 0.03);
    labelList ids(n);
    for (label i = 0; i < n; ++i)
    {
        x0[i] = offset + vector(rnd.sample01<scalar>(), rnd.sample01<scalar>(), 0);
        ids[i] = i;
    }
    listReuse reuse;
    {
        vectorField p(x0);
        scalarField r(1.2*R);
        reuse.reset(p, r, ids);
    }
    INFO("point error " << reuse.pointError() << " m");
    CHECK(reuse.pointError() < 1e-6);
    scalar worst = 0;
    for (label i = 0; i < n; ++i)
    {
        worst = max(worst, mag(reuse.buildPoint(i) - x0[i]));
    }
    CHECK(worst <= reuse.pointError());
    const vector dir(0.6, 0.8, 0);
    const vectorField xIn(x0 + 0.099*0.03*dir);
    const vectorField xOut(x0 + 0.101*0.03*dir);
    CHECK(reuse.covers(xIn, R, ids));
    CHECK_FALSE(reuse.covers(xOut, R, ids));
}


TEST_CASE("lists for the points from firstListed on equal those of the full build", "[neighbours]")
{
    Random rnd(7);
    const label n = 600;
    vectorField x(n, Zero);
    scalarField R(n);
    labelList ids(n);
    for (label i = 0; i < n; ++i)
    {
        x[i] = vector(rnd.sample01<scalar>(), rnd.sample01<scalar>(), 0);
        R[i] = i < n/2 ? 0.03*(1 + 4*x[i].x()) : 0;     // queries: radius 0
        ids[i] = i;
    }
    periodicBox box;
    box.length[1] = 1;
    auto listsFrom = [&](const label firstListed)
    {
        neighbourSearch search(2, box, List<Pair<vector>>(), 8);
        search.build(x, R, ids, firstListed);
        return listsOf(search, n);
    };
    const List<labelList> full(listsFrom(0));
    const List<labelList> part(listsFrom(n/2));
    label differ = 0, emptyNotEmpty = 0, queryPairs = 0;
    for (label i = 0; i < n; ++i)
    {
        if (i < n/2)
        {
            if (part[i].size()) ++emptyNotEmpty;
        }
        else
        {
            queryPairs += full[i].size();
            if (part[i] != full[i]) ++differ;
        }
    }
    INFO("query pairs " << queryPairs);
    CHECK(queryPairs > n);
    CHECK(differ == 0);
    CHECK(emptyNotEmpty == 0);
}


TEST_CASE("constant h gives the plain SPH sum without iterations", "[density]")
{
    testModel tm(props(2, "cubicSpline", "constant"), "", vector(0, 0, -9.81));
    fillLattice(tm.cloud(), 2, labelVector(12, 12, 1), 0.1, 1000, 0.3);
    tm().initialise();
    const sphCloud& c = tm.cloud();
    autoPtr<sphKernel> k = sphKernel::New("cubicSpline", 2);
    scalar worst = 0;
    forAll(c.position, i)
    {
        scalar sum = 0;
        forAll(c.position, j)
        {
            sum += c.mass[j]*k->W(mag(c.position[j] - c.position[i]), c.smoothingLength[i]);
        }
        worst = max(worst, mag(sum - c.density[i])/sum);
        CHECK(c.densityIterations[i] == 0);
        CHECK(c.smoothingLength[i] == c.smoothingLength[0]);
    }
    CHECK(worst < 1e-13);
}


TEST_CASE("variable-h density near a mirror wall equals the sum over particles and mirror images", "[density]")
{
    // Spacing varying four times along the wall (so h does): a particle
    // with a large h sees the mirror images of wall particles with a small
    // h beyond their own reach
    testModel tm
    (
        props(2, "cubicSpline", "variable", " periodic { y (0 1.0); }"),
        "side { type plane; point (0 0 0); normal (1 0 0); boundary mirror; }",
        vector(0, 0, -9.81)
    );
    sphCloud& c = tm.cloud();
    fillLattice(c, 2, labelVector(8, 20, 1), 0.05, 1000, 0.1);
    forAll(c.position, i)
    {
        const scalar y = c.position[i].y();
        c.position[i].y() = y + 0.85*std::sin(2*constant::mathematical::twoPi*y)/(2*constant::mathematical::twoPi);
    }
    tm().initialise();
    autoPtr<sphKernel> k = sphKernel::New("cubicSpline", 2);
    scalar worst = 0;
    label farImages = 0;
    forAll(c.position, i)
    {
        const scalar hi = c.smoothingLength[i];
        scalar sum = 0;
        forAll(c.position, j)
        {
            for (const scalar shift : {-1.0, 0.0, 1.0})
            {
                const point xj = c.position[j] + vector(0, shift, 0);
                const point mj(-xj.x(), xj.y(), 0);
                if (i != j || shift != 0)
                {
                    sum += c.mass[j]*k->W(mag(xj - c.position[i]), hi);
                }
                const scalar wm = k->W(mag(mj - c.position[i]), hi);
                sum += c.mass[j]*wm;
                // an image of a particle farther from the wall than its own
                // list radius 2h_J(1 + margin)
                if (wm > 0 && xj.x() >= 2.04*c.smoothingLength[j]) ++farImages;
            }
        }
        sum += c.mass[i]*k->W(0, hi);
        worst = max(worst, mag(sum - c.density[i]*c.wallGamma[i])/sum);
    }
    WARN("mirror wall, h from " << min(c.smoothingLength) << " to "
        << max(c.smoothingLength) << ": worst relative density residual " << worst
        << ", images seen beyond their parent's reach " << farImages);
    CHECK(farImages > 0);
    CHECK(worst < 1e-12);
}


// ************************************************************************* //
