/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    Finiteness of a value; of a vector component by component: std::isfinite(mag(v))
    overflows (and traps, under FOAM_SIGFPE) for a finite vector with a
    component beyond 1e154.

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_finiteValues_H
#define vhSPH_finiteValues_H

#include "vector.H"
#include <cmath>

namespace Foam
{

//- True when every component of v is finite
inline bool isFiniteValue(const vector& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

inline bool isFiniteValue(const scalar s)
{
    return std::isfinite(s);
}

inline bool isFiniteValue(const label)
{
    return true;
}

} // End namespace Foam

#endif

// ************************************************************************* //
