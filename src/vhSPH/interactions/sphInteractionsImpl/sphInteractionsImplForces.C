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
#include "threadScratch.H"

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


template<class Shape>
template<int Visc>
__attribute__((target_clones("avx2", "default"))) void Foam::sphInteractionsImpl<Shape>::pairSums
(
    const pairData& p,
    const label nNbrs,
    forceSum& sum
)
{
    const scalar* __restrict__ dX = p.dX;
    const scalar* __restrict__ dY = p.dY;
    const scalar* __restrict__ dZ = p.dZ;
    const scalar* __restrict__ vX = p.vX;
    const scalar* __restrict__ vY = p.vY;
    const scalar* __restrict__ vZ = p.vZ;
    const scalar* __restrict__ mJ = p.mJ;
    const scalar* __restrict__ QJ = p.QJ;
    const scalar* __restrict__ invHJ = p.invHJ;
    const scalar* __restrict__ hJ = p.hJ;
    const scalar* __restrict__ cJ = p.cJ;
    const scalar* __restrict__ rhoJ = p.rhoJ;
    scalar* __restrict__ tA = p.tA;
    scalar* __restrict__ tDiv = p.tDiv;
    scalar* __restrict__ tVisc = p.tVisc;
    const scalar RIsqr = p.RIsqr, invHi = p.invHi, Qi = p.Qi;
    const scalar hi = p.hi, ci = p.ci, rhoi = p.rhoi;
    const scalar alpha = p.alpha, beta = p.beta;

    // The terms of each pair, in SIMD
    #pragma omp simd
    for (label k = 0; k < nNbrs; ++k)
    {
        const scalar r2 =
            dX[k]*dX[k]
          + (Dim > 1 ? dY[k]*dY[k] : 0)
          + (Dim > 2 ? dZ[k]*dZ[k] : 0);
        const scalar RJ = kernelShapes::supportRadius*hJ[k];
        const scalar r = std::sqrt(r2);
        const scalar wI = K::dWdrOverR(r, invHi);
        const scalar wJ = K::dWdrOverR(r, invHJ[k]);
        const scalar wij = r2 < RIsqr ? wI : 0;
        const scalar wjiKernel = r2 < RJ*RJ ? wJ : 0;

        // eq. (41): -T_I/m_I = sum_J m_J (Q_J w_JI + Q_I w_IJ) d
        tA[k] = mJ[k]*(QJ[k]*wjiKernel + Qi*wij);

        // eq. (25): sum_J m_J grad W_I(x_J) . (v_J - v_I)
        const scalar vx =
            dX[k]*vX[k]
          + (Dim > 1 ? dY[k]*vY[k] : 0)
          + (Dim > 2 ? dZ[k]*vZ[k] : 0);
        tDiv[k] = mJ[k]*wij*vx;

        // The pair viscosity, for an approaching pair: v_IJ . x_IJ
        // = (v_J - v_I) . d < 0
        if (Visc)
        {
            const scalar Pi =
                Visc == 2
              ? signalVelocityPi
                (
                    vx, r, hi, hJ[k], ci, cJ[k], rhoi, rhoJ[k], alpha, beta
                )
              : monaghanPi
                (
                    vx, r2, hi, hJ[k], ci, cJ[k], rhoi, rhoJ[k], alpha, beta
                );
            tVisc[k] = vx < 0 ? mJ[k]*Pi*0.5*(wij + wjiKernel) : 0;
        }
    }

    // The sums in the order of the list, one term after another, as the
    // pair loop had them (so the result does not depend on the SIMD width)
    scalar aX = 0, aY = 0, aZ = 0;
    scalar avX = 0, avY = 0, avZ = 0;
    scalar divergence = 0;
    for (label k = 0; k < nNbrs; ++k)
    {
        aX += tA[k]*dX[k];
        if (Dim > 1) aY += tA[k]*dY[k];
        if (Dim > 2) aZ += tA[k]*dZ[k];
        divergence += tDiv[k];
        if (Visc)
        {
            avX += tVisc[k]*dX[k];
            if (Dim > 1) avY += tVisc[k]*dY[k];
            if (Dim > 2) avZ += tVisc[k]*dZ[k];
        }
    }
    sum.aX = aX;
    sum.aY = aY;
    sum.aZ = aZ;
    sum.avX = avX;
    sum.avY = avY;
    sum.avZ = avZ;
    sum.divergence = divergence;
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
    const UList<scalar>& potentialQ,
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

    // Q = beta (p/rho^2 + a potential's dE/drho per unit mass) and 1/h
    scalarField Q(n);
    scalarField invH(n);
    const bool potential = potentialQ.size() > 0;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        Q[i] =
            potential
          ? cloud.beta[i]*(cloud.pressure[i]/(rho[i]*rho[i]) + potentialQ[i])
          : cloud.beta[i]*cloud.pressure[i]/(rho[i]*rho[i]);
        invH[i] = 1/h[i];
    }

    // What each ghost feels from the densities of the particles near it
    vectorField ghostForce(ghosts.size(), Zero);

    // Each thread's room for a particle's neighbours
    threadScratch scratch;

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
            const scalar RIsqr = sqr(kernelShapes::supportRadius*h[i]);

            // What the pair terms need of each neighbour, once, as
            // contiguous arrays: the sums then run branch-free over them
            // (in SIMD), a term outside both supports adding zero
            constexpr label nCols = 15;
            scalar* __restrict__ dX = scratch.get(nCols*nNbrs);
            scalar* __restrict__ dY = dX + nNbrs;
            scalar* __restrict__ dZ = dY + nNbrs;
            scalar* __restrict__ vX = dZ + nNbrs;
            scalar* __restrict__ vY = vX + nNbrs;
            scalar* __restrict__ vZ = vY + nNbrs;
            scalar* __restrict__ mJ = vZ + nNbrs;
            scalar* __restrict__ QJ = mJ + nNbrs;
            scalar* __restrict__ invHJ = QJ + nNbrs;
            scalar* __restrict__ hJ = invHJ + nNbrs;
            scalar* __restrict__ cJ = hJ + nNbrs;
            scalar* __restrict__ rhoJ = cJ + nNbrs;
            scalar* __restrict__ tA = rhoJ + nNbrs;
            scalar* __restrict__ tDiv = tA + nNbrs;
            scalar* __restrict__ tVisc = tDiv + nNbrs;
            for (label k = 0; k < nNbrs; ++k)
            {
                vector d;
                label g;
                const label j = nbr.decode<Dim>(nbrs[k], xi, d, g);
                const vector vij = nbr.velocity(nbrs[k], j, g, v) - vi;
                dX[k] = d.x();
                if (Dim > 1) dY[k] = d.y();
                if (Dim > 2) dZ[k] = d.z();     // not read below 3-D
                vX[k] = vij.x();
                if (Dim > 1) vY[k] = vij.y();
                if (Dim > 2) vZ[k] = vij.z();
                mJ[k] = m[j];
                // a ghost's density is its parent's, so only Q_I w_Ig here
                // and the rest comes through the ghosts of I
                QJ[k] = g < 0 ? Q[j] : 0;
                invHJ[k] = invH[j];
                hJ[k] = h[j];
                cJ[k] = c[j];
                rhoJ[k] = rho[j];
            }

            forceSum sum;
            const pairData pd
            {
                dX, dY, dZ, vX, vY, vZ, mJ, QJ, invHJ, hJ, cJ, rhoJ,
                tA, tDiv, tVisc,
                RIsqr, invHi, Qi, h[i], c[i], rho[i], avAlpha, avBeta
            };
            if (!av)
            {
                pairSums<0>(pd, nNbrs, sum);
            }
            else if (signal)
            {
                pairSums<2>(pd, nNbrs, sum);
            }
            else
            {
                pairSums<1>(pd, nNbrs, sum);
            }
            const scalar aX = sum.aX, aY = sum.aY, aZ = sum.aZ;
            const scalar avX = sum.avX, avY = sum.avY, avZ = sum.avZ;
            const scalar divergence = sum.divergence;
            vector a(aX, aY, aZ);
            if (av)
            {
                const vector aVisc(avX, avY, avZ);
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
