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

Foam::dissipationModels::artificialViscosity::artificialViscosity(const dictionary& dict)
:
    alpha_(sphDict::getNonNegative(dict, "alpha")),
    beta_(sphDict::getNonNegativeOrDefault(dict, "beta", 0))
{
    sphDict::checkKeywords(dict, {"type", "alpha", "beta"});
}


// ************************************************************************* //
