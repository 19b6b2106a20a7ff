/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    sphInteractionsImpl::artificialViscosity: Monaghan's pair viscosity in a
    loop of its own (monaghanPi.H).

\*---------------------------------------------------------------------------*/

#include "monaghanPi.H"
#include "signalVelocityPi.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Shape>
Foam::scalar Foam::sphInteractionsImpl<Shape>::artificialViscosity
(
    const sphCloud& cloud,
    const neighbourSearch& neighbours,
    const sphGhosts& ghosts,
    const pairViscosity& viscosity,
    const vectorField& U,
    vectorField& accel
) const
{
    const scalar alpha = viscosity.alpha;
    const scalar beta = viscosity.beta;
    const bool signal = viscosity.signalVelocity;
    const label n = cloud.size();
    const label nLocal = cloud.nLocal();
    const vectorField& x = cloud.position;
    const scalarField& m = cloud.mass;
    const scalarField& rho = cloud.density;
    const scalarField& h = cloud.smoothingLength;
    const scalarField& c = cloud.soundSpeed;
    const neighbourDecoder nbr(x, ghosts, neighbours);

    scalarField power(n, Zero);

    neighbours.forAllParticles
    (
        [&](const label i, const label* nbrs, const label nNbrs)
        {
            if (i >= nLocal)
            {
                return;     // a halo particle or a ghost
            }
            const point xi = x[i];
            const vector vi = U[i];
            const scalar hi = h[i];

            vector a(Zero);
            for (label k = 0; k < nNbrs; ++k)
            {
                vector d;
                label g;
                const label j = nbr.decode<Dim>(nbrs[k], xi, d, g);
                const scalar r2 = magSqr(d);
                const bool inI = kernelShapes::inSupport(r2, hi);
                const bool inJ = kernelShapes::inSupport(r2, h[j]);
                if (!inI && !inJ)
                {
                    continue;
                }

                // v_IJ . x_IJ = (v_I - v_J) . (x_I - x_J) = -(v_I - v_J) . d
                const scalar vx =
                    -((vi - nbr.velocity(nbrs[k], j, g, U)) & d);
                if (vx >= 0)
                {
                    continue;
                }
                const scalar r = std::sqrt(r2);
                const scalar Pi =
                    signal
                  ? signalVelocityPi
                    (
                        vx, r, hi, h[j], c[i], c[j], rho[i], rho[j], alpha, beta
                    )
                  : monaghanPi
                    (
                        vx, r2, hi, h[j], c[i], c[j], rho[i], rho[j], alpha, beta
                    );

                const scalar wij = inI ? K::dWdrOverR(r, 1/hi) : 0;
                const scalar wji = inJ ? K::dWdrOverR(r, 1/h[j]) : 0;

                // -m_J Pi_IJ grad_I Wbar, grad_I Wbar = -wBar d
                a += (m[j]*Pi*0.5*(wij + wji))*d;
            }
            accel[i] += a;
            power[i] = -m[i]*(vi & a);
        }
    );

    scalar sum = 0;
    for (label i = 0; i < nLocal; ++i)
    {
        sum += power[i];
    }
    return sum;
}


// ************************************************************************* //
