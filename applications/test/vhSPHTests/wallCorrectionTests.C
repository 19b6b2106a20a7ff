/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    Wall correction gamma(eps): end values, gamma' against finite
    differences, the table against its reference, and the exact gamma
    against an independent brute-force integral of W over the half-line,
    half-plane and half-space (in polar/spherical coordinates).  And the
    Gamma of polygon and polyline walls along paths past their corners,
    and the contact barrier's stable step for a particle closing on a wall.

\*---------------------------------------------------------------------------*/

#include "testHelpers.H"
#include "sphKernel.H"
#include "wallCorrection.H"
#include "gaussLegendre.H"
#include "mathematicalConstants.H"
#include "sphWall.H"
#include "contactBarrier.H"

using namespace Foam;
using namespace vhSPHTest;

namespace
{

//- Brute force: integral of W (h = 1) over the points at signed distance
//  > -eps along the normal, i.e. the fluid side of a wall at distance eps.
//  Radial integral of W times the measure of the admitted directions.
scalar bruteForceGamma(const sphKernel& k, const scalar eps)
{
    using constant::mathematical::pi;
    const gaussLegendre rule(32);
    const label d = k.dim();

    if (d == 1)
    {
        // int_{-eps}^{2} W(|s|) ds
        auto W = [&](const scalar s) { return k.W(mag(s), 1); };
        const scalar a = max(-eps, scalar(-2));
        scalar sum = 0;
        // split at the kinks s = -1, 0, 1
        scalarList cuts({a, -1, 0, 1, 2});
        for (label i = 0; i + 1 < cuts.size(); ++i)
        {
            const scalar lo = max(cuts[i], a);
            const scalar hi = cuts[i + 1];
            if (hi > lo) sum += rule.integrate(W, lo, hi, 8);
        }
        return sum;
    }

    // Measure of the directions with r cos(theta) > -eps, for r > eps >= 0:
    //   d = 2: pi + 2 arcsin(eps/r);   d = 3: 2 pi (1 + eps/r)
    auto measure = [&](const scalar r)
    {
        if (r <= eps) return d == 2 ? 2*pi : 4*pi;
        return d == 2 ? pi + 2*std::asin(eps/r) : 2*pi*(1 + eps/r);
    };
    auto integrand = [&](const scalar r)
    {
        return k.W(r, 1)*(d == 2 ? r : r*r)*measure(r);
    };

    // Split at r = eps (where the measure has a kink or square-root
    // behaviour) and r = 1; substitute r = lo + (hi - lo) u^2 on the pieces
    // that start at eps, which removes the square root in 2-D.
    scalarList cuts({0, 1, 2});
    if (eps > 0 && eps < 2) cuts = eps < 1 ? scalarList({0, eps, 1, 2})
                                           : scalarList({0, 1, eps, 2});
    scalar sum = 0;
    for (label i = 0; i + 1 < cuts.size(); ++i)
    {
        const scalar lo = cuts[i];
        const scalar hi = cuts[i + 1];
        auto mapped = [&](const scalar u)
        {
            return integrand(lo + (hi - lo)*u*u)*2*(hi - lo)*u;
        };
        sum += rule.integrate(mapped, 0, 1, 16);
    }
    return sum;
}


//- Brute force: gamma'(eps), the integral of W (h = 1) over the wall's
//  plane at distance eps (the derivative of the half-space integral with
//  respect to its bound): 1-D W(eps); 2-D the line integral
//  int W(sqrt(eps^2 + t^2)) dt; 3-D int 2 pi rho W(sqrt(eps^2 + rho^2)) drho.
//  Independent of gamma and of its table.
scalar bruteForceGammaPrime(const sphKernel& k, const scalar eps)
{
    using constant::mathematical::pi;
    const label d = k.dim();
    const scalar e = mag(eps);
    if (e >= 2) return 0;
    if (d == 1) return k.W(e, 1);
    const gaussLegendre rule(32);
    // t from 0 to sqrt(4 - e^2), split where r = 1; t = tMax u (2 - u) style
    // substitution is not needed: the integrand is smooth but for the kinks
    const scalar tMax = std::sqrt(4 - e*e);
    const scalar tOne = e < 1 ? std::sqrt(1 - e*e) : 0;
    auto integrand = [&](const scalar t)
    {
        const scalar r = std::sqrt(e*e + t*t);
        return d == 2 ? 2*k.W(r, 1) : 2*pi*t*k.W(r, 1);
    };
    // near t = tMax, W ~ (2 - r)^k: substitute t = tMax - (tMax - lo) u^2
    scalar sum = 0;
    if (tOne > 0) sum += rule.integrate(integrand, 0, tOne, 16);
    const scalar lo = tOne;
    auto mapped = [&](const scalar u)
    {
        return integrand(tMax - (tMax - lo)*u*u)*2*(tMax - lo)*u;
    };
    sum += rule.integrate(mapped, 0, 1, 16);
    return sum;
}

} // End anonymous namespace


TEST_CASE("gamma(0) = 1/2 and gamma(eps >= 2) = 1 for every kernel", "[wallCorrection]")
{
    const dictionary dict(makeDict("wallCorrection exact;"));
    for (const word& name : kernelNames())
    {
        for (label d = 1; d <= 3; ++d)
        {
            autoPtr<sphKernel> k = sphKernel::New(name, d);
            autoPtr<wallCorrection> wc = wallCorrection::New(dict, *k);
            INFO(name << " d=" << d);
            CHECK(std::abs(wc->gamma(0) - 0.5) < 1e-15);
            CHECK(wc->gamma(2) == 1);
            CHECK(wc->gamma(2.5) == 1);
            CHECK(wc->gammaPrime(2.5) == 0);
            CHECK(std::abs(wc->gamma(2 - 1e-9) - 1) < 1e-12);
            // behind the wall: gamma(-eps) = 1 - gamma(eps)
            CHECK(std::abs(wc->gamma(-0.3) + wc->gamma(0.3) - 1) < 1e-15);
            CHECK(wc->gamma(-2.5) == 0);

            // gamma'(eps) integrates to 1/2 and is the kernel's plane
            // integral at eps = 0 (positive, decreasing to 0 at 2)
            scalar prev = wc->gammaPrime(0);
            CHECK(prev > 0);
            for (scalar eps = 0.01; eps < 2; eps += 0.01)
            {
                const scalar gp = wc->gammaPrime(eps);
                CHECK(gp >= -1e-14);
                CHECK(gp <= prev + 1e-12);
                prev = gp;
            }
        }
    }
}


TEST_CASE("gamma' agrees with finite differences of gamma", "[wallCorrection]")
{
    for (const word& model : {word("exact"), word("paperFit")})
    {
        const dictionary dict(makeDict("wallCorrection " + model + ";"));
        for (const word& name : kernelNames())
        {
            for (label d = 1; d <= 3; ++d)
            {
                if (model == "paperFit" && d != 2) continue;
                autoPtr<sphKernel> k = sphKernel::New(name, d);
                autoPtr<wallCorrection> wc = wallCorrection::New(dict, *k);
                for (scalar eps = -1.9; eps < 1.99; eps += 0.0731)
                {
                    const scalar de = 1e-6;
                    const scalar fd =
                        (wc->gamma(eps + de) - wc->gamma(eps - de))/(2*de);
                    INFO(model << " " << name << " d=" << d << " eps=" << eps);
                    CHECK(relDiff(wc->gammaPrime(eps), fd, 1e-3) < 1e-6);
                }
            }
        }
    }
}


TEST_CASE("the table reproduces its reference gamma and gamma'", "[wallCorrection]")
{
    for (const word& model : {word("exact"), word("paperFit")})
    {
        const dictionary dict(makeDict("wallCorrection " + model + ";"));
        for (const word& name : kernelNames())
        {
            for (label d = 1; d <= 3; ++d)
            {
                if (model == "paperFit" && d != 2) continue;
                autoPtr<sphKernel> k = sphKernel::New(name, d);
                autoPtr<wallCorrection> wc = wallCorrection::New(dict, *k);
                scalar maxErr = 0, maxErrPrime = 0;
                for (scalar eps = 0; eps <= 2; eps += 0.00377)
                {
                    scalar g, gp;
                    wc->reference(eps, g, gp);
                    maxErr = max(maxErr, mag(wc->gamma(eps) - g));
                    maxErrPrime = max(maxErrPrime, mag(wc->gammaPrime(eps) - gp));
                }
                INFO(model << " " << name << " d=" << d);
                CHECK(maxErr < 1e-12);
                CHECK(maxErrPrime < 1e-8);
            }
        }
    }
}


TEST_CASE("exact gamma equals a brute-force half-space integral of W", "[wallCorrection]")
{
    const dictionary dict(makeDict("wallCorrection exact;"));
    for (const word& name : kernelNames())
    {
        for (label d = 1; d <= 3; ++d)
        {
            autoPtr<sphKernel> k = sphKernel::New(name, d);
            autoPtr<wallCorrection> wc = wallCorrection::New(dict, *k);
            scalar maxErr = 0;
            for (scalar eps = 0; eps < 2.05; eps += 0.0625)
            {
                maxErr = max(maxErr, mag(wc->gamma(eps) - bruteForceGamma(*k, eps)));
            }
            INFO(name << " d=" << d << " max |gamma - brute force| = " << maxErr);
            CHECK(maxErr < 1e-8);
        }
    }
}


TEST_CASE("exact gamma' equals a brute-force integral of W over the wall's plane", "[wallCorrection]")
{
    const dictionary dict(makeDict("wallCorrection exact;"));
    for (const word& name : kernelNames())
    {
        for (label d = 1; d <= 3; ++d)
        {
            autoPtr<sphKernel> k = sphKernel::New(name, d);
            autoPtr<wallCorrection> wc = wallCorrection::New(dict, *k);
            scalar maxErr = 0;
            for (scalar eps = 0.01; eps < 2.05; eps += 0.0625)
            {
                maxErr = max(maxErr, mag(wc->gammaPrime(eps) - bruteForceGammaPrime(*k, eps)));
            }
            INFO(name << " d=" << d << " max |gamma' - brute force| = " << maxErr);
            CHECK(maxErr < 1e-7);
        }
    }
}


TEST_CASE("the paper's table of gamma for 2-D kernels is reproduced", "[wallCorrection]")
{
    // ../shared/notes/paper-reading.md: gamma'(0) and gamma(1)
    const dictionary dict(makeDict("wallCorrection exact;"));
    autoPtr<sphKernel> cubic = sphKernel::New("cubicSpline", 2);
    autoPtr<wallCorrection> wcCubic = wallCorrection::New(dict, *cubic);
    CHECK(std::abs(wcCubic->gammaPrime(0) - 0.6821) < 1e-4);
    CHECK(std::abs(wcCubic->gamma(1) - 0.9626) < 1e-4);

    autoPtr<sphKernel> wendland = sphKernel::New("wendlandC2", 2);
    autoPtr<wallCorrection> wcW = wallCorrection::New(dict, *wendland);
    CHECK(std::abs(wcW->gammaPrime(0) - 0.7427) < 1e-4);
    CHECK(std::abs(wcW->gamma(1) - 0.9715) < 1e-4);

    const dictionary fitDict(makeDict("wallCorrection paperFit;"));
    autoPtr<wallCorrection> fit = wallCorrection::New(fitDict, *cubic);
    CHECK(std::abs(fit->gammaPrime(0) - 1.1748) < 1e-4);
    CHECK(std::abs(fit->gamma(1) - 0.9906) < 1e-4);

    // Report (not assert) how far the fit is from the cubic spline's gamma
    scalar maxDiff = 0, atEps = 0, maxDiffPrime = 0;
    for (scalar eps = 0; eps <= 2; eps += 0.001)
    {
        const scalar diff = mag(fit->gamma(eps) - wcCubic->gamma(eps));
        if (diff > maxDiff)
        {
            maxDiff = diff;
            atEps = eps;
        }
        maxDiffPrime =
            max(maxDiffPrime, mag(fit->gammaPrime(eps) - wcCubic->gammaPrime(eps)));
    }
    WARN("fit (50) vs exact 2-D cubic-spline gamma: max |difference| = "
        << maxDiff << " at eps = " << atEps
        << "; max |difference of gamma'| = " << maxDiffPrime);
}


TEST_CASE("wall correction input errors are fatal", "[wallCorrection][input]")
{
    autoPtr<sphKernel> k1 = sphKernel::New("cubicSpline", 1);
    CHECK_THROWS_AS
    (
        wallCorrection::New(makeDict("wallCorrection paperFit;"), *k1),
        Foam::error
    );
    autoPtr<sphKernel> k2 = sphKernel::New("cubicSpline", 2);
    CHECK_THROWS_AS
    (
        wallCorrection::New(makeDict("wallCorrection exactly;"), *k2),
        Foam::error
    );
}


namespace
{

//- Gamma = 1 - sum (1 - gamma(y/h)) of one point's contacts with a wall,
//- as the density solve combines them (wallContacts::gamma); and the
//- distance of the nearest
scalar wallGamma
(
    const sphWall& wall,
    const wallCorrection& wc,
    const point& p,
    const scalar h,
    scalar& nearest
)
{
    DynamicList<sphWall::contact> found;
    wall.contacts(vectorField(1, p), scalarField(1, 2*h), found);
    scalar Gamma = 1;
    nearest = GREAT;
    for (const sphWall::contact& c : found)
    {
        Gamma -= 1 - wc.gamma(c.distance/h);
        nearest = min(nearest, c.distance);
    }
    return Gamma;
}

} // End anonymous namespace


TEST_CASE("polygon and polyline walls: Gamma past a corner is continuous, and at a convex corner never below the nearest side's", "[wallCorrection][walls]")
{
    // A particle (h 0.1) moving at a small distance d past each corner of
    // a unit square, out of the corner's region (the vertex nearest) into
    // a side's.  Fluid outside, the corners are convex: the solid near the
    // particle lies behind the nearest side alone, so Gamma is at least
    // gamma(d/h) there (the vertex also counted as a side's end took the
    // solid twice: Gamma 2 gamma - 1, 0.06 at d = h/20, falling by the
    // vertex's share where the particle crossed into the side's region).
    // Fluid inside, the corners are concave: both sides count, as before.
    const scalar h = 0.1;
    autoPtr<sphKernel> k = sphKernel::New("wendlandC2", 2);
    autoPtr<wallCorrection> wc =
        wallCorrection::New(makeDict("wallCorrection exact;"), *k);
    const std::string square = "points ((0 0 0) (1 0 0) (1 1 0) (0 1 0));";
    const std::string bent = "points ((-1 0 0) (1 0 0) (1 -1 0));";  // turns away from the fluid above

    struct shape { std::string dict; bool convex; };
    for
    (
        const shape& s :
        {
            shape{"type polygon; " + square + " fluid outside;", true},
            shape{"type polygon; points ((0 0 0) (0 1 0) (1 1 0) (1 0 0)); fluid outside;", true},
            shape{"type polyline; " + bent + " fluid left;", true},
            shape{"type polygon; " + square + " fluid inside;", false}
        }
    )
    {
        autoPtr<sphWall> wall =
            sphWall::New("wall", makeDict(s.dict), 2, nullptr);
        // the corners of the square (the polyline's bend is at (1 0))
        for (const point& corner : {point(1, 0, 0), point(1, 1, 0), point(0, 1, 0), point(0, 0, 0)})
        {
            for (const scalar d : {0.005, 0.02, 0.08})
            {
                // out of the corner: along the side x = corner.x(), offset d
                // to the fluid's side, from 0.1 past the corner to 0.1 along
                // the side; inside, along the side from the corner inwards
                const scalar sx = corner.x() > 0.5 ? 1 : -1;
                const scalar sy = corner.y() > 0.5 ? 1 : -1;
                const scalar off = s.convex ? d : -d;
                scalar prev = -1, worstJump = 0, worstBelow = 0;
                for (label j = 0; j <= 2000; ++j)
                {
                    const scalar t = -0.1 + 0.2*j/2000;     // along the side
                    const point p
                    (
                        corner.x() + sx*off,
                        s.convex ? corner.y() - sy*t : corner.y() - sy*(d + 0.1 + t),
                        0
                    );
                    scalar nearest;
                    const scalar G = wallGamma(wall(), wc(), p, h, nearest);
                    if (prev >= 0) worstJump = max(worstJump, mag(G - prev));
                    if (s.convex && nearest < GREAT)
                    {
                        worstBelow = max(worstBelow, wc->gamma(nearest/h) - G);
                    }
                    prev = G;
                }
                INFO(s.dict << " corner (" << corner.x() << " " << corner.y() << ") d " << d);
                // a step of 1e-4 = h/1000: |dGamma| <= max gamma' dy/h ~ 1e-3
                CHECK(worstJump < 2e-3);
                CHECK(worstBelow < 1e-12);
            }
            if (s.dict.find("polyline") != std::string::npos) break;
        }
    }

    // Concave: near a corner inside the square both sides count in full
    autoPtr<sphWall> inside =
        sphWall::New("wall", makeDict("type polygon; " + square + " fluid inside;"), 2, nullptr);
    scalar nearest;
    const scalar G = wallGamma(inside(), wc(), point(0.03, 0.05, 0), h, nearest);
    CHECK(mag(G - (1 - (1 - wc->gamma(0.3)) - (1 - wc->gamma(0.5)))) < 1e-14);
}


TEST_CASE("the contact barrier's step is stable at the depth it reaches, and the largest such", "[walls][barrier]")
{
    // One shallow-water particle (2-D, depth 4 cm against the reference
    // 1 m: the barrier's reach is a fifth of its h) at distance y0 from a
    // wall, closing on it at speed v.  The step dt = maxCo T must be
    // stable where it takes the particle, dt <= maxCo/omega(y0 - v dt);
    // and it must be the largest such (up to the particle's CFL step):
    // bounded at the depth of a whole CFL move instead, the step collapsed
    // for a particle a little more than that move from the barrier (to
    // 5e-7 s against 8e-3 in a flood over a DEM, and the run stopped)
    const label dim = 2;
    const scalar hRatio = 1.3, rhoW = 1000, g = 9.81, maxCo = 0.3;
    const scalar rho = 40, dx = 0.04;
    const scalar cRef = std::sqrt(g*rhoW/rhoW);
    const contactBarrier barrier(makeDict("wallBarrier 0.25;"), true, rhoW, cRef, dim);

    sphCloud cloud;
    cloud.setSize(1);
    cloud.setHConstantPerMass(sqr(hRatio));
    cloud.mass[0] = rho*sqr(dx);
    cloud.density[0] = rho;
    cloud.smoothingLength[0] = hRatio*dx;
    cloud.soundSpeed[0] = std::sqrt(g*rho/rhoW);

    // the barrier's reach and stiffness, from its definition
    const scalar r0 = 0.25*std::sqrt(sqr(hRatio)*cloud.mass[0]/rhoW);
    const scalar K = sqr(cRef);
    auto stable = [&](const scalar y)
    {
        const scalar yc = max(y, 0.01*r0);
        if (yc >= r0) return GREAT;
        const scalar s = r0/yc - 1;
        return maxCo/std::sqrt(K*(2*r0*r0/pow4(yc) + 4*s*r0/pow3(yc)));
    };

    label nBinding = 0;
    for (const scalar v : {0.05, 0.2, 1.0})
    {
        cloud.velocity[0] = vector(0, -v, 0);
        const scalar dtParticle =
            maxCo*cloud.smoothingLength[0]/(cloud.soundSpeed[0] + v);
        for (label j = 1; j <= 400; ++j)
        {
            const scalar y0 = (r0 + 1.5*v*dtParticle)*j/400;
            wallContacts contacts;
            contacts.clear(1);
            contacts.distance.append(y0);
            contacts.normal.append(vector(0, 1, 0));
            contacts.wall.append(0);
            contacts.barrierOnly.append(0);
            contacts.offsets[1] = 1;

            // (the particle's CFL step bounds the step in any case)
            const scalar dt =
                min(maxCo*barrier.timeScale(cloud, contacts, maxCo), dtParticle);
            INFO("v " << v << " y0/r0 " << y0/r0 << " dt " << dt << " CFL step " << dtParticle);
            // stable where it goes
            CHECK(dt <= stable(y0 - v*dt)*(1 + 1e-9));
            // the largest: a step 1% longer is not, unless the CFL step
            // bounds it
            if (dt < dtParticle*(1 - 1e-12))
            {
                ++nBinding;
                CHECK(1.01*dt > stable(y0 - v*1.01*dt));
            }
        }
    }
    CHECK(nBinding > 100);
}


// ************************************************************************* //
