/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphRegion.H"
#include "sphDictionaryChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphRegion, 0);
    defineRunTimeSelectionTable(sphRegion, dictionary);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- rho, or rhoW times depth (exactly one of them)
Foam::scalar readDensity
(
    const Foam::word& name,
    const Foam::dictionary& dict,
    const Foam::scalar rhoW
)
{
    using namespace Foam;
    const bool hasRho = dict.found("rho", keyType::LITERAL);
    const bool hasDepth = rhoW > 0 && dict.found("depth", keyType::LITERAL);
    if (hasRho == hasDepth)
    {
        FatalIOErrorInFunction(dict)
            << "Region " << name << " in " << dict.name() << " needs "
            << (rhoW > 0 ? "one of 'depth' or 'rho'" : "'rho'")
            << (hasRho ? " (not both)" : "") << nl << exit(FatalIOError);
    }
    return
        hasRho
      ? sphDict::getPositive(dict, "rho")
      : rhoW*sphDict::getPositive(dict, "depth");
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphRegion::sphRegion
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const scalar rhoW,
    const wordList& ownKeywords
)
:
    name_(name),
    dim_(dim),
    rho_(0),
    U_(Zero)
{
    wordList keys({"type", "U", "rho"});
    if (rhoW > 0) keys.append("depth");
    keys.append(ownKeywords);
    sphDict::checkKeywords(dict, keys);

    rho_ = readDensity(name, dict, rhoW);
    U_ = dict.getOrDefault<vector>("U", Zero);
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //


void Foam::sphRegion::require2D(const dictionary& dict) const
{
    if (dim_ != 2)
    {
        FatalIOErrorInFunction(dict)
            << "Region " << name_ << " in " << dict.name() << ": "
            << type() << " is a 2-D region" << nl << exit(FatalIOError);
    }
}


// ************************************************************************* //
