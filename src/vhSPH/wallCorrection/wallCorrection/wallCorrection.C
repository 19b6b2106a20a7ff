/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "wallCorrection.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(wallCorrection, 0);
    defineRunTimeSelectionTable(wallCorrection, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallCorrection::wallCorrection()
:
    coeffs_(4*nIntervals_, Zero)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::wallCorrection> Foam::wallCorrection::New
(
    const dictionary& dict,
    const sphKernel& kernel
)
{
    const word modelType(dict.getOrDefault<word>("wallCorrection", "exact"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "wallCorrection",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<wallCorrection>(cstrIter()(dict, kernel));
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::wallCorrection::tabulate()
{
    scalarList gammaKnot(nIntervals_ + 1);
    scalarList slopeKnot(nIntervals_ + 1);

    for (label i = 0; i <= nIntervals_; ++i)
    {
        reference(i*delta_, gammaKnot[i], slopeKnot[i]);
    }
    // The ends exactly
    gammaKnot[0] = 0.5;
    gammaKnot[nIntervals_] = 1;
    slopeKnot[nIntervals_] = 0;

    for (label i = 0; i < nIntervals_; ++i)
    {
        // Cubic Hermite in t = (eps - eps_i)/delta
        const scalar g0 = gammaKnot[i];
        const scalar g1 = gammaKnot[i + 1];
        const scalar m0 = delta_*slopeKnot[i];
        const scalar m1 = delta_*slopeKnot[i + 1];

        coeffs_[4*i] = g0;
        coeffs_[4*i + 1] = m0;
        coeffs_[4*i + 2] = 3*(g1 - g0) - 2*m0 - m1;
        coeffs_[4*i + 3] = 2*(g0 - g1) + m0 + m1;
    }
}


// ************************************************************************* //
