/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "boxRegion.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(boxRegion, 0);
    addToRunTimeSelectionTable(sphRegion, boxRegion, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::boxRegion::boxRegion
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const scalar rhoW
)
:
    sphRegion(name, dict, dim, rhoW, {"min", "max"}),
    box_(dict.get<point>("min"), dict.get<point>("max"))
{
    for (label k = 0; k < dim; ++k)
    {
        if (!(box_.max()[k] > box_.min()[k]))
        {
            OStringStream os;
            os << box_.max() << " with min " << box_.min();
            sphDict::badValue
            (
                dict, "max",
                "greater than min in every direction of motion", os.str()
            );
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::boxRegion::contains(const point& p) const
{
    for (label k = 0; k < dim_; ++k)
    {
        if (p[k] < box_.min()[k] || p[k] >= box_.max()[k]) return false;
    }
    return true;
}


Foam::boundBox Foam::boxRegion::bounds() const
{
    return box_;
}


// ************************************************************************* //
