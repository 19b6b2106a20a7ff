/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "idealGas.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace equationsOfState
{
    defineTypeNameAndDebug(idealGas, 0);
    addToRunTimeSelectionTable(equationOfState, idealGas, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::equationsOfState::idealGas::idealGas
(
    const dictionary& dict,
    const vector& g
)
:
    gamma_(sphDict::getPositive(dict, "gamma")),
    p0_(sphDict::getPositive(dict, "p0")),
    rho0_(sphDict::getPositive(dict, "rho0")),
    K_(p0_/std::pow(rho0_, gamma_))
{
    sphDict::checkKeywords(dict, {"type", "gamma", "p0", "rho0"});
    if (!(gamma_ > 1))
    {
        sphDict::badValue(dict, "gamma", "a number > 1", Foam::name(gamma_));
    }
}


// ************************************************************************* //
