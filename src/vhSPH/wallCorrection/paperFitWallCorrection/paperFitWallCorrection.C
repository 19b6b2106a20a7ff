/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "paperFitWallCorrection.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(paperFitWallCorrection, 0);
    addToRunTimeSelectionTable(wallCorrection, paperFitWallCorrection, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::paperFitWallCorrection::paperFitWallCorrection
(
    const dictionary& dict,
    const sphKernel& kernel
)
:
    wallCorrection()
{
    if (kernel.dim() != 2)
    {
        FatalIOErrorInFunction(dict)
            << "wallCorrection paperFit is the 2-D fit (50) of the paper;"
            << " this case has " << kernel.dim() << " dimension(s)." << nl
            << "    Use 'wallCorrection exact;'."
            << exit(FatalIOError);
    }
    tabulate();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::paperFitWallCorrection::reference
(
    const scalar eps,
    scalar& gamma,
    scalar& gammaPrime
) const
{
    const scalar a = min(mag(eps), scalar(2));
    const scalar u = a - 2;
    const scalar g = 1 + (0.0625 - 0.0531*a)*u*u*u;      // eq. (50)
    gammaPrime = (0.2937 - 0.2124*a)*u*u;
    gamma = eps < 0 ? 1 - g : g;
}


// ************************************************************************* //
