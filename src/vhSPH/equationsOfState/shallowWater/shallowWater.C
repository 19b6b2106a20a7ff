/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "shallowWater.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace equationsOfState
{
    defineTypeNameAndDebug(shallowWater, 0);
    addToRunTimeSelectionTable(equationOfState, shallowWater, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::equationsOfState::shallowWater::shallowWater
(
    const dictionary& dict,
    const vector& g
)
:
    rhoW_(sphDict::getPositiveOrDefault(dict, "rhoW", 1000)),
    g_(mag(g))
{
    sphDict::checkKeywords(dict, {"type", "rhoW"});
    if (!(g_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "The shallow-water equations need gravity: constant/g is zero"
            << nl << exit(FatalIOError);
    }
}


// ************************************************************************* //
