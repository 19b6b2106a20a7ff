/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "annulusRegion.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(annulusRegion, 0);
    addToRunTimeSelectionTable(sphRegion, annulusRegion, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::annulusRegion::annulusRegion
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const scalar rhoW
)
:
    sphRegion(name, dict, dim, rhoW, {"centre", "innerRadius", "outerRadius"}),
    centre_(Zero),
    innerRadius_(0),
    outerRadius_(0)
{
    require2D(dict);
    centre_ = dict.get<point>("centre");
    innerRadius_ = sphDict::getNonNegative(dict, "innerRadius");
    outerRadius_ = sphDict::getPositive(dict, "outerRadius");
    if (!(outerRadius_ > innerRadius_))
    {
        sphDict::badValue
        (
            dict, "outerRadius", "greater than innerRadius",
            Foam::name(outerRadius_)
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::annulusRegion::contains(const point& p) const
{
    const scalar r = std::hypot(p.x() - centre_.x(), p.y() - centre_.y());
    return r >= innerRadius_ && r < outerRadius_;
}


Foam::boundBox Foam::annulusRegion::bounds() const
{
    return boundBox
    (
        centre_ - vector(outerRadius_, outerRadius_, 0),
        centre_ + vector(outerRadius_, outerRadius_, 0)
    );
}


// ************************************************************************* //
