/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphBed.H"
#include "sphDictionaryChecks.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sphBed> Foam::sphBed::New
(
    const dictionary& dict,
    const label dim,
    const boundBox& domain
)
{
    dictionary flatDict;
    flatDict.add("type", word("flat"));
    flatDict.name() = dict.name() + ".bed";

    const dictionary& bedDict =
        dict.found("bed", keyType::LITERAL)
      ? sphDict::subDict(dict, "bed")
      : flatDict;

    const word bedType(bedDict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(bedType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            bedDict,
            "bed",
            bedType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<sphBed>(cstrIter()(bedDict, dim, domain));
}


// ************************************************************************* //
