/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "riemann.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dissipationModels
{
    defineTypeNameAndDebug(riemann, 0);
    addToRunTimeSelectionTable(sphDissipation, riemann, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dissipationModels::riemann::riemann(const dictionary& dict)
:
    alpha_(sphDict::getNonNegativeOrDefault(dict, "alpha", 1)),
    beta_(sphDict::getNonNegativeOrDefault(dict, "beta", 2))
{
    sphDict::checkKeywords(dict, {"type", "alpha", "beta"});
}


// ************************************************************************* //
