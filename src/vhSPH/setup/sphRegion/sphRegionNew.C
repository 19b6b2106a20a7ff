/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphRegion.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sphRegion> Foam::sphRegion::New
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const scalar rhoW
)
{
    const word regionType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(regionType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "region type",
            regionType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<sphRegion>(cstrIter()(name, dict, dim, rhoW));
}


Foam::PtrList<Foam::sphRegion> Foam::sphRegion::NewList
(
    const dictionary& regionsDict,
    const label dim,
    const scalar rhoW
)
{
    PtrList<sphRegion> regions;
    for (const entry& e : regionsDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(regionsDict)
                << "Entry '" << e.keyword() << "' of " << regionsDict.name()
                << " is not a region dictionary" << nl << exit(FatalIOError);
        }
        regions.append(New(e.keyword(), e.dict(), dim, rhoW));
    }
    if (regions.empty())
    {
        FatalIOErrorInFunction(regionsDict)
            << "No regions in " << regionsDict.name() << nl << exit(FatalIOError);
    }
    return regions;
}


// ************************************************************************* //
