/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "riemann.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dissipationModels
{
    defineTypeNameAndDebug(riemann, 0);
    addToRunTimeSelectionTable(sphDissipation, riemann, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dissipationModels::riemann::riemann(const dictionary& dict)
:
    artificialViscosity(dict, 1, 2, true)
{}


// ************************************************************************* //
