/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "artificialViscosity.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dissipationModels
{
    defineTypeNameAndDebug(artificialViscosity, 0);
    addToRunTimeSelectionTable(sphDissipation, artificialViscosity, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dissipationModels::artificialViscosity::artificialViscosity
(
    const dictionary& dict,
    const scalar alphaDefault,
    const scalar betaDefault,
    const bool signalVelocity
)
:
    alpha_
    (
        alphaDefault < 0
      ? sphDict::getNonNegative(dict, "alpha")
      : sphDict::getNonNegativeOrDefault(dict, "alpha", alphaDefault)
    ),
    beta_(sphDict::getNonNegativeOrDefault(dict, "beta", betaDefault)),
    signalVelocity_(signalVelocity)
{
    sphDict::checkKeywords(dict, {"type", "alpha", "beta"});
}


Foam::dissipationModels::artificialViscosity::artificialViscosity(const dictionary& dict)
:
    artificialViscosity(dict, -1, 0, false)
{}


// ************************************************************************* //
