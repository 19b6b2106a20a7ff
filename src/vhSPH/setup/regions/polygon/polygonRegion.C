/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "polygonRegion.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "polygonWall.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(polygonRegion, 0);
    addToRunTimeSelectionTable(sphRegion, polygonRegion, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::polygonRegion::polygonRegion
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const scalar rhoW
)
:
    sphRegion(name, dict, dim, rhoW, {"points"}),
    points_()
{
    require2D(dict);
    points_ = dict.get<pointField>("points");
    if (points_.size() < 3)
    {
        sphDict::badValue
        (
            dict, "points", "at least 3 points", Foam::name(points_.size())
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::polygonRegion::contains(const point& p) const
{
    return polygonWall::inside(points_, p);
}


Foam::boundBox Foam::polygonRegion::bounds() const
{
    return boundBox(points_);
}


// ************************************************************************* //
