/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "newtonian.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dissipationModels
{
    defineTypeNameAndDebug(newtonian, 0);
    addToRunTimeSelectionTable(sphDissipation, newtonian, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dissipationModels::newtonian::newtonian(const dictionary& dict)
:
    nu_(sphDict::getPositive(dict, "nu"))
{
    sphDict::checkKeywords(dict, {"type", "nu"});
}


// ************************************************************************* //
