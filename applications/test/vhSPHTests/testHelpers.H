/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    Small helpers shared by the unit tests.

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_testHelpers_H
#define vhSPH_testHelpers_H

#include <catch2/catch.hpp>
#include "dictionary.H"
#include "IStringStream.H"
#include "wordList.H"

namespace vhSPHTest
{

//- The kernels every test runs over
inline Foam::wordList kernelNames()
{
    return Foam::wordList({"cubicSpline", "wendlandC2", "wendlandC4"});
}

//- A dictionary from a string
inline Foam::dictionary makeDict(const std::string& text)
{
    Foam::IStringStream is(text);
    return Foam::dictionary(is);
}

//- Relative difference, against a floor for values near zero
inline double relDiff(double a, double b, double floor = 0)
{
    const double scale = std::max(std::max(std::abs(a), std::abs(b)), floor);
    return scale > 0 ? std::abs(a - b)/scale : 0;
}

} // End namespace vhSPHTest

#endif

// ************************************************************************* //
