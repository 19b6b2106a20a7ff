/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphOpenBoundary.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sphOpenBoundary> Foam::sphOpenBoundary::New
(
    const word& name,
    const dictionary& dict,
    const label index,
    const label dim
)
{
    const word boundaryType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(boundaryType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "openBoundary",
            boundaryType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<sphOpenBoundary> b(cstrIter()(name, dict, index, dim));
    return b;
}


// ************************************************************************* //
