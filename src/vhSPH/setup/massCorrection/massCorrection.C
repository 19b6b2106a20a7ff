/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "massCorrection.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::massCorrection::massCorrection(const label nIterations)
:
    nIterations_(nIterations)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::massCorrection::densityMismatch
(
    const sphCloud& cloud,
    const UList<scalar>& rho0
)
{
    scalar worst = 0, top = 0;
    for (label i = 0; i < cloud.nLocal(); ++i)
    {
        if (cloud.wallOf[i] >= 0)
        {
            continue;   // a wall's boundary particle keeps its mass
        }
        const scalar r0 = rho0[cloud.id[i]];
        if (r0 <= 0)
        {
            continue;   // none prescribed
        }
        worst = max(worst, mag(cloud.density[i] - r0));
        top = max(top, r0);
    }
    return
        returnReduce(worst, maxOp<scalar>())
       /max(returnReduce(top, maxOp<scalar>()), VSMALL);
}


void Foam::massCorrection::correctOnce
(
    sphModel& model,
    const UList<scalar>& rho0
)
{
    sphCloud& c = model.cloud();
    for (label i = 0; i < c.nLocal(); ++i)
    {
        const scalar r0 = c.wallOf[i] < 0 ? rho0[c.id[i]] : 0;
        if (r0 > 0)
        {
            c.mass[i] *= r0/c.density[i];                               // (S1)
        }
    }
    model.initialise();
}


void Foam::massCorrection::correct
(
    sphModel& model,
    sphCloud& cloud,
    const UList<scalar>& rho0
) const
{
    model.cloud() = cloud;
    model.initialise();
    Info<< "Mass correction (massIterations " << nIterations_ << "): largest"
        << " |rho - rho0|/max rho0 of the density solution " << nl
        << "    lattice masses " << densityMismatch(model.cloud(), rho0)
        << nl;
    for (label k = 1; k <= nIterations_; ++k)
    {
        correctOnce(model, rho0);
        if (k == nIterations_ || k < 4 || k % 10 == 0)
        {
            Info<< "    iteration " << k << ": "
                << densityMismatch(model.cloud(), rho0) << nl;
        }
    }
    cloud = model.cloud();
    cloud.velocity = Zero;
}


// ************************************************************************* //
