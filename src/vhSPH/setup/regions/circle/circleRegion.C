/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "circleRegion.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(circleRegion, 0);
    addToRunTimeSelectionTable(sphRegion, circleRegion, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::circleRegion::circleRegion
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const scalar rhoW
)
:
    sphRegion(name, dict, dim, rhoW, {"centre", "radius"}),
    centre_(Zero),
    radius_(0)
{
    require2D(dict);
    centre_ = dict.get<point>("centre");
    radius_ = sphDict::getPositive(dict, "radius");
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::circleRegion::contains(const point& p) const
{
    return std::hypot(p.x() - centre_.x(), p.y() - centre_.y()) < radius_;
}


Foam::boundBox Foam::circleRegion::bounds() const
{
    return boundBox
    (
        centre_ - vector(radius_, radius_, 0),
        centre_ + vector(radius_, radius_, 0)
    );
}


// ************************************************************************* //
