/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "noFriction.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionModels
{
    defineTypeNameAndDebug(noFriction, 0);
    addToRunTimeSelectionTable(sphFriction, noFriction, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frictionModels::noFriction::noFriction
(
    const dictionary& dict,
    const label dim,
    const boundBox& domain
)
:
    sphFriction(dict, dim)
{
    sphDict::checkKeywords(dict, {"type"});
}


// ************************************************************************* //
