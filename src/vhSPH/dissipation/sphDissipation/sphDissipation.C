/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphDissipation.H"
#include "sphDictionaryChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphDissipation, 0);
    defineRunTimeSelectionTable(sphDissipation, dictionary);
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sphDissipation> Foam::sphDissipation::New
(
    const dictionary& dict
)
{
    dictionary noneDict;
    noneDict.add("type", word("none"));

    const dictionary& disDict =
        dict.found("dissipation", keyType::LITERAL)
      ? sphDict::subDict(dict, "dissipation")
      : noneDict;

    const word modelType(disDict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            disDict,
            "dissipation",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<sphDissipation>(cstrIter()(disDict));
}


// ************************************************************************* //
