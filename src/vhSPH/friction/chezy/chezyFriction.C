/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "chezyFriction.H"
#include "sphFrictionTemplates.C"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionModels
{
    defineTypeNameAndDebug(chezyFriction, 0);
    addToRunTimeSelectionTable(sphFriction, chezyFriction, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frictionModels::chezyFriction::chezyFriction
(
    const dictionary& dict,
    const label dim,
    const boundBox& domain
)
:
    sphFriction(dict, dim),
    C_(dict, "C", dim, domain, 0, true)
{
    sphDict::checkKeywords(dict, {"type", "C"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::frictionModels::chezyFriction::decay
(
    sphCloud& cloud,
    const scalar tau,
    const scalar g,
    const scalar rhoW
) const
{
    const label n = cloud.nLocal();
    coefficient_.setSize(n);
    C_.values(cloud.position, n, coefficient_);
    return decayVelocities(law{g}, coefficient_, cloud, tau, rhoW);
}


Foam::string Foam::frictionModels::chezyFriction::description() const
{
    return "chezy, " + C_.description();
}


// ************************************************************************* //
