/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    Floating-point traps off before the model runs.  The pair loops are
    compiled with -fno-trapping-math, so that g++ may evaluate both sides of
    a select in SIMD: a lane whose value is then discarded can divide by
    zero (the cubic spline's f'(q)/q beyond q = 1 is -0.75 (2 - q)^2/q,
    computed for every q and kept only where q > 1) without any effect on
    the result.  Under FOAM_SIGFPE (OpenFOAM's default) that stopped
    sphSetParticles' relaxation with a stack trace (the 2-D Thacker lens,
    2026-12-25, a pair at q = 0).  NaN and Inf are checked for instead,
    with the particle named: by the solver's nonFinite check and by the
    relaxation.

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_floatingPointTraps_H
#define vhSPH_floatingPointTraps_H

#include "sigFpe.H"
#include "messageStream.H"

namespace Foam
{

//- Turn OpenFOAM's floating-point traps off (if on), saying so and what
//- checks for NaN and Inf instead
inline void floatingPointTrapsOff(const char* checkedBy)
{
    if (sigFpe::active())
    {
        sigFpe::unset();
        Info<< "Floating-point traps off: NaN and Inf are caught by "
            << checkedBy << nl << endl;
    }
}

} // End namespace Foam

#endif

// ************************************************************************* //
