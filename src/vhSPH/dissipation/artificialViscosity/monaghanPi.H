/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Function
    Foam::monaghanPi

Description
    Monaghan's (1992) artificial viscosity of a pair that approaches
    (v_IJ . x_IJ < 0):
        Pi_IJ = (-alpha cBar mu_IJ + beta mu_IJ^2)/rhoBar,
        mu_IJ = hBar v_IJ . x_IJ/(r^2 + 0.01 hBar^2),
    with bars the means of the pair.  The acceleration of I is
    -sum_J m_J Pi_IJ grad_I Wbar, with Wbar the mean of the two kernels.

SourceFiles
    monaghanPi.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_monaghanPi_H
#define vhSPH_monaghanPi_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Pi_IJ for vx = v_IJ . x_IJ < 0 (the caller tests the sign), squared
//- distance r2, smoothing lengths, sound speeds and densities of the pair
inline scalar monaghanPi
(
    const scalar vx,
    const scalar r2,
    const scalar hi,
    const scalar hj,
    const scalar ci,
    const scalar cj,
    const scalar rhoi,
    const scalar rhoj,
    const scalar alpha,
    const scalar beta
)
{
    const scalar hBar = 0.5*(hi + hj);
    const scalar mu = hBar*vx/(r2 + 0.01*hBar*hBar);
    return (-alpha*0.5*(ci + cj)*mu + beta*mu*mu)/(0.5*(rhoi + rhoj));
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
