/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Namespace
    Foam::particleRelations

Description
    What one particle obeys on its own, apart from its neighbours (SWIFT's
    split of what a particle does from what a pair does):
      - hFromDensity  h = (C/rho)^(1/d), C = rho h^d = hRatio^d m  (eqs. 8, 9)
      - spacing       (m/rho)^(1/d), the side of the particle's volume: h/hRatio
      - cflTimeScale  h/(c + |v|), the particle's part of the CFL step (62)

SourceFiles
    particleRelations.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_particleRelations_H
#define vhSPH_particleRelations_H

#include "scalar.H"
#include "label.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace particleRelations
{

//- h = (C/rho)^(1/Dim), with C = rho h^d constant (eqs. 8, 9)
template<int Dim>
inline scalar hFromDensity(const scalar C, const scalar rho)
{
    const scalar ratio = C/rho;
    return Dim == 1 ? ratio : Dim == 2 ? std::sqrt(ratio) : std::cbrt(ratio);
}


//- The same for a dimension known at run time
inline scalar hFromDensity(const scalar C, const scalar rho, const label dim)
{
    return
        dim == 1 ? hFromDensity<1>(C, rho)
      : dim == 2 ? hFromDensity<2>(C, rho)
      : hFromDensity<3>(C, rho);
}


//- The floor hMin on h, C1 over a relative width w (0 < w < 1):
//-     h = hMin g(s),  s = hRho/hMin,
//-     g = s (s >= 1 + w),  1 + (s - 1 + w)^2/(4w) (|s - 1| < w),  1 (s <= 1 - w),
//- with slope = dh/dhRho = g'(s) in [0, 1]; h >= max(hRho, hMin).  A NaN
//- hRho gives a NaN h
inline scalar flooredH
(
    const scalar hRho,
    const scalar hMin,
    const scalar w,
    scalar& slope
)
{
    const scalar s = hRho/hMin;
    if (s >= 1 + w)
    {
        slope = 1;
        return hRho;
    }
    if (s <= 1 - w)
    {
        slope = 0;
        return hMin;
    }
    const scalar t = s - 1 + w;
    slope = t/(2*w);
    return hMin*(1 + t*t/(4*w));
}


//- The particle's spacing (m/rho)^(1/d), the side of the volume m/rho it
//- stands for: h(rho) of eq. (9) with C = m, h/hRatio
inline scalar spacing(const scalar m, const scalar rho, const label dim)
{
    return hFromDensity(m, rho, dim);
}


//- h/(c + |v|): the stable step of eq. (62) is maxCo times its minimum
//- over the particles (GREAT for a particle at rest without sound speed)
inline scalar cflTimeScale(const scalar h, const scalar c, const scalar speed)
{
    const scalar s = c + speed;
    return s > 0 ? h/s : GREAT;
}

} // End namespace particleRelations
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
