/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    Kernels: normalisation, derivatives against finite differences, eq. (17),
    continuity and compact support, and the inline pair-loop functions
    against the run-time selected kernel.

\*---------------------------------------------------------------------------*/

#include "testHelpers.H"
#include "sphKernel.H"
#include "kernelShapes.H"
#include "gaussLegendre.H"
#include "mathematicalConstants.H"

using namespace Foam;
using namespace vhSPHTest;

namespace
{

//- Integral of W over R^d with h = h0, by Gauss-Legendre split at q = 1
scalar kernelIntegral(const sphKernel& k, const scalar h0)
{
    const gaussLegendre rule(24);
    const label d = k.dim();
    auto radial = [&](const scalar r)
    {
        const scalar W = k.W(r, h0);
        return d == 1 ? 2*W
             : d == 2 ? constant::mathematical::twoPi*r*W
             : 4*constant::mathematical::pi*r*r*W;
    };
    return rule.integrate(radial, 0, h0, 4)
         + rule.integrate(radial, h0, 2*h0, 4);
}

} // End anonymous namespace


TEST_CASE("kernels integrate to one in 1, 2 and 3 dimensions", "[kernel]")
{
    for (const word& name : kernelNames())
    {
        for (label d = 1; d <= 3; ++d)
        {
            autoPtr<sphKernel> k = sphKernel::New(name, d);
            const scalar tol = d == 3 ? 1e-8 : 1e-10;
            for (const scalar h0 : {0.37, 1.0, 2.9})
            {
                INFO(name << " d=" << d << " h=" << h0);
                CHECK(std::abs(kernelIntegral(*k, h0) - 1) < tol);
            }
        }
    }
}


TEST_CASE("dW/dr and dW/dh agree with central differences", "[kernel]")
{
    const scalar h0 = 0.7;
    for (const word& name : kernelNames())
    {
        for (label d = 1; d <= 3; ++d)
        {
            autoPtr<sphKernel> k = sphKernel::New(name, d);
            for (scalar q = 0.05; q < 1.96; q += 0.0373)
            {
                const scalar r = q*h0;
                const scalar dr = 1e-5*h0;
                const scalar fdR = (k->W(r + dr, h0) - k->W(r - dr, h0))/(2*dr);
                const scalar fdH = (k->W(r, h0 + dr) - k->W(r, h0 - dr))/(2*dr);
                INFO(name << " d=" << d << " q=" << q);
                CHECK(relDiff(k->dWdr(r, h0), fdR) < 1e-6);
                CHECK(relDiff(k->dWdh(r, h0), fdH) < 1e-6);

                // eq. (17)
                const scalar eq17 = -(d*k->W(r, h0) + r*k->dWdr(r, h0))/h0;
                CHECK(relDiff(k->dWdh(r, h0), eq17, 1e-300) < 1e-13);
            }
        }
    }
}


TEST_CASE("W and dW/dr are continuous and vanish at and beyond 2h", "[kernel]")
{
    const scalar h0 = 1.3;
    for (const word& name : kernelNames())
    {
        for (label d = 1; d <= 3; ++d)
        {
            autoPtr<sphKernel> k = sphKernel::New(name, d);
            INFO(name << " d=" << d);

            // Vanish at and beyond the support
            for (const scalar q : {2.0, 2.0 + 1e-12, 2.5, 10.0})
            {
                CHECK(k->W(q*h0, h0) == 0);
                CHECK(k->dWdr(q*h0, h0) == 0);
                CHECK(k->dWdh(q*h0, h0) == 0);
            }
            // Approach zero continuously at the support
            const scalar eps = 1e-7;
            CHECK(std::abs(k->W((2 - eps)*h0, h0)) < 1e-18);
            CHECK(std::abs(k->dWdr((2 - eps)*h0, h0)) < 1e-12);

            // No jump anywhere, the piece boundary q = 1 included
            scalarList qs;
            for (label i = 1; i < 200; ++i) qs.append(0.01*i);
            qs.append(1.0);
            for (const scalar q : qs)
            {
                const scalar dq = 1e-10;
                CHECK(std::abs(k->W((q + dq)*h0, h0) - k->W((q - dq)*h0, h0)) < 1e-8);
                CHECK(std::abs(k->dWdr((q + dq)*h0, h0) - k->dWdr((q - dq)*h0, h0)) < 1e-8);
            }
            // Positive inside the support, decreasing
            for (scalar q = 0; q < 1.99; q += 0.01)
            {
                CHECK(k->W(q*h0, h0) > 0);
                CHECK(k->dWdr((q + 0.005)*h0, h0) < 0);
            }
        }
    }
}


namespace
{

template<class Shape>
void checkInlineAgainstVirtual(const word& name)
{
    typedef kernelShapes::kernelFunctions<Shape> K;
    autoPtr<sphKernel> k = sphKernel::New(name, Shape::dim);
    const scalar h0 = 0.83;
    // Relative to the kernel's own scale, so that round-off in values
    // near zero (q -> 2) does not count
    const scalar scaleW = k->W(0, h0);
    const scalar scaleD = scaleW/h0;
    for (scalar q = 0; q < 2.2; q += 0.0117)
    {
        const scalar r = q*h0;
        INFO(name << " d=" << Shape::dim << " q=" << q);
        CHECK(relDiff(K::W(r, 1/h0), k->W(r, h0), scaleW) < 1e-13);
        CHECK(relDiff(K::dWdr(r, 1/h0), k->dWdr(r, h0), scaleD) < 1e-13);
        CHECK(relDiff(K::dWdh(r, 1/h0), k->dWdh(r, h0), scaleD) < 1e-12);
        if (r > 0)
        {
            CHECK(relDiff(K::dWdrOverR(r, 1/h0)*r, k->dWdr(r, h0), scaleD) < 1e-12);
        }
        scalar f, df;
        Shape::fdf(q, f, df);
        CHECK(relDiff(f, Shape::f(q), 1e-300) < 1e-14);
        CHECK(relDiff(df, Shape::df(q), 1e-300) < 1e-14);
    }
}

} // End anonymous namespace


TEST_CASE("inline pair-loop kernel functions match the selected kernel", "[kernel]")
{
    using namespace kernelShapes;
    checkInlineAgainstVirtual<cubicSpline<1>>("cubicSpline");
    checkInlineAgainstVirtual<cubicSpline<2>>("cubicSpline");
    checkInlineAgainstVirtual<cubicSpline<3>>("cubicSpline");
    checkInlineAgainstVirtual<wendlandC2<1>>("wendlandC2");
    checkInlineAgainstVirtual<wendlandC2<2>>("wendlandC2");
    checkInlineAgainstVirtual<wendlandC2<3>>("wendlandC2");
    checkInlineAgainstVirtual<wendlandC4<1>>("wendlandC4");
    checkInlineAgainstVirtual<wendlandC4<2>>("wendlandC4");
    checkInlineAgainstVirtual<wendlandC4<3>>("wendlandC4");
}


TEST_CASE("unknown kernel names and dimensions are fatal", "[kernel][input]")
{
    CHECK_THROWS_AS(sphKernel::New("cubicSplin", 2), Foam::error);
    CHECK_THROWS_AS(sphKernel::New("cubicSpline", 4), Foam::error);
    CHECK_THROWS_AS(sphKernel::New("cubicSpline", 0), Foam::error);

    const dictionary dict(makeDict("kernel gaussian;"));
    CHECK_THROWS_AS(sphKernel::New(dict, 2), Foam::error);

    const dictionary noKernel(makeDict("kernal cubicSpline;"));
    CHECK_THROWS_AS(sphKernel::New(noKernel, 2), Foam::error);
}


// ************************************************************************* //
