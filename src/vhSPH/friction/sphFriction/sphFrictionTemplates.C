/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphFriction.H"

// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class Law>
Foam::scalar Foam::sphFriction::decayVelocities
(
    const Law& law,
    const UList<scalar>& c,
    sphCloud& cloud,
    const scalar tau,
    const scalar rhoW
)
{
    const label n = cloud.nLocal();
    vector* __restrict__ u = cloud.velocity.data();
    const scalar* __restrict__ rho = cloud.density.cdata();
    const scalar* __restrict__ m = cloud.mass.cdata();
    const scalar* __restrict__ coeff = c.cdata();
    const label* __restrict__ buffer = cloud.bufferOf.cdata();
    scalar removed = 0;
    #pragma omp parallel for schedule(static) reduction(+:removed)
    for (label i = 0; i < n; ++i)
    {
        // an open boundary's buffer moves as prescribed
        if (buffer[i] >= 0) continue;
        const scalar u2 = magSqr(u[i]);
        const scalar depth = rho[i]/rhoW;
        // exact solution of du/dt = -k|u|u over tau (sphFriction.H)
        const scalar factor = 1/(1 + tau*law.rate(coeff[i], depth)*std::sqrt(u2));
        u[i] *= factor;
        removed += 0.5*m[i]*u2*(1 - factor*factor);
    }
    return removed;
}


// ************************************************************************* //
