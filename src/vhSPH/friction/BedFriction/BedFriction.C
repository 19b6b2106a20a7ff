/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "BedFriction.H"
#include "sphFrictionTemplates.C"
#include "sphDictionaryChecks.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Law>
Foam::frictionModels::BedFriction<Law>::BedFriction
(
    const dictionary& dict,
    const label dim,
    const boundBox& domain
)
:
    sphFriction(dict, dim),
    c_(dict, Law::coefficientName(), dim, domain, Law::lowest(), Law::strict())
{
    sphDict::checkKeywords(dict, {"type", Law::coefficientName()});

    // A coefficient outside the range of natural beds: a warning (a
    // laboratory may want one), naming the entry and what it looks like
    const scalar lo = c_.minValue(), hi = c_.maxValue();
    if (hi > Law::usualHighest() || lo < Law::usualLowest())
    {
        IOWarningInFunction(dict)
            << "Entry '" << Law::coefficientName() << "' of " << dict.name()
            << ": " << Law::typeName() << " " << Law::coefficientName()
            << (lo == hi ? " = " + Foam::name(lo) : " in [" + Foam::name(lo)
                + ", " + Foam::name(hi) + "]").c_str()
            << " is outside the range of natural beds ("
            << Law::coefficientName() << " "
            << (hi > Law::usualHighest() ? "above " : "below ")
            << (hi > Law::usualHighest() ? Law::usualHighest() : Law::usualLowest())
            << "): " << Law::unusualHint() << "; check its units" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Law>
Foam::scalar Foam::frictionModels::BedFriction<Law>::decay
(
    sphCloud& cloud,
    const scalar tau,
    const scalar g,
    const scalar rhoW
) const
{
    const label n = cloud.nLocal();
    coefficient_.setSize(n);
    c_.values(cloud.position, n, coefficient_);
    return decayVelocities(Law{g}, coefficient_, cloud, tau, rhoW);
}


template<class Law>
Foam::string Foam::frictionModels::BedFriction<Law>::description() const
{
    return string(Law::typeName()) + ", " + c_.description();
}


// ************************************************************************* //
