/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphKernel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphKernel, 0);
    defineRunTimeSelectionTable(sphKernel, dimension);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphKernel::sphKernel(const label dim)
:
    dim_(dim)
{
    if (dim < 1 || dim > 3)
    {
        FatalErrorInFunction
            << "Number of space dimensions must be 1, 2 or 3, not " << dim
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sphKernel> Foam::sphKernel::New
(
    const word& kernelName,
    const label dim
)
{
    auto cstrIter = dimensionConstructorTablePtr_->cfind(kernelName);

    if (!cstrIter.found())
    {
        FatalErrorInLookup
        (
            "kernel",
            kernelName,
            *dimensionConstructorTablePtr_
        ) << exit(FatalError);
    }

    return autoPtr<sphKernel>(cstrIter()(dim));
}


Foam::autoPtr<Foam::sphKernel> Foam::sphKernel::New
(
    const dictionary& dict,
    const label dim
)
{
    const word kernelName(dict.get<word>("kernel"));

    auto cstrIter = dimensionConstructorTablePtr_->cfind(kernelName);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "kernel",
            kernelName,
            *dimensionConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<sphKernel>(cstrIter()(dim));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sphKernel::W(const scalar r, const scalar h) const
{
    return sigma()*f(r/h)/pow(h, dim_);
}


Foam::scalar Foam::sphKernel::dWdr(const scalar r, const scalar h) const
{
    return sigma()*df(r/h)/pow(h, dim_ + 1);
}


Foam::scalar Foam::sphKernel::dWdh(const scalar r, const scalar h) const
{
    return -(dim_*W(r, h) + r*dWdr(r, h))/h;
}


// ************************************************************************* //
