/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    sphInteractionsImpl::solveDensity: Newton-Raphson on the density with
    h = h(rho), eqs. (51)-(58), beta of eq. (24) with the wall term of (55).

\*---------------------------------------------------------------------------*/

#include "particleRelations.H"
#include "threadScratch.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Shape>
__attribute__((target_clones("avx2", "default")))
void Foam::sphInteractionsImpl<Shape>::densitySums
(
    const scalar* __restrict__ r,
    const scalar* __restrict__ m,
    const label nNbrs,
    const scalar invH,
    scalar* __restrict__ terms,
    scalar& sumFOut,
    scalar& sumRdFOut,
    scalar& sumD2Out,
    scalar& nInSupportOut
)
{
    constexpr scalar qMax = kernelShapes::supportRadius;

    // The terms, in SIMD (AVX2 where the machine has it)
    scalar* __restrict__ tF = terms;
    scalar* __restrict__ tRdF = tF + nNbrs;
    scalar* __restrict__ tD2 = tRdF + nNbrs;
    scalar* __restrict__ tIn = tD2 + nNbrs;
    #pragma omp simd
    for (label k = 0; k < nNbrs; ++k)
    {
        const scalar qr = r[k]*invH;
        const scalar q = qr < qMax ? qr : qMax;
        scalar f, df;
        Shape::fdf(q, f, df);
        const scalar mk = m[k];
        const scalar mr = mk*r[k];
        tF[k] = mk*f;
        tRdF[k] = mr*df;
        tD2[k] = mr*((Dim + 1)*df + q*Shape::d2f(q));
        tIn[k] = qr < qMax ? scalar(1) : scalar(0);
    }

    // The sums in two interleaved halves (even and odd terms), the last
    // odd term in the first, then the halves joined: the order of the
    // two-wide SIMD reduction the sweep had, so the result does not depend
    // on the machine's SIMD width
    scalar sF[2] = {0, 0}, sRdF[2] = {0, 0}, sD2[2] = {0, 0}, sIn[2] = {0, 0};
    const label nEven = nNbrs - nNbrs % 2;
    for (label k = 0; k < nEven; k += 2)
    {
        for (label l = 0; l < 2; ++l)
        {
            sF[l] += tF[k + l];
            sRdF[l] += tRdF[k + l];
            sD2[l] += tD2[k + l];
            sIn[l] += tIn[k + l];
        }
    }
    if (nEven < nNbrs)
    {
        sF[0] += tF[nEven];
        sRdF[0] += tRdF[nEven];
        sD2[0] += tD2[nEven];
        sIn[0] += tIn[nEven];
    }
    const scalar sumF = sF[0] + sF[1];
    const scalar sumRdF = sRdF[0] + sRdF[1];
    const scalar sumD2 = sD2[0] + sD2[1];
    const scalar nInSupport = sIn[0] + sIn[1];
    sumFOut = sumF;
    sumRdFOut = sumRdF;
    sumD2Out = sumD2;
    nInSupportOut = nInSupport;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Shape>
Foam::densityStatistics Foam::sphInteractionsImpl<Shape>::solveDensity
(
    sphCloud& cloud,
    const neighbourSearch& neighbours,
    const sphGhosts& ghosts,
    const wallContacts& contacts,
    const wallCorrection& correction,
    const densityControls& controls,
    UList<scalar>& hSlope
) const
{
    const bool wantSlope = hSlope.size() > 0;
    const label n = cloud.size();
    const label nLocal = cloud.nLocal();
    const vectorField& x = cloud.position;
    const scalarField& m = cloud.mass;
    const neighbourDecoder nbr(x, ghosts, neighbours);

    scalarField& rho = cloud.density;
    scalarField& h = cloud.smoothingLength;
    // rho h^d of particle i (8), hRatio^d m_i
    const scalar hd = cloud.hConstantPerMass();

    // Relative residual left at each particle
    scalarField residual(n, Zero);

    const scalar f0 = Shape::f(0);
    const bool variableH = controls.variableH;
    const scalar tol = controls.tolerance;
    const label maxIter = controls.maxIterations;

    // A Newton correction below this is taken without checking its residual
    const scalar acceptStep = 0.1*std::sqrt(tol);

    const scalar maxHRatio = controls.maxHRatio;
    const scalar maxH = controls.maxH;
    const scalar minH = controls.minH;
    const scalar blend = controls.minHBlend;    // > 0: the C1 floor
    const scalar rhoRef = controls.referenceDensity;
    List<char> cappedFlag(n, char(0));
    threadScratch scratch;

    neighbours.forAllParticles
    (
        [&](const label i, const label* nbrs, const label nNbrs)
        {
            if (i >= nLocal)
            {
                return;     // a ghost takes its parent's density, a halo
                            // particle the one its own rank solves
            }
            const point xi = x[i];
            scalar rhoi = rho[i];
            const scalar hMax = min
            (
                maxHRatio*particleRelations::hFromDensity<Dim>((hd*m[i]), rhoRef),
                maxH
            );
            // h held in [hMin, hMax]: outside, the particle keeps the bound
            // (a constant-h particle, the plain sum); with the C1 floor
            // (blend > 0) only the cap is such a bound
            const scalar hMin = blend > 0 ? 0 : min(minH, hMax);
            auto bound = [&](const scalar hRho)
            {
                return hRho > hMax ? hMax : hRho < hMin ? hMin : hRho;
            };
            // h of a density: (8), through the C1 floor when blend > 0; and
            // c = (dh/drho)/(dh/drho of (8)) = slope h(rho)/h, 1 without it
            auto hOf = [&](const scalar rhoX, scalar& cX)
            {
                const scalar hRho = particleRelations::hFromDensity<Dim>((hd*m[i]), rhoX);
                if (blend > 0)
                {
                    scalar slope;
                    const scalar hF = particleRelations::flooredH(hRho, minH, blend, slope);
                    cX = slope*hRho/hF;
                    return hF;
                }
                cX = 1;
                return hRho;
            };
            scalar c = 1;
            scalar hi = variableH ? hOf(rhoi, c) : h[i];
            bool capped = variableH && bound(hi) != hi;
            hi = bound(hi);
            scalar S = 0, alpha = 0, Gamma = 1, hdGammadh = 0;
            label iter = 0;
            label count = 0;

            // The distances and masses of the neighbours, once: the
            // Newton-Raphson sweeps then run over contiguous arrays (and
            // room for their terms)
            scalar* __restrict__ nbrRp = scratch.get(6*nNbrs);
            scalar* __restrict__ nbrMp = nbrRp + nNbrs;
            scalar* __restrict__ terms = nbrMp + nNbrs;
            for (label k = 0; k < nNbrs; ++k)
            {
                vector d;
                label g;
                const label p = nbr.decode<Dim>(nbrs[k], xi, d, g);
                nbrRp[k] = magSqr(d);
                nbrMp[k] = m[p];
            }
            #pragma omp simd
            for (label k = 0; k < nNbrs; ++k)
            {
                nbrRp[k] = std::sqrt(nbrRp[k]);
            }

            for (;;)
            {
                const scalar invH = 1/hi;

                // Sums of m f, m r f' and m r ((d+1) f' + q f'') for S, alpha
                // and d alpha/dh (eqs. 6, 21), self included; the kernel is
                // zero beyond its support, so the sums need no branch
                scalar sumF, sumRdF, sumD2, nInSupport;
                densitySums
                (
                    nbrRp, nbrMp, nNbrs, invH, terms,
                    sumF, sumRdF, sumD2, nInSupport
                );
                sumF += m[i]*f0;
                count = label(nInSupport);
                const scalar sigmaHd = Shape::sigma()*K::powDim(invH);
                S = sigmaHd*sumF;
                alpha = -sigmaHd*invH*sumRdF;

                contacts.gamma(correction, i, invH, Gamma, hdGammadh);

                if (!variableH || capped)
                {
                    rhoi = S/Gamma;
                    residual[i] = 0;
                    scalar cBack;
                    const scalar hRho = hOf(rhoi, cBack);
                    if (capped && bound(hRho) == hRho)
                    {
                        // back within the bounds: solve with h = h(rho)
                        capped = false;
                        hi = hRho;
                        c = cBack;
                        ++iter;
                        continue;
                    }
                    break;
                }

                // Residual (51) and convergence (58)
                const scalar R = Gamma*rhoi - S;
                residual[i] = mag(R)/rhoi;
                if (residual[i] <= tol || iter >= maxIter)
                {
                    break;
                }

                // Newton-Raphson (53) with dR/drho of (55); with the C1
                // floor its h-derivative part times c (dh/drho is c times
                // that of (8))
                const scalar dRdrho =
                    blend > 0
                  ? Gamma + c*(-hdGammadh/Dim + alpha/(rhoi*Dim) - S/rhoi)
                  : -hdGammadh/Dim + alpha/(rhoi*Dim) + Gamma - S/rhoi;
                scalar rhoNew = rhoi - R/dRdrho;

                // Safeguard: at most a factor of 2 per iteration
                bool guarded = false;
                if (!(rhoNew > 0.5*rhoi)) { rhoNew = 0.5*rhoi; guarded = true; }
                if (!(rhoNew < 2*rhoi)) { rhoNew = 2*rhoi; guarded = true; }

                const scalar step = mag(rhoNew - rhoi)/rhoi;
                scalar cNew;
                const scalar hNew = hOf(rhoNew, cNew);
                ++iter;

                if (!guarded && step <= acceptStep)
                {
                    // A correction this small leaves, Newton-Raphson being
                    // quadratic, a residual below tol/100: take it without
                    // another sweep, with alpha advanced to the new h to
                    // second order and Gamma evaluated there
                    const scalar dAlphadh = sigmaHd*invH*invH*sumD2;
                    alpha += dAlphadh*(hNew - hi);
                    rhoi = rhoNew;
                    hi = hNew;
                    c = cNew;
                    contacts.gamma(correction, i, 1/hi, Gamma, hdGammadh);
                    residual[i] = 0.01*tol*sqr(step/acceptStep);
                    break;
                }

                rhoi = rhoNew;
                hi = hNew;
                c = cNew;
                if (bound(hi) != hi)
                {
                    capped = true;
                    hi = bound(hi);
                }
            }

            rho[i] = rhoi;
            h[i] = hi;
            cloud.wallGamma[i] = Gamma;
            cloud.nNeighbours[i] = count;
            cloud.densityIterations[i] = iter;

            // beta (eq. 24 with y gamma'/h as in (55)); 1/Gamma for constant
            // h; with the C1 floor 1/(dR/drho) at R = 0, between the two
            cloud.beta[i] =
                !variableH || capped ? 1/Gamma
              : blend > 0
              ? 1/(Gamma*(1 - c) + c*(-hdGammadh/Dim + alpha/(rhoi*Dim)))
              : 1/(-hdGammadh/Dim + alpha/(rhoi*Dim));
            cappedFlag[i] = capped || (blend > 0 && c < 1);

            // dh/drho: c times that of (8), -h/(d rho); 0 where h is held
            if (wantSlope)
            {
                hSlope[i] = !variableH || capped ? 0 : -c*hi/(Dim*rhoi);
            }
        }
    );

    // Statistics, in particle order
    densityStatistics stats;
    for (label i = 0; i < nLocal; ++i)
    {
        const label iter = cloud.densityIterations[i];
        stats.totalIterations += iter;
        stats.maxIterations = max(stats.maxIterations, iter);

        if (variableH && !(residual[i] <= tol))
        {
            if (stats.nUnconverged == 0 || residual[i] > stats.worstResidual)
            {
                stats.firstUnconverged = i;
                stats.worstResidual = residual[i];
            }
            ++stats.nUnconverged;
        }
        if (!(rho[i] > 0) || !std::isfinite(rho[i]) || !std::isfinite(cloud.beta[i]))
        {
            if (stats.nInvalid == 0)
            {
                stats.firstInvalid = i;
            }
            ++stats.nInvalid;
        }
        if (cappedFlag[i])
        {
            ++stats.nCapped;
        }
    }

    return stats;
}


// ************************************************************************* //
