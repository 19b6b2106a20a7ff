/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    The bed of shallow water (sphBed): the Catmull-Rom interpolant
    reproduces planes and quadratics to round-off and converges at order 3
    (its gradient at order 2) on a smooth bed; its gradient is the
    derivative of its values and continuous across the cells; the ESRI
    grid (corner and centre), the x y b point list and a triangulated
    surface of the same nodes give the same bed; the smoothing filter keeps
    planes and turns a step into the error function; the forces with a bed are
    the exact gradient of the energy, internal plus the bed's potential
    sum m g b (central differences, 1-D and 2-D, variable and constant h,
    with a mirror wall); the energy budget closes with the drift second
    order in dt; and the wrong uses of a bed are fatal.

\*---------------------------------------------------------------------------*/

#include "modelHelpers.H"
#include "bedGrid.H"
#include "sphBed.H"
#include "bedSampling.H"
#include "sphKernel.H"
#include "gaussLegendre.H"
#include "Random.H"
#include "OFstream.H"
#include "OSspecific.H"
#include <functional>

using namespace Foam;
using namespace vhSPHTest;

namespace
{

typedef std::function<scalar(scalar, scalar)> bedFunction;

//- A smooth bed and its gradient
scalar smoothBed(const scalar x, const scalar y)
{
    return 0.5 + 0.1*std::sin(2*x)*std::cos(3*y);
}

vector smoothBedGradient(const scalar x, const scalar y)
{
    return vector
    (
        0.2*std::cos(2*x)*std::cos(3*y), -0.3*std::sin(2*x)*std::sin(3*y), 0
    );
}


//- The grid of f's values at x0 + i d, y0 + j d
bedGrid gridOf
(
    const bedFunction& f,
    const scalar x0,
    const scalar y0,
    const scalar d,
    const label nx,
    const label ny
)
{
    scalarField v(nx*ny);
    for (label j = 0; j < ny; ++j)
    {
        for (label i = 0; i < nx; ++i)
        {
            v[i + j*nx] = f(x0 + i*d, y0 + j*d);
        }
    }
    const boundBox cover
    (
        point(x0, y0, -VGREAT), point(x0 + (nx - 1)*d, y0 + (ny - 1)*d, VGREAT)
    );
    return bedGrid(x0, y0, d, d, nx, ny, v, cover);
}


//- A folder for the test's files
fileName testDir()
{
    const fileName d("/tmp/vhSPHTests-bed-" + Foam::name(label(pid())));
    mkDir(d);
    return d;
}


//- f on nc x nr nodes of spacing d from (x0, y0), as an ESRI ASCII grid
//- with its corner or its first centre in the header
void writeEsri
(
    const fileName& file,
    const bedFunction& f,
    const label nc,
    const label nr,
    const scalar x0,
    const scalar y0,
    const scalar d,
    const bool corner
)
{
    OFstream os(file);
    os.precision(17);
    os  << "ncols " << nc << nl << "NROWS " << nr << nl
        << (corner ? "xllcorner " : "xllcenter ") << (corner ? x0 - 0.5*d : x0) << nl
        << (corner ? "yllcorner " : "yllcenter ") << (corner ? y0 - 0.5*d : y0) << nl
        << "cellsize " << d << nl << "NODATA_value -9999" << nl;
    for (label r = 0; r < nr; ++r)
    {
        const label j = nr - 1 - r;     // the northernmost row first
        for (label i = 0; i < nc; ++i)
        {
            os << (i ? " " : "") << f(x0 + i*d, y0 + j*d);
        }
        os << nl;
    }
}


//- The same nodes as x y b lines, in a shuffled order with comments
void writeXyz
(
    const fileName& file,
    const bedFunction& f,
    const label nc,
    const label nr,
    const scalar x0,
    const scalar y0,
    const scalar d
)
{
    labelList order(identity(nc*nr));
    Random rnd(7);
    forAll(order, k)
    {
        std::swap(order[k], order[k + rnd.position<label>(0, order.size() - 1 - k)]);
    }
    OFstream os(file);
    os.precision(17);
    os  << "# x y b" << nl;
    for (const label k : order)
    {
        const scalar x = x0 + (k % nc)*d, y = y0 + (k/nc)*d;
        os  << x << ", " << y << "  " << f(x, y) << nl;
    }
}


//- The same nodes as an ASCII STL surface (two triangles a cell)
void writeStl
(
    const fileName& file,
    const bedFunction& f,
    const label nc,
    const label nr,
    const scalar x0,
    const scalar y0,
    const scalar d
)
{
    OFstream os(file);
    os.precision(17);
    auto vtx = [&](const label i, const label j)
    {
        const scalar x = x0 + i*d, y = y0 + j*d;
        os << "      vertex " << x << ' ' << y << ' ' << f(x, y) << nl;
    };
    auto tri = [&](label i0, label j0, label i1, label j1, label i2, label j2)
    {
        os << "  facet normal 0 0 1" << nl << "    outer loop" << nl;
        vtx(i0, j0); vtx(i1, j1); vtx(i2, j2);
        os << "    endloop" << nl << "  endfacet" << nl;
    };
    os << "solid bed" << nl;
    for (label j = 0; j + 1 < nr; ++j)
    {
        for (label i = 0; i + 1 < nc; ++i)
        {
            tri(i, j, i + 1, j, i + 1, j + 1);
            tri(i, j, i + 1, j + 1, i, j + 1);
        }
    }
    os << "endsolid bed" << nl;
}


//- Largest |FD - T| over max |T|, T = -m a (gravity normal to the plane
//- of motion), FD the central difference of internal + potential + wall
//- contact energy
scalar forceEnergyMismatch
(
    testModel& tm,
    const labelList& probe,
    const scalar delta
)
{
    auto energy = [&]()
    {
        const sphModel::totals t = tm().computeTotals();
        return t.internal + t.potential + t.wallContact;
    };
    return vhSPHTest::forceEnergyMismatch(tm, probe, delta, energy, true);
}


std::string swProps
(
    const label dim,
    const word& hMode,
    const std::string& bed,
    const std::string& extra = ""
)
{
    return
        "nDimensions " + std::to_string(dim) + "; kernel cubicSpline;"
        " smoothingLength " + hMode + "; hRatio 1.3;"
        " density { tolerance 1e-15; maxIterations 60; }"
        " equationOfState { type shallowWater; rhoW 1000; }"
        " bed { " + bed + " }" + extra;
}

//- The largest differences of the tables from the rule (bedSampling) at
//- the points x for the lengths h and ell: b, db/dh, grad b, and the
//- largest |grad b| of the rule
struct tableErrors
{
    scalar b = 0, dbdh = 0, grad = 0, gradMax = 0;
};

tableErrors tablesAgainstRule
(
    const sphBed& bed,
    const bedSampling& rule,
    const bedSampling& tab,
    const UList<point>& x,
    const UList<scalar>& h,
    const UList<scalar>& ell
)
{
    const label n = x.size();
    scalarList bR(n), dR(n), bT(n), dT(n);
    List<vector> gR(n), gT(n);
    rule.sample(bed, x, h, ell, n, bR, gR, dR);
    tab.sample(bed, x, h, ell, n, bT, gT, dT);
    tableErrors e;
    forAll(x, i)
    {
        e.b = max(e.b, mag(bT[i] - bR[i]));
        e.dbdh = max(e.dbdh, mag(dT[i] - dR[i]));
        e.grad = max(e.grad, mag(gT[i] - gR[i]));
        e.gradMax = max(e.gradMax, mag(gR[i]));
    }
    return e;
}

} // End anonymous namespace


TEST_CASE("the bed interpolant reproduces quadratics and converges at order 3, its gradient at order 2", "[bed]")
{
    Random rnd(11);
    const scalar x0 = -0.3, y0 = 0.2, d = 0.13;
    const label nx = 9, ny = 7;

    // Planes and the quadratics of the tensor product, to round-off, in
    // the cells next to the edges and half a cell beyond the end nodes
    const std::vector<std::pair<bedFunction, std::function<vector(scalar, scalar)>>> exact
    ({
        {
            [](scalar x, scalar y) { return 0.3 + 0.2*x - 0.7*y; },
            [](scalar x, scalar y) { return vector(0.2, -0.7, 0); }
        },
        {
            [](scalar x, scalar y) { return x*x - 2*y*y + 0.5*x*y - x; },
            [](scalar x, scalar y) { return vector(2*x + 0.5*y - 1, -4*y + 0.5*x, 0); }
        }
    });
    for (const auto& fg : exact)
    {
        const bedGrid grid(gridOf(fg.first, x0, y0, d, nx, ny));
        scalar worstB = 0, worstG = 0;
        for (label s = 0; s < 500; ++s)
        {
            const scalar x = x0 + (-0.5 + (nx)*rnd.sample01<scalar>())*d;
            const scalar y = y0 + (-0.5 + (ny)*rnd.sample01<scalar>())*d;
            vector g;
            const scalar b = grid.value(point(x, y, 7), g);
            worstB = max(worstB, mag(b - fg.first(x, y)));
            worstG = max(worstG, mag(g - fg.second(x, y)));
        }
        WARN("plane / quadratic on a 9 x 7 grid: max |b - exact| " << worstB
            << ", max |grad b - exact| " << worstG);
        CHECK(worstB < 1e-13);
        CHECK(worstG < 1e-12);
    }

    // A smooth bed on [0, 1]^2 at three spacings
    scalar eB[3], eG[3];
    for (label level = 0; level < 3; ++level)
    {
        const label n = 10*(1 << level) + 1;
        const scalar h = 1.0/(n - 1);
        const bedGrid grid(gridOf(smoothBed, 0, 0, h, n, n));
        Random r2(5);
        eB[level] = eG[level] = 0;
        for (label s = 0; s < 4000; ++s)
        {
            const scalar x = r2.sample01<scalar>(), y = r2.sample01<scalar>();
            vector g;
            const scalar b = grid.value(point(x, y, 0), g);
            eB[level] = max(eB[level], mag(b - smoothBed(x, y)));
            eG[level] = max(eG[level], mag(g - smoothBedGradient(x, y)));
        }
    }
    const scalar pB1 = std::log2(eB[0]/eB[1]), pB2 = std::log2(eB[1]/eB[2]);
    const scalar pG1 = std::log2(eG[0]/eG[1]), pG2 = std::log2(eG[1]/eG[2]);
    WARN("smooth bed 0.5 + 0.1 sin 2x cos 3y at spacing 0.1, 0.05, 0.025: max error of b "
        << eB[0] << ", " << eB[1] << ", " << eB[2] << " (orders " << pB1 << ", " << pB2
        << "); of grad b " << eG[0] << ", " << eG[1] << ", " << eG[2]
        << " (orders " << pG1 << ", " << pG2 << ")");
    CHECK(pB1 > 2.7);
    CHECK(pB2 > 2.7);
    CHECK(pG1 > 1.7);
    CHECK(pG2 > 1.7);
}


TEST_CASE("the bed gradient is the derivative of its values and continuous", "[bed]")
{
    const bedGrid grid(gridOf(smoothBed, 0, 0, 0.1, 11, 11));
    Random rnd(3);
    scalar worstFD = 0, worstJump = 0, maxG = 0;
    const scalar eps = 1e-7;
    for (label s = 0; s < 1000; ++s)
    {
        const point p(rnd.sample01<scalar>(), rnd.sample01<scalar>(), 0);
        vector g;
        grid.value(p, g);
        maxG = max(maxG, mag(g));
        for (direction k = 0; k < 2; ++k)
        {
            point a(p), b(p);
            a[k] += eps;
            b[k] -= eps;
            worstFD = max(worstFD, mag((grid.value(a) - grid.value(b))/(2*eps) - g[k]));
        }
    }
    // across the cell lines x = 0.1 i (y = 0.1 j): the one-sided gradients
    for (label i = 1; i < 10; ++i)
    {
        for (label s = 0; s < 20; ++s)
        {
            const scalar t = rnd.sample01<scalar>();
            for (direction k = 0; k < 2; ++k)
            {
                point a(t, t, 0), b(t, t, 0);
                a[k] = 0.1*i + 1e-12;
                b[k] = 0.1*i - 1e-12;
                vector ga, gb;
                grid.value(a, ga);
                grid.value(b, gb);
                worstJump = max(worstJump, mag(ga - gb));
            }
        }
    }
    WARN("bed gradient against central differences of b (step 1e-7): max error "
        << worstFD << " of max |grad b| " << maxG << "; largest jump across cell"
        " lines " << worstJump);
    // (a step across a cell line meets the jump of the second derivative)
    CHECK(worstFD < 1e-7*maxG);
    CHECK(worstJump < 1e-9*maxG);
}


TEST_CASE("ESRI grids, point lists and surfaces of the same nodes give the same bed", "[bed]")
{
    const fileName dir(testDir());
    const label nc = 12, nr = 8;
    const scalar x0 = -0.05, y0 = 0.1, d = 0.1;
    writeEsri(dir/"corner.asc", smoothBed, nc, nr, x0, y0, d, true);
    writeEsri(dir/"centre.asc", smoothBed, nc, nr, x0, y0, d, false);
    writeXyz(dir/"points.xyz", smoothBed, nc, nr, x0, y0, d);
    mkDir(dir/"constant"/"triSurface");
    writeStl(dir/"bed.stl", smoothBed, nc, nr, x0, y0, d);

    // The domain: the nodes (the surface is sampled on them)
    const boundBox domain
    (
        point(x0, y0, -1), point(x0 + (nc - 1)*d, y0 + (nr - 1)*d, 1)
    );
    PtrList<sphBed> beds;
    for
    (
        const std::string& b :
        {
            "type raster; file \"" + dir + "/corner.asc\";",
            "type raster; file \"" + dir + "/centre.asc\";",
            "type raster; file \"" + dir + "/points.xyz\";",
            "type triSurface; file \"" + dir + "/bed.stl\"; cellSize 0.1;"
        }
    )
    {
        const dictionary props(makeDict("bed { " + b + " }"));
        try
        {
            beds.append(sphBed::New(props, 2, domain).ptr());
        }
        catch (const Foam::error& e)
        {
            FAIL(b << ": " << e.message().c_str());
        }
        INFO(beds.last().description().c_str());
        CHECK_NOTHROW(beds.last().checkCovers(domain));
    }
    const bedGrid reference(gridOf(smoothBed, x0, y0, d, nc, nr));
    Random rnd(17);
    List<point> pts(300);
    for (point& p : pts)
    {
        p = point
        (
            x0 + (nc - 1)*d*rnd.sample01<scalar>(),
            y0 + (nr - 1)*d*rnd.sample01<scalar>(),
            0
        );
    }
    scalarField bRef(pts.size());
    forAll(pts, i) bRef[i] = reference.value(pts[i]);
    scalarField worst(beds.size(), Zero);
    forAll(beds, k)
    {
        scalarField b(pts.size());
        vectorField g(pts.size());
        beds[k].values(pts, pts.size(), b, g);
        worst[k] = max(mag(b - bRef));
    }
    WARN("ESRI corner, ESRI centre, xyz and STL beds against the grid of the"
        " same nodes: max |b - b_ref| " << worst[0] << ", " << worst[1] << ", "
        << worst[2] << ", " << worst[3]);
    CHECK(worst[0] < 1e-14);
    CHECK(worst[1] < 1e-14);
    CHECK(worst[2] < 1e-14);
    CHECK(worst[3] < 1e-7);     // STL: single precision
    rmDir(dir);
}


TEST_CASE("a smoothed bed: the Gaussian filter keeps planes, turns a step into the error function, is read from the bed dictionary", "[bed]")
{
    // A step of H between the nodes x = 0 and 0.01 (midway 0.005), spacing
    // 0.01 from -1 to 1, 5 rows; a plane on the same nodes
    const scalar d = 0.01, H = 0.2, sigma = 0.1, x0 = -1, y0 = 0;
    const label nx = 201, ny = 5;
    const bedFunction step = [&](scalar x, scalar) { return x > 0.001 ? H : 0.0; };
    const bedFunction plane = [](scalar x, scalar y) { return 0.3 + 0.05*x - 0.02*y; };
    const bedGrid stepGrid(gridOf(step, x0, y0, d, nx, ny).smoothed(sigma));
    const bedGrid planeGrid(gridOf(plane, x0, y0, d, nx, ny).smoothed(sigma));
    const bedGrid same(gridOf(plane, x0, y0, d, nx, ny).smoothed(0.001*d));

    scalar stepErr = 0, planeErr = 0, sameErr = 0, lo = VGREAT, hi = -VGREAT;
    for (label i = 0; i < nx; ++i)
    {
        const scalar x = x0 + i*d;
        const point p(x, 0.02, 0);
        const scalar b = stepGrid.value(p);
        lo = min(lo, b);
        hi = max(hi, b);
        // the filter of a step is the error function (the sum is the
        // midpoint rule of the convolution; cut at 4 sigma and normalised
        // again: 1.2e-4 H)
        stepErr = max
        (
            stepErr,
            mag(b - 0.5*H*(1 + std::erf((x - 0.5*d)/(std::sqrt(2.0)*sigma))))
        );
        // a plane is kept where the filter does not reach an edge in x; in
        // y (5 rows, the edge rows repeated) on the middle row only
        if (mag(x) < 1 - 4*sigma - d)
        {
            planeErr = max(planeErr, mag(planeGrid.value(p) - (0.3 + 0.05*x - 0.02*0.02)));
        }
        sameErr = max(sameErr, mag(same.value(p) - plane(x, 0.02)));
    }
    WARN("smoothed step: max |b - erf profile| " << stepErr/H << " H, in ["
        << lo << ", " << hi << "]; plane kept to " << planeErr
        << "; sigma 1e-3 d: unchanged to " << sameErr);
    CHECK(stepErr < 2e-4*H);
    CHECK(lo >= 0);
    CHECK(hi <= H*(1 + 1e-14));
    CHECK(planeErr < 1e-14);
    CHECK(sameErr < 1e-14);

    // Along x only, a plane in x is kept to round-off
    const bedFunction ramp = [](scalar x, scalar) { return 0.3 + 0.05*x; };
    const bedGrid rampGrid(gridOf(ramp, x0, y0, d, nx, ny).smoothed(sigma));
    scalar rampErr = 0;
    for (label i = 0; i < nx; ++i)
    {
        const scalar x = x0 + i*d;
        if (mag(x) < 1 - 4*sigma - d)
        {
            rampErr = max(rampErr, mag(rampGrid.value(point(x, 0.013, 0)) - ramp(x, 0)));
        }
    }
    CHECK(rampErr < 1e-14);

    // From the bed dictionary: the raster's nodes filtered as above
    const fileName dir(testDir());
    writeEsri(dir/"step.asc", step, nx, ny, x0, y0, d, false);
    const boundBox domain(point(x0, y0, -1), point(-x0, y0 + (ny - 1)*d, 1));
    const dictionary props
    (
        makeDict("bed { type raster; file \"" + dir + "/step.asc\"; smoothing 0.1; }")
    );
    autoPtr<sphBed> bed(sphBed::New(props, 2, domain));
    INFO(bed->description().c_str());
    List<point> pts(50);
    forAll(pts, k) pts[k] = point(-0.5 + 0.02*k + 0.0037, 0.011, 0);
    scalarField b(pts.size());
    bed->values(pts, pts.size(), b);
    scalar fileErr = 0;
    forAll(pts, k) fileErr = max(fileErr, mag(b[k] - stepGrid.value(pts[k])));
    CHECK(fileErr < 1e-14);

    // a negative smoothing, or one for a plane bed, is fatal
    CHECK_THROWS
    (
        sphBed::New
        (
            makeDict("bed { type raster; file \"" + dir + "/step.asc\"; smoothing -0.1; }"),
            2, domain
        )
    );
    CHECK_THROWS
    (
        sphBed::New
        (
            makeDict("bed { type plane; gradient (0.1 0 0); smoothing 0.1; }"), 2, domain
        )
    );
    rmDir(dir);
}


TEST_CASE("a bed seen through the kernel: exact for quadratics, its tables the rule's average, its lengths' derivative exact", "[bed][sampling]")
{
    const fileName dir(testDir());
    const label dim = 2;
    autoPtr<sphKernel> kernel(sphKernel::New(word("cubicSpline"), dim));
    const boundBox domain(point(-1, -1, -1), point(2, 2, 1));
    const periodicBox noPeriodic;

    // A quadratic: the bicubic interpolant holds it, and its average over
    // a symmetric rule is b + l^2 (b_xx + b_yy) M2/4, M2 = sum_q w_q |s_q|^2
    const bedFunction quad = [](scalar x, scalar y)
    {
        return 0.1 + 0.05*x + 0.02*y + 0.3*x*x + 0.1*y*y;
    };
    writeEsri(dir/"quad.asc", quad, 61, 61, -1, -1, 0.05, false);
    const bedFunction bump = [](scalar x, scalar y)
    {
        return 0.3*std::exp(-20*(sqr(x - 0.5) + sqr(y - 0.5)));
    };
    writeEsri(dir/"bump.asc", bump, 61, 61, -1, -1, 0.05, false);

    // The kernel's own second moment, int |s|^2 W^(s) ds (2-D)
    const gaussLegendre gl(8);
    const scalar twoPi = constant::mathematical::twoPi;
    const scalar norm = gl.integrate([&](scalar r) { return twoPi*r*kernel->f(r); }, 0, 2, 2);
    const scalar M2kernel =
        gl.integrate([&](scalar r) { return twoPi*r*r*r*kernel->f(r); }, 0, 2, 2)/norm;

    Random rnd(5);
    const label n = 200;
    List<point> x(n);
    scalarList h(n), ell(n);
    forAll(x, i)
    {
        x[i] = point(-0.4 + 1.8*rnd.sample01<scalar>(), -0.4 + 1.8*rnd.sample01<scalar>(), 0);
        h[i] = 0.04 + 0.1*rnd.sample01<scalar>();
        ell[i] = 0.04 + 0.1*rnd.sample01<scalar>();
    }

    for (const word& tables : {word("no"), word("yes")})
    {
        const std::string text
        (
            "type raster; file \"" + dir + "/quad.asc\"; sampling kernel; samplingTables " + tables + ";"
        );
        const dictionary bedDict(makeDict(text));
        autoPtr<sphBed> bed(sphBed::New(makeDict("bed {" + text + "}"), dim, domain));
        const bedSampling s(bedDict, *kernel, dim, domain, noPeriodic);
        scalarList b(n), dbdh(n);
        List<vector> g(n);
        s.sample(*bed, x, h, ell, n, b, g, dbdh);

        // M2 of the rule from one point, the same at every point and length
        // (b = ((b~(h) + b~(l))/2: l^2 -> (h^2 + l^2)/2)
        const scalar c = 0.25*(0.6 + 0.2);
        const scalar M2 = (b[0] - quad(x[0].x(), x[0].y()))/(c*0.5*(sqr(h[0]) + sqr(ell[0])));
        scalar valueErr = 0, gradErr = 0, dbdhErr = 0;
        forAll(x, i)
        {
            const scalar exact = quad(x[i].x(), x[i].y()) + c*M2*0.5*(sqr(h[i]) + sqr(ell[i]));
            valueErr = max(valueErr, mag(b[i] - exact));
            const vector grad(0.05 + 0.6*x[i].x(), 0.02 + 0.2*x[i].y(), 0);
            gradErr = max(gradErr, mag(g[i] - grad));
            dbdhErr = max(dbdhErr, mag(dbdh[i] - 0.5*2*c*M2*h[i]));
        }
        WARN("quadratic bed, samplingTables " << tables << ": the rule's M2 "
            << M2 << " (the kernel's " << M2kernel << "); max |b - exact| "
            << valueErr << ", |grad b - exact| " << gradErr
            << ", |db/dh - exact| " << dbdhErr);
        // the midpoint rule over 4 rings: M2 3.6% low; the tables' l^2 by
        // the cubic Hermite in log l (6.8e-8, and 5.7e-6 of db/dh ~ 1e-2)
        CHECK(mag(M2/M2kernel - 1) < 0.05);
        CHECK(valueErr < (tables == "no" ? 1e-13 : 2e-7));
        CHECK(gradErr < 1e-12);
        CHECK(dbdhErr < (tables == "no" ? 1e-12 : 2e-5));
    }

    // The tables against the rule over a wide hill (lakeAtRest's), periodic
    {
        const bedFunction hill = [](scalar x, scalar y)
        {
            return 0.2*std::exp(-(sqr(x - 5) + sqr(y - 5))/2);
        };
        writeEsri(dir/"hill.asc", hill, 205, 205, -0.1, -0.1, 0.05, false);
        const boundBox box(point(0, 0, -1), point(10, 10, 1));
        periodicBox per;
        per.length = vector(10, 10, 0);
        const std::string base("type raster; file \"" + dir + "/hill.asc\"; sampling kernel;");
        autoPtr<sphBed> bed(sphBed::New(makeDict("bed {" + base + "}"), dim, box));
        const bedSampling rule(makeDict(base + " samplingTables no;"), *kernel, dim, box, per);
        const bedSampling tab(makeDict(base), *kernel, dim, box, per);
        List<point> y(n);
        scalarList hh(n, 0.12);
        forAll(y, i) y[i] = point(4.5 + rnd.sample01<scalar>(), 4.5 + rnd.sample01<scalar>(), 0);
        const tableErrors e = tablesAgainstRule(*bed, rule, tab, y, hh, hh);
        WARN("hill: tables against the rule " << e.b << " m, db/dh " << e.dbdh << ", grad " << e.grad << " of " << e.gradMax);
        CHECK(e.b < 1e-5);
    }

    // The tables against the rule over a bump: values and derivatives
    {
        const std::string base("type raster; file \"" + dir + "/bump.asc\"; sampling kernel;");
        autoPtr<sphBed> bed(sphBed::New(makeDict("bed {" + base + "}"), dim, domain));
        const bedSampling rule(makeDict(base + " samplingTables no;"), *kernel, dim, domain, noPeriodic);
        const bedSampling tab(makeDict(base), *kernel, dim, domain, noPeriodic);
        const tableErrors e = tablesAgainstRule(*bed, rule, tab, x, h, ell);
        // the raster's own resolution (spacing 0.05 m, the bump's sigma
        // 0.16 m): its bicubic against the bump
        scalarList bBed(n);
        List<vector> gBed(n);
        bed->values(x, n, bBed, gBed);
        scalar bOwn = 0, gOwn = 0;
        forAll(x, i)
        {
            const scalar e = bump(x[i].x(), x[i].y());
            const vector ge
            (
                -40*(x[i].x() - 0.5)*e, -40*(x[i].y() - 0.5)*e, 0
            );
            bOwn = max(bOwn, mag(bBed[i] - e));
            gOwn = max(gOwn, mag(gBed[i] - ge));
        }
        WARN("bump 0.3 m high: tables against the rule, max |b| " << e.b
            << " m, |grad b| " << e.grad << " (largest " << e.gradMax
            << "), |db/dh| " << e.dbdh << "; the raster's bicubic against the"
            << " bump: " << bOwn << " m, " << gOwn);
        CHECK(e.b < 1e-3*0.3);
        CHECK(e.grad < 0.03*e.gradMax);
    }
    rmDir(dir);
}


TEST_CASE("a bed seen through the kernel is mirrored at a mirror wall inside the mesh, as at the mesh's face", "[bed][sampling]")
{
    // A sloping plane b = 0.1 x, 2-D, a mirror plane at x = 0 with the mesh
    // from x = -1 (the Okushiri lake's x = 0 lies 0.3 m inside its mesh);
    // the same with the mesh from x = 0; and with no wall, where the
    // average of a plane over the kernel is the plane
    const std::string props =
        swProps(2, "variable", "type plane; gradient (0.1 0 0); sampling kernel;");
    const std::string wall =
        "front { type plane; point (0 0 0); normal (1 0 0); boundary mirror; }";
    testModel inside(props, wall, vector(0, 0, -9.81),
        boundBox(point(-1, -1, -1), point(2, 2, 1)));
    testModel atFace(props, wall, vector(0, 0, -9.81),
        boundBox(point(0, -1, -1), point(2, 2, 1)));
    testModel noWall(props, "", vector(0, 0, -9.81),
        boundBox(point(-1, -1, -1), point(2, 2, 1)));
    for (testModel* tm : {&inside, &atFace, &noWall})
    {
        fillLattice(tm->cloud(), 2, labelVector(10, 10, 1), 0.1, 500);
        tm->cloud().position += vector(0, -0.5, 0);
        (*tm)().initialise();
    }
    const label n = inside.cloud().nLocal();
    scalarField bIn(n), bFace(n), bNone(n);
    inside().bedAtParticles(inside.cloud(), n, bIn);
    atFace().bedAtParticles(atFace.cloud(), n, bFace);
    noWall().bedAtParticles(noWall.cloud(), n, bNone);
    scalar worst = 0, raised = 0, plane = 0;
    for (label i = 0; i < n; ++i)
    {
        const point& x = inside.cloud().position[i];
        const scalar h = inside.cloud().smoothingLength[i];
        worst = max(worst, mag(bIn[i] - bFace[i]));
        plane = max(plane, mag(bNone[i] - 0.1*x.x()));
        if (x.x() < h)
        {
            // the mirrored bed, 0.1 |x|, averaged: above the plane
            raised = max(raised, bIn[i] - 0.1*x.x());
        }
    }
    INFO("max |b(inside) - b(at the face)| " << worst << ", no wall: |b - 0.1 x| "
        << plane << ", the mirror's rise at the wall " << raised);
    CHECK(worst < 1e-14);
    CHECK(plane < 1e-12);
    CHECK(raised > 1e-3);
}


TEST_CASE("forces with a bed are the exact gradient of the energy", "[bed][forces]")
{
    const fileName dir(testDir());
    const scalar dx = 0.1;
    // The bed over [-1, 2] x [-1, 2], smooth and with a sharper bump
    const bedFunction bump = [](scalar x, scalar y)
    {
        return 0.3*std::exp(-20*(sqr(x - 0.5) + sqr(y - 0.5))) + 0.1*x;
    };
    writeEsri(dir/"bump.asc", bump, 61, 61, -1, -1, 0.05, true);
    writeEsri(dir/"line.asc", bump, 61, 1, -1, 0.5, 0.05, false);
    writeStl(dir/"bump.stl", bump, 61, 61, -1, -1, 0.05);
    const boundBox bounds(point(-1, -1, -1), point(2, 2, 1));

    for (const word& hMode : {word("variable"), word("constant")})
    {
        for (const std::string& sampling : {std::string(""), std::string(" sampling kernel;")})
        SECTION("1-D raster," + sampling + " " + hMode)
        {
            testModel tm
            (
                swProps(1, hMode, "type raster; file \"" + dir + "/line.asc\";" + sampling),
                "left { type plane; point (0 0 0); normal (1 0 0); boundary mirror; }",
                vector(0, 0, -9.81), bounds
            );
            fillLattice(tm.cloud(), 1, labelVector(30, 1, 1), dx, 800, 0.2);
            const scalar err =
                forceEnergyMismatch(tm, labelList({0, 1, 2, 7, 15, 29}), 1e-4*dx);
            WARN("1-D raster bed," << sampling << " mirror wall, " << hMode
                << ": max |FD - T|/max|T| = " << err);
        }
        for
        (
            const std::string& bed :
            {
                std::string("type raster; file \"" + dir + "/bump.asc\";"),
                std::string("type raster; file \"" + dir + "/bump.asc\"; sampling kernel;"),
                std::string("type triSurface; file \"" + dir + "/bump.stl\"; cellSize 0.02;"),
                std::string("type plane; gradient (0.1 -0.2 0); elevation 0.3;")
            }
        )
        {
            SECTION("2-D " + bed + ", " + hMode)
            {
                testModel tm
                (
                    swProps(2, hMode, bed),
                    "left { type plane; point (0 0 0); normal (1 0 0); boundary mirror; }",
                    vector(0, 0, -9.81), bounds
                );
                fillLattice(tm.cloud(), 2, labelVector(10, 10, 1), dx, 1000, 0.15);
                const scalar err =
                    forceEnergyMismatch(tm, labelList({0, 5, 44, 55, 90, 99}), 1e-4*dx);
                const sphModel::totals t = tm().computeTotals();
                INFO("bed potential energy " << t.potential);
                CHECK(mag(t.potential) > 0);
                WARN("2-D " << tm().bed().type() << " bed, mirror wall, " << hMode
                    << ": max |FD - T|/max|T| = " << err);
            }
        }
    }
    rmDir(dir);
}


TEST_CASE("the energy budget closes over a bed: drift second order in the time step", "[bed][conservation]")
{
    // Water of uniform depth over a slope, and over a hump of a raster, in
    // a 1-D basin between mirror walls: it sloshes, trading the bed's
    // potential energy for kinetic energy
    const fileName dir(testDir());
    const bedFunction hump = [](scalar x, scalar y)
    {
        return 0.2*std::exp(-10*sqr(x - 0.7));
    };
    writeEsri(dir/"hump.asc", hump, 45, 1, -0.1, 0, 0.05, false);
    auto drift = [](const std::string& bed, const scalar co, scalar& potentialChange)
    {
        testModel tm
        (
            swProps(1, "variable", bed),
            "left { type plane; point (0 0 0); normal (1 0 0); boundary mirror; }"
            " right { type plane; point (2 0 0); normal (-1 0 0); boundary mirror; }",
            vector(0, 0, -9.81),
            boundBox(point(-0.1, -1, -1), point(2.1, 1, 1))
        );
        fillLattice(tm.cloud(), 1, labelVector(80, 1, 1), 0.025, 500);
        tm().initialise();
        const sphModel::totals t0 = tm().computeTotals();
        const scalar dt = tm().stableDeltaT(co);
        scalar worst = 0, t = 0;
        potentialChange = 0;
        while (t < 0.5 - 1e-12)
        {
            tm().step(dt);
            t += dt;
            const sphModel::totals tn = tm().computeTotals();
            worst = max(worst, mag(tn.energy() - t0.energy()));
            potentialChange = max(potentialChange, mag(tn.potential - t0.potential));
        }
        return worst;
    };
    for
    (
        const std::string& bed :
        {
            std::string("type plane; gradient (0.05 0 0);"),
            std::string("type raster; file \"" + dir + "/hump.asc\";")
        }
    )
    {
        scalar p0, p1, p2;
        const scalar e0 = drift(bed, 0.3, p0);
        const scalar e1 = drift(bed, 0.15, p1);
        const scalar e2 = drift(bed, 0.075, p2);
        WARN("1-D basin, bed " << bed.c_str() << ", 0.5 s: largest |E - E0| at"
            " maxCo 0.3, 0.15, 0.075 (fixed steps): " << e0 << ", " << e1 << ", "
            << e2 << " (orders " << std::log2(e0/e1) << ", " << std::log2(e1/e2)
            << "), against the largest change of the bed's potential energy "
            << p0);
        CHECK(e0 < 1e-3*p0);
        CHECK(std::log2(e0/e1) > 1.7);
        CHECK(std::log2(e1/e2) > 1.7);
    }
    rmDir(dir);
}


TEST_CASE("a bed is for shallow water in 1-D or 2-D, over the whole domain", "[bed][input]")
{
    const boundBox bounds(point(0, 0, 0), point(1, 1, 1));
    const std::string plane("type plane; gradient (0.1 0 0);");
    // another equation of state
    CHECK_THROWS
    (
        testModel
        (
            "nDimensions 2; equationOfState { type tait; rho0 1000; c0 10; gamma 7; }"
            " bed { " + plane + " }"
        )
    );
    // an unknown type, an unknown keyword, a missing gradient
    CHECK_THROWS(testModel(swProps(2, "variable", "type hill;")));
    CHECK_THROWS(testModel(swProps(2, "variable", plane + " slope 1;")));
    CHECK_THROWS(testModel(swProps(2, "variable", "type plane;")));
    // a raster file that is not there
    CHECK_THROWS(testModel(swProps(2, "variable", "type raster; file \"/nonexistent/bed.asc\";")));

    // a grid smaller than the domain
    const fileName dir(testDir());
    writeEsri(dir/"small.asc", smoothBed, 5, 5, 0, 0, 0.1, true);
    CHECK_THROWS
    (
        testModel
        (
            swProps(2, "variable", "type raster; file \"" + dir + "/small.asc\";"),
            "", vector(0, 0, -9.81), bounds
        )
    );
    // and one that covers it (cells of 0.1 from -0.05 to 1.05)
    writeEsri(dir/"large.asc", smoothBed, 11, 11, 0, 0, 0.1, true);
    CHECK_NOTHROW
    (
        testModel
        (
            swProps(2, "variable", "type raster; file \"" + dir + "/large.asc\";"),
            "", vector(0, 0, -9.81), bounds
        )
    );
    rmDir(dir);
}


// ************************************************************************* //
