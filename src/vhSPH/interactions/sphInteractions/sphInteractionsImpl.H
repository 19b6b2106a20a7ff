/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphInteractionsImpl

Description
    The pair loops of sphInteractions for one kernel shape in its dimension
    (Shape = kernelShapes::cubicSpline<2>, ...).  Every loop is over
    particles I (in parallel) and their neighbours J, writes only data of I,
    and sums in the order of the neighbour lists, so results do not depend
    on the number of threads.

    Notation: d = x_J - x_I (minimum image), r = |d|,
    w_IJ = (dW/dr)/r (r, h_I), Q_I = beta_I p_I/rho_I^2.

SourceFiles
    sphInteractionsImpl.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphInteractionsImpl_H
#define vhSPH_sphInteractionsImpl_H

#include "sphInteractions.H"
#include "kernelShapes.H"
#include <Eigen/Dense>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class sphInteractionsImpl Declaration
\*---------------------------------------------------------------------------*/

template<class Shape>
class sphInteractionsImpl
:
    public sphInteractions
{
    // Private Typedefs

        static constexpr int Dim = Shape::dim;
        typedef kernelShapes::kernelFunctions<Shape> K;
        typedef Eigen::Matrix<scalar, Dim, Dim> Matrix;
        typedef Eigen::Matrix<scalar, Dim, 1> Vector;


    // Private Member Functions

        //- Decode a list entry: the particle whose data it carries (the
        //- parent, for a ghost), the ghost index (-1 for a particle), and
        //- the separation T(x_J) - x_I through its image T, in the first Dim
        //- directions
        static inline label neighbour
        (
            const label entry,
            const point& xi,
            const vectorField& x,
            const sphGhosts& ghosts,
            const List<imageTransform>& images,
            vector& d,
            label& ghostIndex
        )
        {
            const label j = neighbourSearch::index(entry);
            const label k = neighbourSearch::image(entry);
            label p;
            point xj;
            if (j < ghosts.nReal)
            {
                p = j;
                ghostIndex = -1;
                xj = x[j];
            }
            else
            {
                ghostIndex = j - ghosts.nReal;
                p = ghosts.parent[ghostIndex];
                xj = ghosts.position[ghostIndex];
            }
            if (k)
            {
                xj = images[k].apply(xj);
            }
            d.x() = xj.x() - xi.x();
            d.y() = Dim > 1 ? xj.y() - xi.y() : 0;
            d.z() = Dim > 2 ? xj.z() - xi.z() : 0;
            return p;
        }

        //- The velocity of a neighbour (ghost: dG/dx v_P), through its image
        static inline vector neighbourVelocity
        (
            const label entry,
            const label p,
            const label ghostIndex,
            const vectorField& U,
            const sphGhosts& ghosts,
            const List<imageTransform>& images
        )
        {
            vector v = ghostIndex < 0 ? U[p] : (ghosts.jacobian[ghostIndex] & U[p]);
            const label k = neighbourSearch::image(entry);
            return k == 0 ? v : images[k].applyVector(v);
        }

        //- Position of row i (a particle or a ghost)
        static inline const point& rowPosition
        (
            const label i,
            const vectorField& x,
            const sphGhosts& ghosts
        )
        {
            return i < ghosts.nReal ? x[i] : ghosts.position[i - ghosts.nReal];
        }

        //- Add to each particle what its ghosts feel, (dG/dx)^T f_g
        static void transferGhostForces
        (
            const sphGhosts& ghosts,
            const vectorField& ghostForce,
            vectorField& accel,
            const scalar sign
        )
        {
            const label n = ghosts.nReal;
            #pragma omp parallel for schedule(static)
            for (label i = 0; i < n; ++i)
            {
                for (label g = ghosts.offsets[i]; g < ghosts.offsets[i + 1]; ++g)
                {
                    accel[i] += sign*(ghosts.jacobian[g].T() & ghostForce[g]);
                }
            }
        }

        static inline scalar magSqr(const vector& d)
        {
            scalar r2 = d.x()*d.x();
            if (Dim > 1) r2 += d.y()*d.y();
            if (Dim > 2) r2 += d.z()*d.z();
            return r2;
        }

        static inline Vector toEigen(const vector& v)
        {
            Vector e;
            for (int k = 0; k < Dim; ++k) e(k) = v[k];
            return e;
        }

        //- h = (hConstant/rho)^(1/d)  (eq. 9)
        static inline scalar smoothingLength(const scalar C, const scalar rho)
        {
            const scalar ratio = C/rho;
            return Dim == 1 ? ratio : Dim == 2 ? std::sqrt(ratio) : std::cbrt(ratio);
        }

        //- Corrected-gradient matrix B_I = M_I^-1 and viscous stress term
        //- S_I = 2 m_I nu d'_I of every particle (eqs. 44-47)
        void viscousStress
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const scalar nu,
            const vectorField& U,
            std::vector<Matrix>& B,
            std::vector<Matrix>& S,
            scalarField& potential
        ) const;


public:

    // Constructors

        sphInteractionsImpl() = default;


    //- Destructor
    virtual ~sphInteractionsImpl() = default;


    // Member Functions

        virtual label dim() const
        {
            return Dim;
        }

        virtual densityStatistics solveDensity
        (
            sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const wallContacts& contacts,
            const wallCorrection& correction,
            const densityControls& controls,
            const scalarField& searchRadius
        ) const;

        virtual scalar internalForces
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const wallContacts& contacts,
            const wallCorrection& correction,
            vectorField& accel,
            scalarField& rhoDot,
            const pairViscosity& viscosity
        ) const;

        virtual scalar newtonianViscosity
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const scalar nu,
            const vectorField& U,
            vectorField& accel
        ) const;

        virtual scalar artificialViscosity
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const scalar alpha,
            const scalar beta,
            const vectorField& U,
            vectorField& accel
        ) const;

        virtual scalar dissipativePotential
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const scalar nu,
            const vectorField& U
        ) const;
};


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
    const scalarField& searchRadius
) const
{
    const label n = cloud.size();
    const vectorField& x = cloud.position;
    const scalarField& m = cloud.mass;
    const List<imageTransform>& images = neighbours.images();

    scalarField& rho = cloud.density;
    scalarField& h = cloud.smoothingLength;
    const scalarField& C = cloud.hConstant;

    // Relative residual left at each particle
    scalarField residual(n, Zero);

    const scalar f0 = Shape::f(0);
    const bool variableH = controls.variableH;
    const scalar tol = controls.tolerance;
    const label maxIter = controls.maxIterations;

    // A Newton correction below this is taken without checking its residual
    const scalar acceptStep = 0.1*std::sqrt(tol);

    const scalar maxHRatio = controls.maxHRatio;
    const scalar rhoRef = controls.referenceDensity;
    List<char> cappedFlag(n, char(0));

    neighbours.forAllParticles
    (
        [&](const label i, const label* nbrs, const label nNbrs)
        {
            if (i >= n)
            {
                return;     // a ghost: it takes its parent's density
            }
            const point xi = x[i];
            scalar rhoi = rho[i];
            const scalar hMax = maxHRatio*smoothingLength(C[i], rhoRef);
            bool capped = variableH && smoothingLength(C[i], rhoi) > hMax;
            scalar hi =
                capped ? hMax : variableH ? smoothingLength(C[i], rhoi) : h[i];
            scalar S = 0, alpha = 0, Gamma = 1, hdGammadh = 0;
            label iter = 0;
            label count = 0;

            // The distances and masses of the neighbours, once: the
            // Newton-Raphson sweeps then run over contiguous arrays
            thread_local std::vector<scalar> nbrR, nbrM;
            if (label(nbrR.size()) < nNbrs)
            {
                nbrR.resize(2*nNbrs);
                nbrM.resize(2*nNbrs);
            }
            scalar* __restrict__ nbrRp = nbrR.data();
            scalar* __restrict__ nbrMp = nbrM.data();
            for (label k = 0; k < nNbrs; ++k)
            {
                vector d;
                label g;
                const label p = neighbour(nbrs[k], xi, x, ghosts, images, d, g);
                nbrRp[k] = std::sqrt(magSqr(d));
                nbrMp[k] = m[p];
            }

            for (;;)
            {
                const scalar invH = 1/hi;

                // Sums of m f, m r f' and m r ((d+1) f' + q f'') for S, alpha
                // and d alpha/dh (eqs. 6, 21), self included; the kernel is
                // zero beyond its support, so the sums need no branch
                scalar sumF = 0;
                scalar sumRdF = 0;
                scalar sumD2 = 0;
                scalar inSupport = 0;
                #pragma omp simd reduction(+:sumF, sumRdF, sumD2, inSupport)
                for (label k = 0; k < nNbrs; ++k)
                {
                    const scalar r = nbrRp[k];
                    const scalar qr = r*invH;
                    const scalar q = qr < 2 ? qr : scalar(2);
                    scalar f, df;
                    Shape::fdf(q, f, df);
                    const scalar mk = nbrMp[k];
                    const scalar mr = mk*r;
                    sumF += mk*f;
                    sumRdF += mr*df;
                    sumD2 += mr*((Dim + 1)*df + q*Shape::d2f(q));
                    inSupport += qr < 2 ? scalar(1) : scalar(0);
                }
                sumF += m[i]*f0;
                count = label(inSupport);
                const scalar sigmaHd = Shape::sigma()*K::powDim(invH);
                S = sigmaHd*sumF;
                alpha = -sigmaHd*invH*sumRdF;

                contacts.gamma(correction, i, invH, Gamma, hdGammadh);

                if (!variableH || capped)
                {
                    rhoi = S/Gamma;
                    residual[i] = 0;
                    if (capped && smoothingLength(C[i], rhoi) < hMax)
                    {
                        // back below the cap: solve with h = h(rho)
                        capped = false;
                        hi = smoothingLength(C[i], rhoi);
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

                // Newton-Raphson (53) with dR/drho of (55)
                const scalar dRdrho =
                    -hdGammadh/Dim + alpha/(rhoi*Dim) + Gamma - S/rhoi;
                scalar rhoNew = rhoi - R/dRdrho;

                // Safeguard: at most a factor of 2 per iteration
                bool guarded = false;
                if (!(rhoNew > 0.5*rhoi)) { rhoNew = 0.5*rhoi; guarded = true; }
                if (!(rhoNew < 2*rhoi)) { rhoNew = 2*rhoi; guarded = true; }

                const scalar step = mag(rhoNew - rhoi)/rhoi;
                const scalar hNew = smoothingLength(C[i], rhoNew);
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
                    contacts.gamma(correction, i, 1/hi, Gamma, hdGammadh);
                    residual[i] = 0.01*tol*sqr(step/acceptStep);
                    break;
                }

                rhoi = rhoNew;
                hi = hNew;
                if (hi > hMax)
                {
                    capped = true;
                    hi = hMax;
                }
            }

            rho[i] = rhoi;
            h[i] = hi;
            cloud.wallGamma[i] = Gamma;
            cloud.nNeighbours[i] = count;
            cloud.densityIterations[i] = iter;

            // beta (eq. 24 with y gamma'/h as in (55)); 1/Gamma for constant h
            cloud.beta[i] =
                variableH && !capped
              ? 1/(-hdGammadh/Dim + alpha/(rhoi*Dim))
              : 1/Gamma;
            cappedFlag[i] = capped;
        }
    );

    // Statistics, in particle order
    densityStatistics stats;
    for (label i = 0; i < n; ++i)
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
        if (variableH && 2*h[i] > searchRadius[i]*(1 + 1e-12))
        {
            ++stats.nOutOfReach;
        }
        if (cappedFlag[i])
        {
            ++stats.nCapped;
        }
    }

    return stats;
}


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
    const scalar avAlpha = viscosity.alpha;
    const scalar avBeta = viscosity.beta;
    const scalarField& c = cloud.soundSpeed;
    scalarField power(av ? cloud.size() : 0, Zero);
    const label n = cloud.size();
    const vectorField& x = cloud.position;
    const vectorField& v = cloud.velocity;
    const scalarField& m = cloud.mass;
    const scalarField& rho = cloud.density;
    const scalarField& h = cloud.smoothingLength;
    const List<imageTransform>& images = neighbours.images();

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
                    const label j = neighbour(nbrs[k], xg, x, ghosts, images, d, g);
                    if (g >= 0)
                    {
                        continue;   // ghost-ghost: no energy
                    }
                    const scalar r2 = magSqr(d);
                    if (r2 < 4*h[j]*h[j])
                    {
                        f += (m[j]*Q[j]*K::dWdrOverR(std::sqrt(r2), invH[j]))*d;
                    }
                }
                ghostForce[gi] = f;
                return;
            }

            const point xi = x[i];
            const vector vi = v[i];
            const scalar invHi = invH[i];
            const scalar Qi = Q[i];
            const scalar support2i = 4*h[i]*h[i];

            vector a(Zero);
            vector aVisc(Zero);
            scalar divergence = 0;

            for (label k = 0; k < nNbrs; ++k)
            {
                vector d;
                label g;
                const label j = neighbour(nbrs[k], xi, x, ghosts, images, d, g);
                const scalar r2 = magSqr(d);
                const scalar support2j = 4*h[j]*h[j];
                const bool inJ = r2 < support2j;
                if (r2 >= support2i && (g >= 0 || !inJ) && !(av && inJ))
                {
                    continue;
                }
                const scalar r = std::sqrt(r2);
                const scalar wij = r2 < support2i ? K::dWdrOverR(r, invHi) : 0;
                const scalar wjiKernel = inJ ? K::dWdrOverR(r, invH[j]) : 0;

                // eq. (41): -T_I/m_I = sum_J m_J (Q_J w_JI + Q_I w_IJ) d;
                // a ghost's density is its parent's, so only Q_I w_Ig here
                // and the rest comes through the ghosts of I
                const scalar wji = g < 0 ? wjiKernel : 0;
                a += (m[j]*(Q[j]*wji + Qi*wij))*d;

                // eq. (25): sum_J m_J grad W_I(x_J) . (v_J - v_I)
                const vector vij =
                    neighbourVelocity(nbrs[k], j, g, v, ghosts, images) - vi;
                divergence += m[j]*wij*(d & vij);

                // Monaghan's viscosity: v_IJ . x_IJ = (v_J - v_I) . d
                if (av)
                {
                    const scalar vx = vij & d;
                    if (vx < 0)
                    {
                        const scalar hBar = 0.5*(h[i] + h[j]);
                        const scalar mu = hBar*vx/(r2 + 0.01*hBar*hBar);
                        const scalar Pi =
                            (-avAlpha*0.5*(c[i] + c[j])*mu + avBeta*mu*mu)
                           /(0.5*(rho[i] + rho[j]));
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

    transferGhostForces(ghosts, ghostForce, accel, 1);

    scalar sum = 0;
    forAll(power, i)
    {
        sum += power[i];
    }
    return sum;
}


template<class Shape>
void Foam::sphInteractionsImpl<Shape>::viscousStress
(
    const sphCloud& cloud,
    const neighbourSearch& neighbours,
    const sphGhosts& ghosts,
    const scalar nu,
    const vectorField& U,
    std::vector<Matrix>& B,
    std::vector<Matrix>& S,
    scalarField& potential
) const
{
    const label n = cloud.size();
    const vectorField& x = cloud.position;
    const scalarField& m = cloud.mass;
    const scalarField& rho = cloud.density;
    const scalarField& h = cloud.smoothingLength;
    const List<imageTransform>& images = neighbours.images();

    B.resize(n);
    S.resize(n);
    potential.setSize(n);

    neighbours.forAllParticles
    (
        [&](const label i, const label* nbrs, const label nNbrs)
        {
            if (i >= n)
            {
                return;
            }
            const point xi = x[i];
            const Vector vi = toEigen(U[i]);
            const scalar invHi = 1/h[i];
            const scalar support2 = 4*h[i]*h[i];

            // M_I = sum V_J d (x) grad_I W = -sum V_J w_IJ d (x) d
            // L_I = sum V_J (v_J - v_I) (x) grad_I W
            Matrix M = Matrix::Zero();
            Matrix L = Matrix::Zero();
            for (label k = 0; k < nNbrs; ++k)
            {
                vector d;
                label g;
                const label j = neighbour(nbrs[k], xi, x, ghosts, images, d, g);
                const scalar r2 = magSqr(d);
                if (r2 >= support2)
                {
                    continue;
                }
                const scalar Vw =
                    (m[j]/rho[j])*K::dWdrOverR(std::sqrt(r2), invHi);
                const Vector de = toEigen(d);
                const Vector vj =
                    toEigen(neighbourVelocity(nbrs[k], j, g, U, ghosts, images));
                M.noalias() -= Vw*(de*de.transpose());
                L.noalias() -= Vw*((vj - vi)*de.transpose());
            }

            // Linear consistency: B = M^-1 where M is well conditioned
            Matrix Bi = Matrix::Identity();
            const scalar trace = M.trace();
            if (trace > 0)
            {
                const scalar det = M.determinant();
                const scalar scale = std::pow(trace/Dim, scalar(Dim));
                if (det > 1e-3*scale)
                {
                    Bi = M.inverse();
                }
            }

            const Matrix gradU = L*Bi;
            Matrix D = 0.5*(gradU + gradU.transpose());
            D.diagonal().array() -= D.trace()/Dim;

            B[i] = Bi;
            S[i] = (2*m[i]*nu)*D;                   // S = m d psi/d d
            potential[i] = m[i]*nu*(D.array()*D.array()).sum();  // (45)
        }
    );
}


template<class Shape>
Foam::scalar Foam::sphInteractionsImpl<Shape>::newtonianViscosity
(
    const sphCloud& cloud,
    const neighbourSearch& neighbours,
    const sphGhosts& ghosts,
    const scalar nu,
    const vectorField& U,
    vectorField& accel
) const
{
    const label n = cloud.size();
    const vectorField& x = cloud.position;
    const scalarField& m = cloud.mass;
    const scalarField& rho = cloud.density;
    const scalarField& h = cloud.smoothingLength;
    const List<imageTransform>& images = neighbours.images();

    std::vector<Matrix> B, S;
    scalarField potential;
    viscousStress(cloud, neighbours, ghosts, nu, U, B, S, potential);

    // S_J B_J of a neighbour, through a mirror image if there is one
    auto SB = [&](const label entry, const label j) -> Matrix
    {
        const imageTransform& Tk = images[neighbourSearch::image(entry)];
        if (Tk.identityA)
        {
            return S[j]*B[j];
        }
        Matrix A;
        for (int a = 0; a < Dim; ++a)
            for (int b = 0; b < Dim; ++b)
                A(a, b) = Tk.A(a, b);
        return A*S[j]*A.transpose()*(A*B[j]*A.transpose());
    };

    // T_vis_I = sum_K S_K g_KI - S_I sum_J g_IJ, with
    // g_IJ = -V_J w_IJ B_I d and g_JI = V_I w_JI B_J d
    vectorField Tvis(n, Zero);
    vectorField ghostT(ghosts.size(), Zero);

    neighbours.forAllParticles
    (
        [&](const label i, const label* nbrs, const label nNbrs)
        {
            if (i >= n)
            {
                // Ghost g: sum_K S_K g_Kg over the particles near it
                const label gi = i - n;
                const point& xg = ghosts.position[gi];
                const scalar Vg = m[ghosts.parent[gi]]/rho[ghosts.parent[gi]];
                Vector T = Vector::Zero();
                for (label k = 0; k < nNbrs; ++k)
                {
                    vector d;
                    label g;
                    const label j = neighbour(nbrs[k], xg, x, ghosts, images, d, g);
                    const scalar r2 = magSqr(d);
                    if (g >= 0 || r2 >= 4*h[j]*h[j])
                    {
                        continue;
                    }
                    const scalar wjg = K::dWdrOverR(std::sqrt(r2), 1/h[j]);
                    T.noalias() += (Vg*wjg)*(SB(nbrs[k], j)*toEigen(d));
                }
                for (int c = 0; c < Dim; ++c) ghostT[gi][c] = T(c);
                return;
            }

            const point xi = x[i];
            const scalar invHi = 1/h[i];
            const scalar support2i = 4*h[i]*h[i];
            const scalar Vi = m[i]/rho[i];
            const Matrix SBi = S[i]*B[i];

            Vector T = Vector::Zero();
            for (label k = 0; k < nNbrs; ++k)
            {
                vector d;
                label g;
                const label j = neighbour(nbrs[k], xi, x, ghosts, images, d, g);
                const scalar r2 = magSqr(d);
                const scalar support2j = 4*h[j]*h[j];
                if (r2 >= support2i && (g >= 0 || r2 >= support2j))
                {
                    continue;
                }
                const scalar r = std::sqrt(r2);
                const Vector de = toEigen(d);
                if (g < 0 && r2 < support2j)
                {
                    const scalar wji = K::dWdrOverR(r, 1/h[j]);
                    T.noalias() += (Vi*wji)*(SB(nbrs[k], j)*de);
                }
                if (r2 < support2i)
                {
                    const scalar wij = K::dWdrOverR(r, invHi);
                    T.noalias() += ((m[j]/rho[j])*wij)*(SBi*de);
                }
            }
            for (int c = 0; c < Dim; ++c) Tvis[i][c] = T(c);
        }
    );

    transferGhostForces(ghosts, ghostT, Tvis, 1);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        accel[i] -= Tvis[i]/m[i];
    }

    // 2 pi_dis = sum v . T_vis  (Euler: pi_dis is quadratic in v)
    scalar sum = 0;
    for (label i = 0; i < n; ++i)
    {
        sum += potential[i];
    }
    return 2*sum;
}


template<class Shape>
Foam::scalar Foam::sphInteractionsImpl<Shape>::dissipativePotential
(
    const sphCloud& cloud,
    const neighbourSearch& neighbours,
    const sphGhosts& ghosts,
    const scalar nu,
    const vectorField& U
) const
{
    std::vector<Matrix> B, S;
    scalarField potential;
    viscousStress(cloud, neighbours, ghosts, nu, U, B, S, potential);

    scalar sum = 0;
    forAll(potential, i)
    {
        sum += potential[i];
    }
    return sum;
}


template<class Shape>
Foam::scalar Foam::sphInteractionsImpl<Shape>::artificialViscosity
(
    const sphCloud& cloud,
    const neighbourSearch& neighbours,
    const sphGhosts& ghosts,
    const scalar alpha,
    const scalar beta,
    const vectorField& U,
    vectorField& accel
) const
{
    const label n = cloud.size();
    const vectorField& x = cloud.position;
    const scalarField& m = cloud.mass;
    const scalarField& rho = cloud.density;
    const scalarField& h = cloud.smoothingLength;
    const scalarField& c = cloud.soundSpeed;
    const List<imageTransform>& images = neighbours.images();

    scalarField power(n, Zero);

    neighbours.forAllParticles
    (
        [&](const label i, const label* nbrs, const label nNbrs)
        {
            if (i >= n)
            {
                return;
            }
            const point xi = x[i];
            const vector vi = U[i];
            const scalar hi = h[i];
            const scalar support2i = 4*hi*hi;

            vector a(Zero);
            for (label k = 0; k < nNbrs; ++k)
            {
                vector d;
                label g;
                const label j = neighbour(nbrs[k], xi, x, ghosts, images, d, g);
                const scalar r2 = magSqr(d);
                const scalar support2j = 4*h[j]*h[j];
                if (r2 >= support2i && r2 >= support2j)
                {
                    continue;
                }

                // v_IJ . x_IJ = (v_I - v_J) . (x_I - x_J) = -(v_I - v_J) . d
                const scalar vx =
                    -((vi - neighbourVelocity(nbrs[k], j, g, U, ghosts, images)) & d);
                if (vx >= 0)
                {
                    continue;
                }
                const scalar r = std::sqrt(r2);
                const scalar hBar = 0.5*(hi + h[j]);
                const scalar mu = hBar*vx/(r2 + 0.01*hBar*hBar);
                const scalar Pi =
                    (-alpha*0.5*(c[i] + c[j])*mu + beta*mu*mu)
                   /(0.5*(rho[i] + rho[j]));

                const scalar wij = r2 < support2i ? K::dWdrOverR(r, 1/hi) : 0;
                const scalar wji =
                    r2 < support2j ? K::dWdrOverR(r, 1/h[j]) : 0;

                // -m_J Pi_IJ grad_I Wbar, grad_I Wbar = -wBar d
                a += (m[j]*Pi*0.5*(wij + wji))*d;
            }
            accel[i] += a;
            power[i] = -m[i]*(vi & a);
        }
    );

    scalar sum = 0;
    for (label i = 0; i < n; ++i)
    {
        sum += power[i];
    }
    return sum;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
