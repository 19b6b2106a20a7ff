/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    The Catmull-Rom evaluation of bedGrid, inline for the particle loops.

\*---------------------------------------------------------------------------*/

#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline void Foam::bedGrid::locate
(
    const scalar x,
    const scalar x0,
    const scalar d,
    const label n,
    label& i,
    scalar& t
)
{
    // The cell [i, i + 1] of x, i in [0, n - 2]; beyond the end nodes the
    // end cell's cubic goes on (within the coverage, half a cell at most)
    const scalar s = (x - x0)/d;
    const scalar fl = std::floor(s);
    i = fl < 0 ? 0 : fl > n - 2 ? n - 2 : label(fl);
    t = s - i;
}


inline void Foam::bedGrid::weights(const scalar t, scalar w[4], scalar dw[4])
{
    const scalar t2 = t*t, t3 = t2*t;
    w[0] = 0.5*(-t3 + 2*t2 - t);
    w[1] = 0.5*(3*t3 - 5*t2 + 2);
    w[2] = 0.5*(-3*t3 + 4*t2 + t);
    w[3] = 0.5*(t3 - t2);
    dw[0] = 0.5*(-3*t2 + 4*t - 1);
    dw[1] = 0.5*(9*t2 - 10*t);
    dw[2] = 0.5*(-9*t2 + 8*t + 1);
    dw[3] = 0.5*(3*t2 - 2*t);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::scalar Foam::bedGrid::value(const point& p, vector& gradient) const
{
    label i, j;
    scalar s, t;
    locate(p.x(), x0_, dx_, nx_, i, s);
    locate(p.y(), y0_, dy_, ny_, j, t);
    scalar wx[4], dwx[4], wy[4], dwy[4];
    weights(s, wx, dwx);
    weights(t, wy, dwy);

    // rows j - 1 .. j + 2, columns i - 1 .. i + 2 of the padded grid
    const label stride = nx_ + 2;
    const scalar* row = padded_.cdata() + i + j*stride;
    scalar b = 0, bx = 0, by = 0;
    for (label c = 0; c < 4; ++c, row += stride)
    {
        const scalar r = wx[0]*row[0] + wx[1]*row[1] + wx[2]*row[2] + wx[3]*row[3];
        const scalar rx = dwx[0]*row[0] + dwx[1]*row[1] + dwx[2]*row[2] + dwx[3]*row[3];
        b += wy[c]*r;
        bx += wy[c]*rx;
        by += dwy[c]*r;
    }
    gradient = vector(bx/dx_, by/dy_, 0);
    return b;
}


inline Foam::scalar Foam::bedGrid::value(const point& p) const
{
    vector unused;
    return value(p, unused);
}


// ************************************************************************* //
