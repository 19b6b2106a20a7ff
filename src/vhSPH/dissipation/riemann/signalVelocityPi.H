/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Function
    Foam::signalVelocityPi

Description
    The artificial viscosity of Monaghan (1997, "SPH and Riemann solvers",
    J. Comput. Phys. 136, 298-307), in the form of Price (2012, J. Comput.
    Phys. 231, 759-794, eq. 40), for a pair that approaches (w < 0):
        Pi_IJ = -alpha v_sig w_IJ / (2 rhoBar),
        v_sig = c_I + c_J - beta w_IJ,    w_IJ = v_IJ . x_IJ/|x_IJ|,
    the dissipation of a Riemann solver between the two states, with the
    signal velocity of their waves.  Unlike Monaghan's 1992 form, it is
    linear in the jump of velocity along the line of centres (with the beta
    term for strong shocks), with no h/r weighting, so that a bore or a
    hydraulic jump is held without particles passing through each other.
    The acceleration of I is -sum_J m_J Pi_IJ grad_I Wbar.

SourceFiles
    signalVelocityPi.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_signalVelocityPi_H
#define vhSPH_signalVelocityPi_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Pi_IJ for vx = v_IJ . x_IJ < 0 (the caller tests the sign), at distance
//- r (kept above 1e-2 hBar), with the sound speeds and densities of the pair
inline scalar signalVelocityPi
(
    const scalar vx,
    const scalar r,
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
    const scalar w = vx/(r + 0.01*hBar);
    const scalar vSig = ci + cj - beta*w;
    return -0.5*alpha*vSig*w/(0.5*(rhoi + rhoj));
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
