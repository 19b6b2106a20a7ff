/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    sphInteractionsImpl::internalForces: -T_I/m_I of eq. (41) with the wall
    contact force (42), the density rate (25), and a pair viscosity
    (monaghanPi.H or signalVelocityPi.H) in the same loop when it is chosen.

\*---------------------------------------------------------------------------*/

#include "monaghanPi.H"
#include "signalVelocityPi.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Shape>
void Foam::sphInteractionsImpl<Shape>::transferGhostForces
(
    const sphGhosts& ghosts,
    const vectorField& ghostForce,
    vectorField& accel
)
{
    const label n = ghosts.nReal;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        for (label g = ghosts.offsets[i]; g < ghosts.offsets[i + 1]; ++g)
        {
            accel[i] += ghosts.jacobian[g].T() & ghostForce[g];
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Shape>
Foam::scalar Foam::sphInteractionsImpl<Shape>::internalForces
(
    const sphCloud& cloud,
    const neighbourSearch& neighbours,
    const sphGhosts& ghosts,
    const wallContacts& contacts,
    const wallCorrection& correction,
    vectorField& accel,
    scalarField& rhoDot,
    const pairViscosity& viscosity
) const
{
    const bool av = viscosity.active();
    const bool signal = viscosity.signalVelocity;
    const scalar avAlpha = viscosity.alpha;
    const scalar avBeta = viscosity.beta;
    const scalarField& c = cloud.soundSpeed;
    scalarField power(av ? cloud.size() : 0, Zero);   // zero for the halo
    const label n = cloud.size();
    const label nLocal = cloud.nLocal();
    const vectorField& x = cloud.position;
    const vectorField& v = cloud.velocity;
    const scalarField& m = cloud.mass;
    const scalarField& rho = cloud.density;
    const scalarField& h = cloud.smoothingLength;
    const neighbourDecoder nbr(x, ghosts, neighbours);

    accel.setSize(n);
    rhoDot.setSize(n);

    // Q = beta p/rho^2 and 1/h
    scalarField Q(n);
    scalarField invH(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        Q[i] = cloud.beta[i]*cloud.pressure[i]/(rho[i]*rho[i]);
        invH[i] = 1/h[i];
    }

    // What each ghost feels from the densities of the particles near it
    vectorField ghostForce(ghosts.size(), Zero);

    neighbours.forAllParticles
    (
        [&](const label i, const label* nbrs, const label nNbrs)
        {
            if (i >= n)
            {
                // Ghost g: -(1/m) d pi/d x_g = sum_J m_J Q_J w_Jg d
                const label gi = i - n;
                const point& xg = ghosts.position[gi];
                vector f(Zero);
                for (label k = 0; k < nNbrs; ++k)
                {
                    vector d;
                    label g;
                    const label j = nbr.decode<Dim>(nbrs[k], xg, d, g);
                    if (g >= 0)
                    {
                        continue;   // ghost-ghost: no energy
                    }
                    const scalar r2 = magSqr(d);
                    if (kernelShapes::inSupport(r2, h[j]))
                    {
                        f += (m[j]*Q[j]*K::dWdrOverR(std::sqrt(r2), invH[j]))*d;
                    }
                }
                ghostForce[gi] = f;
                return;
            }
            if (i >= nLocal)
            {
                return;     // a halo particle: its own rank's
            }

            const point xi = x[i];
            const vector vi = v[i];
            const scalar invHi = invH[i];
            const scalar Qi = Q[i];

            vector a(Zero);
            vector aVisc(Zero);
            scalar divergence = 0;

            for (label k = 0; k < nNbrs; ++k)
            {
                vector d;
                label g;
                const label j = nbr.decode<Dim>(nbrs[k], xi, d, g);
                const scalar r2 = magSqr(d);
                const bool inI = kernelShapes::inSupport(r2, h[i]);
                const bool inJ = kernelShapes::inSupport(r2, h[j]);
                if (!inI && (g >= 0 || !inJ) && !(av && inJ))
                {
                    continue;
                }
                const scalar r = std::sqrt(r2);
                const scalar wij = inI ? K::dWdrOverR(r, invHi) : 0;
                const scalar wjiKernel = inJ ? K::dWdrOverR(r, invH[j]) : 0;

                // eq. (41): -T_I/m_I = sum_J m_J (Q_J w_JI + Q_I w_IJ) d;
                // a ghost's density is its parent's, so only Q_I w_Ig here
                // and the rest comes through the ghosts of I
                const scalar wji = g < 0 ? wjiKernel : 0;
                a += (m[j]*(Q[j]*wji + Qi*wij))*d;

                // eq. (25): sum_J m_J grad W_I(x_J) . (v_J - v_I)
                const vector vij =
                    nbr.velocity(nbrs[k], j, g, v) - vi;
                divergence += m[j]*wij*(d & vij);

                // Monaghan's viscosity: v_IJ . x_IJ = (v_J - v_I) . d
                if (av)
                {
                    const scalar vx = vij & d;
                    if (vx < 0)
                    {
                        const scalar Pi =
                            signal
                          ? signalVelocityPi
                            (
                                vx, r, h[i], h[j], c[i], c[j], rho[i], rho[j],
                                avAlpha, avBeta
                            )
                          : monaghanPi
                            (
                                vx, r2, h[i], h[j], c[i], c[j], rho[i], rho[j],
                                avAlpha, avBeta
                            );
                        aVisc += (m[j]*Pi*0.5*(wij + wjiKernel))*d;
                    }
                }
            }
            if (av)
            {
                a += aVisc;
                power[i] = -m[i]*(vi & aVisc);
            }

            // Wall contact force (42): +Q_I rho_I grad Gamma, along n
            const vector gradGamma = contacts.gradGamma(correction, i, invHi);
            a += (Qi*rho[i])*gradGamma;

            accel[i] = a;
            rhoDot[i] = cloud.beta[i]*(divergence - rho[i]*(gradGamma & vi));
        }
    );

    transferGhostForces(ghosts, ghostForce, accel);

    scalar sum = 0;
    forAll(power, i)
    {
        sum += power[i];
    }
    return sum;
}


// ************************************************************************* //
