/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "planeBed.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(planeBed, 0);
    addToRunTimeSelectionTable(sphBed, planeBed, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::planeBed::planeBed
(
    const dictionary& dict,
    const label dim,
    const boundBox& domain
)
:
    sphBed(dict, dim),
    elevation_(dict.getOrDefault<scalar>("elevation", 0)),
    origin_(dict.getOrDefault<point>("origin", Zero)),
    gradient_(dict.get<vector>("gradient"))
{
    sphDict::checkKeywords
    (
        dict,
        {"type", "gradient", "elevation", "origin", "sampling", "samplingSpacing",
            "samplingTables"}
    );
    if (mag(gradient_.z()) > 0 || (dim < 2 && mag(gradient_.y()) > 0))
    {
        WarningInFunction
            << "Entry 'gradient' of " << dict.name() << ": " << gradient_
            << " has components out of the " << dim << "-D plane of motion;"
            << " they are dropped (z is up)" << endl;
    }
    gradient_.z() = 0;
    if (dim < 2) gradient_.y() = 0;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::planeBed::values
(
    const UList<point>& x,
    const label n,
    UList<scalar>& bx
) const
{
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        bx[i] = b(x[i]);
    }
}


void Foam::planeBed::values
(
    const UList<point>& x,
    const label n,
    UList<scalar>& bx,
    UList<vector>& gradB
) const
{
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        bx[i] = b(x[i]);
        gradB[i] = gradient_;
    }
}


Foam::string Foam::planeBed::description() const
{
    OStringStream os;
    os  << "plane: b = " << elevation_ << " + " << gradient_ << " . (x - "
        << origin_ << ")";
    return os.str();
}


// ************************************************************************* //
