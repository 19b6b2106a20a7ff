/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "tait.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace equationsOfState
{
    defineTypeNameAndDebug(tait, 0);
    addToRunTimeSelectionTable(equationOfState, tait, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::equationsOfState::tait::tait
(
    const dictionary& dict,
    const vector& g
)
:
    rho0_(sphDict::getPositive(dict, "rho0")),
    c0_(sphDict::getPositive(dict, "c0")),
    gamma_(sphDict::getPositiveOrDefault(dict, "gamma", 7)),
    pBackground_(dict.getOrDefault<scalar>("pBackground", 0)),
    B_(rho0_*c0_*c0_/gamma_)
{
    sphDict::checkKeywords(dict, {"type", "rho0", "c0", "gamma", "pBackground"});
    if (!(gamma_ > 1))
    {
        sphDict::badValue(dict, "gamma", "a number > 1", Foam::name(gamma_));
    }
}


// ************************************************************************* //
