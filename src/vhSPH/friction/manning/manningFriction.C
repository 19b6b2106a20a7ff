/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "manningFriction.H"
#include "sphFrictionTemplates.C"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionModels
{
    defineTypeNameAndDebug(manningFriction, 0);
    addToRunTimeSelectionTable(sphFriction, manningFriction, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frictionModels::manningFriction::manningFriction
(
    const dictionary& dict,
    const label dim,
    const boundBox& domain
)
:
    sphFriction(dict, dim),
    n_(dict, "n", dim, domain, 0, false)
{
    sphDict::checkKeywords(dict, {"type", "n"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::frictionModels::manningFriction::decay
(
    sphCloud& cloud,
    const scalar tau,
    const scalar g,
    const scalar rhoW
) const
{
    const label n = cloud.nLocal();
    coefficient_.setSize(n);
    n_.values(cloud.position, n, coefficient_);
    return decayVelocities(law{g}, coefficient_, cloud, tau, rhoW);
}


Foam::string Foam::frictionModels::manningFriction::description() const
{
    return "manning, " + n_.description();
}


// ************************************************************************* //
