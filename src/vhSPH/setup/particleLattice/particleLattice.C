/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "particleLattice.H"
#include "DynamicList.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleLattice::particleLattice
(
    const label dim,
    const type latticeType,
    const scalar dx,
    const point& origin
)
:
    dim_(dim),
    type_(latticeType),
    dx_(dx),
    origin_(origin)
{
    if (type_ != type::square && dim_ != 2)
    {
        FatalErrorInFunction
            << "Hexagonal and polar lattices are 2-D; this case has " << dim_
            << " dimension(s)" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::particleLattice::siteVolume() const
{
    if (type_ == type::hexagonal)
    {
        return 0.5*std::sqrt(3.0)*dx_*dx_;
    }
    return pow(dx_, dim_);
}


Foam::scalar Foam::particleLattice::siteVolume(const point& p) const
{
    if (type_ != type::polar)
    {
        return siteVolume();
    }
    const scalar r = std::hypot(p.x() - origin_.x(), p.y() - origin_.y());
    const label k = label(r/dx_);
    const scalar rk = (k + 0.5)*dx_;
    const label nk = max(label(1), label(std::round(constant::mathematical::twoPi*rk/dx_)));
    return constant::mathematical::twoPi*rk*dx_/nk;
}


Foam::pointField Foam::particleLattice::sites(const boundBox& box) const
{
    DynamicList<point> result;

    if (type_ == type::polar)
    {
        // Rings about the origin out to the box's farthest corner
        scalar rMax = 0;
        for (label c = 0; c < 4; ++c)
        {
            const scalar x = (c & 1) ? box.max().x() : box.min().x();
            const scalar y = (c & 2) ? box.max().y() : box.min().y();
            rMax = max(rMax, std::hypot(x - origin_.x(), y - origin_.y()));
        }
        const scalar z = 0.5*(box.min().z() + box.max().z());
        for (label k = 0; (k + 0.5)*dx_ < rMax; ++k)
        {
            const scalar rk = (k + 0.5)*dx_;
            const label nk =
                max(label(1), label(std::round(constant::mathematical::twoPi*rk/dx_)));
            // stagger the rings
            const scalar phase = 0.5*(k % 2);
            for (label j = 0; j < nk; ++j)
            {
                const scalar a = constant::mathematical::twoPi*(j + phase)/nk;
                const point p(origin_.x() + rk*std::cos(a), origin_.y() + rk*std::sin(a), z);
                if (box.contains(p))
                {
                    result.append(p);
                }
            }
        }
        return pointField(std::move(result));
    }

    // Row spacing and the offset of odd rows
    const scalar dy = type_ == type::hexagonal ? 0.5*std::sqrt(3.0)*dx_ : dx_;

    const point& lo = box.min();
    const point& hi = box.max();

    auto range = [](const scalar a, const scalar b, const scalar o, const scalar d)
    {
        // indices k with o + (k + 1/2) d in [a, b)
        return std::make_pair
        (
            label(std::ceil((a - o)/d - 0.5 - 1e-9)),
            label(std::ceil((b - o)/d - 0.5 - 1e-9)) - 1
        );
    };

    const auto rx = range(lo.x(), hi.x(), origin_.x(), dx_);
    const auto ry = dim_ > 1 ? range(lo.y(), hi.y(), origin_.y(), dy) : std::make_pair(label(0), label(0));
    const auto rz = dim_ > 2 ? range(lo.z(), hi.z(), origin_.z(), dx_) : std::make_pair(label(0), label(0));

    for (label kz = rz.first; kz <= rz.second; ++kz)
    {
        for (label ky = ry.first; ky <= ry.second; ++ky)
        {
            const scalar shift =
                (type_ == type::hexagonal && (ky % 2 != 0)) ? 0.5*dx_ : 0;
            for (label kx = rx.first - 1; kx <= rx.second + 1; ++kx)
            {
                point p(origin_.x() + (kx + 0.5)*dx_ + shift, 0, 0);
                if (dim_ > 1) p.y() = origin_.y() + (ky + 0.5)*dy;
                else p.y() = 0.5*(lo.y() + hi.y());
                if (dim_ > 2) p.z() = origin_.z() + (kz + 0.5)*dx_;
                else p.z() = 0.5*(lo.z() + hi.z());

                if (p.x() >= lo.x() && p.x() < hi.x())
                {
                    result.append(p);
                }
            }
        }
    }
    return pointField(std::move(result));
}


Foam::scalar Foam::particleLattice::kernelSum
(
    const sphKernel& kernel,
    const scalar h
) const
{
    const scalar reach = kernel.supportRadius()*h;
    const scalar dy = type_ == type::hexagonal ? 0.5*std::sqrt(3.0)*dx_ : dx_;
    const label nx = label(reach/dx_) + 2;
    const label ny = dim_ > 1 ? label(reach/dy) + 2 : 0;
    const label nz = dim_ > 2 ? nx : 0;

    scalar sum = 0;
    for (label kz = -nz; kz <= nz; ++kz)
    {
        for (label ky = -ny; ky <= ny; ++ky)
        {
            const scalar shift =
                (type_ == type::hexagonal && (ky % 2 != 0)) ? 0.5*dx_ : 0;
            for (label kx = -nx; kx <= nx; ++kx)
            {
                const scalar x = kx*dx_ + shift;
                const scalar y = ky*dy;
                const scalar z = kz*dx_;
                sum += kernel.W(std::sqrt(x*x + y*y + z*z), h);
            }
        }
    }
    return sum;
}


Foam::scalar Foam::particleLattice::smoothingLength
(
    const sphKernel& kernel,
    const scalar hRatio
) const
{
    const scalar target = pow(hRatio, dim_);
    auto F = [&](const scalar h)
    {
        return pow(h, dim_)*kernelSum(kernel, h) - target;
    };

    // h^d L(h) grows with h; bracket around hRatio siteVolume^(1/d)
    const scalar h0 = hRatio*pow(siteVolume(), 1.0/dim_);
    scalar a = 0.5*h0, b = 2*h0;
    for (label iter = 0; iter < 200 && b - a > 1e-15*h0; ++iter)
    {
        const scalar m = 0.5*(a + b);
        (F(m) < 0 ? a : b) = m;
    }
    return 0.5*(a + b);
}


Foam::scalar Foam::particleLattice::calibratedMass
(
    const sphKernel& kernel,
    const scalar hRatio,
    const scalar rho
) const
{
    return rho/kernelSum(kernel, smoothingLength(kernel, hRatio));
}


// ************************************************************************* //
