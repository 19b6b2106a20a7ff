/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "bedGrid.H"
#include "error.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The value beyond the end of a line of n nodes f[0], f[s], f[2s], ...
//- (stride s) before f[0]: Keys' 3 f0 - 3 f1 + f2 (n >= 3), linear (n = 2)
Foam::scalar beyond(const Foam::scalar* f, const Foam::label s, const Foam::label n)
{
    return n >= 3 ? 3*f[0] - 3*f[s] + f[2*s] : 2*f[0] - f[s];
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bedGrid::bedGrid()
:
    x0_(0),
    y0_(0),
    dx_(1),
    dy_(1),
    nx_(2),
    ny_(2),
    padded_(16, Zero),
    coverage_(),
    smoothing_(0)
{}


Foam::bedGrid::bedGrid
(
    const scalar x0,
    const scalar y0,
    const scalar dx,
    const scalar dy,
    const label nx,
    const label ny,
    const scalarField& values,
    const boundBox& coverage
)
:
    x0_(nx > 1 ? x0 : 0),
    y0_(ny > 1 ? y0 : 0),
    // one node in a direction: doubled, and a spacing so long that every
    // point is at the first node (b constant along it)
    dx_(nx > 1 ? dx : VGREAT),
    dy_(ny > 1 ? dy : VGREAT),
    nx_(max(nx, label(2))),
    ny_(max(ny, label(2))),
    padded_((nx_ + 2)*(ny_ + 2), Zero),
    coverage_(coverage),
    smoothing_(0)
{
    if (nx < 1 || ny < 1 || values.size() != nx*ny || !(dx_ > 0) || !(dy_ > 0))
    {
        FatalErrorInFunction
            << "A bed grid of " << nx << " x " << ny << " nodes, spacing "
            << dx << " x " << dy << ", with " << values.size() << " values"
            << nl << exit(FatalError);
    }

    // The nodes (a single row or column twice)
    const label stride = nx_ + 2;
    for (label j = 0; j < ny_; ++j)
    {
        for (label i = 0; i < nx_; ++i)
        {
            padded_[(i + 1) + (j + 1)*stride] =
                values[min(i, nx - 1) + min(j, ny - 1)*nx];
        }
    }

    // Boundary nodes: along x in every node row, then along y in every
    // column, the boundary columns included (so the corners are the tensor
    // product's)
    for (label j = 1; j <= ny_; ++j)
    {
        scalar* r = padded_.data() + j*stride;
        r[0] = beyond(r + 1, 1, nx_);
        r[nx_ + 1] = beyond(r + nx_, -1, nx_);
    }
    for (label i = 0; i < stride; ++i)
    {
        scalar* c = padded_.data() + i;
        c[0] = beyond(c + stride, stride, ny_);
        c[(ny_ + 1)*stride] = beyond(c + ny_*stride, -stride, ny_);
    }
}


Foam::bedGrid::bedGrid(const bedGrid& layout, const scalarField& values)
:
    bedGrid
    (
        layout.x0_, layout.y0_, layout.dx_, layout.dy_, layout.nx_, layout.ny_,
        values, layout.coverage_
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::pointField Foam::bedGrid::nodes() const
{
    pointField p(nx_*ny_);
    for (label j = 0; j < ny_; ++j)
    {
        for (label i = 0; i < nx_; ++i)
        {
            p[i + j*nx_] = point
            (
                dx_ < VGREAT ? x0_ + i*dx_ : x0_,
                dy_ < VGREAT ? y0_ + j*dy_ : y0_,
                0
            );
        }
    }
    return p;
}


Foam::bedGrid Foam::bedGrid::smoothed(const scalar sigma) const
{
    const label stride = nx_ + 2;
    scalarField values(nx_*ny_);
    for (label j = 0; j < ny_; ++j)
    {
        for (label i = 0; i < nx_; ++i)
        {
            values[i + j*nx_] = padded_[(i + 1) + (j + 1)*stride];
        }
    }

    // One direction: node i + k*step of a line of n, clamped to the line
    auto smoothAlong = [&](const scalar d, const label n, const label step,
                           const label nLines, const label lineStep)
    {
        if (n < 2 || !(sigma > 0.01*d)) return;     // (d = VGREAT: one node)
        const label kMax = label(std::ceil(4*sigma/d));
        scalarList w(kMax + 1);
        scalar wSum = 0;
        for (label k = 0; k <= kMax; ++k)
        {
            w[k] = std::exp(-0.5*sqr(k*d/sigma));
            wSum += (k ? 2 : 1)*w[k];
        }
        scalarList line(n);
        for (label l = 0; l < nLines; ++l)
        {
            scalar* f = values.data() + l*lineStep;
            for (label i = 0; i < n; ++i) line[i] = f[i*step];
            for (label i = 0; i < n; ++i)
            {
                scalar s = w[0]*line[i];
                for (label k = 1; k <= kMax; ++k)
                {
                    s += w[k]*(line[max(i - k, label(0))] + line[min(i + k, n - 1)]);
                }
                f[i*step] = s/wSum;
            }
        }
    };
    smoothAlong(dx_, nx_, 1, ny_, nx_);
    smoothAlong(dy_, ny_, nx_, nx_, 1);

    // A direction of one node (doubled in the padded grid) stays one
    const label nxOut = dx_ < VGREAT ? nx_ : 1;
    const label nyOut = dy_ < VGREAT ? ny_ : 1;
    scalarField out(nxOut*nyOut);
    for (label j = 0; j < nyOut; ++j)
    {
        for (label i = 0; i < nxOut; ++i)
        {
            out[i + j*nxOut] = values[i + j*nx_];
        }
    }
    bedGrid result
    (
        x0_, y0_,
        nxOut > 1 ? dx_ : 1, nyOut > 1 ? dy_ : 1,
        nxOut, nyOut,
        out,
        coverage_
    );
    result.smoothing_ = sigma;
    return result;
}


Foam::string Foam::bedGrid::description(const word& valueName) const
{
    // the nodes as given (a direction of one node is held twice) and six
    // digits, whatever the case's writePrecision
    const bool alongX = dx_ < VGREAT, alongY = dy_ < VGREAT;
    OStringStream os;
    os.precision(6);
    os  << (alongX ? nx_ : 1) << " x " << (alongY ? ny_ : 1) << " nodes";
    if (alongX && alongY)
    {
        os  << ", spacing " << dx_ << " x " << dy_;
    }
    else if (alongX || alongY)
    {
        os  << ", spacing " << (alongX ? dx_ : dy_) << " along "
            << (alongX ? "x" : "y");
    }
    os  << ", " << valueName.c_str() << " in [" << minValue() << ", "
        << maxValue() << "]";
    if (smoothing_ > 0)
    {
        os  << " (smoothed by a Gaussian of sigma " << smoothing_ << ")";
    }
    os  << ", bicubic Catmull-Rom";
    return os.str();
}


Foam::scalar Foam::bedGrid::minValue() const
{
    scalar m = VGREAT;
    const label stride = nx_ + 2;
    for (label j = 1; j <= ny_; ++j)
    {
        for (label i = 1; i <= nx_; ++i)
        {
            m = min(m, padded_[i + j*stride]);
        }
    }
    return m;
}


Foam::scalar Foam::bedGrid::maxValue() const
{
    scalar m = -VGREAT;
    const label stride = nx_ + 2;
    for (label j = 1; j <= ny_; ++j)
    {
        for (label i = 1; i <= nx_; ++i)
        {
            m = max(m, padded_[i + j*stride]);
        }
    }
    return m;
}


// ************************************************************************* //
