/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphFriction.H"
#include "sphDictionaryChecks.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sphFriction> Foam::sphFriction::New
(
    const dictionary& dict,
    const label dim,
    const boundBox& domain
)
{
    dictionary noneDict;
    noneDict.add("type", word("none"));
    noneDict.name() = dict.name() + ".friction";

    const dictionary& frictionDict =
        dict.found("friction", keyType::LITERAL)
      ? sphDict::subDict(dict, "friction")
      : noneDict;

    const word frictionType(frictionDict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(frictionType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            frictionDict,
            "friction",
            frictionType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<sphFriction>(cstrIter()(frictionDict, dim, domain));
}


// ************************************************************************* //
