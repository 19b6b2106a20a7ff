/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "flatBed.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(flatBed, 0);
    addToRunTimeSelectionTable(sphBed, flatBed, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::flatBed::flatBed
(
    const dictionary& dict,
    const label dim,
    const boundBox& domain
)
:
    sphBed(dict, dim)
{
    sphDict::checkKeywords(dict, {"type", "sampling", "samplingSpacing",
            "samplingTables"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::flatBed::values
(
    const UList<point>& x,
    const label n,
    UList<scalar>& b
) const
{
    for (label i = 0; i < n; ++i) b[i] = 0;
}


void Foam::flatBed::values
(
    const UList<point>& x,
    const label n,
    UList<scalar>& b,
    UList<vector>& gradB
) const
{
    for (label i = 0; i < n; ++i)
    {
        b[i] = 0;
        gradB[i] = Zero;
    }
}


// ************************************************************************* //
