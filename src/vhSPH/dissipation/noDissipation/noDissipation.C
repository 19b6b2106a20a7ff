/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "noDissipation.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dissipationModels
{
    defineTypeNameAndDebug(noDissipation, 0);
    addToRunTimeSelectionTable(sphDissipation, noDissipation, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dissipationModels::noDissipation::noDissipation(const dictionary& dict)
{
    sphDict::checkKeywords(dict, {"type"});
}


// ************************************************************************* //
