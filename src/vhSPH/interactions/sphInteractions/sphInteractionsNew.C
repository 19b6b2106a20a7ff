/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphInteractions.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sphInteractions> Foam::sphInteractions::New
(
    const sphKernel& kernel
)
{
    const word name(kernel.type() + Foam::name(kernel.dim()));

    auto cstrIter = kernelConstructorTablePtr_->cfind(name);

    if (!cstrIter.found())
    {
        FatalErrorInLookup
        (
            "pair loops",
            name,
            *kernelConstructorTablePtr_
        ) << exit(FatalError);
    }

    return autoPtr<sphInteractions>(cstrIter()());
}


// ************************************************************************* //
