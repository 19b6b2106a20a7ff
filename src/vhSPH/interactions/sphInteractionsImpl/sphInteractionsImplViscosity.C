/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    sphInteractionsImpl: the loops of the Newtonian dissipative potential,
    eqs. (43)-(48), whose terms are in newtonianTerms.H.

\*---------------------------------------------------------------------------*/

#include "newtonianTerms.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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
    const label nLocal = cloud.nLocal();
    const vectorField& x = cloud.position;
    const scalarField& m = cloud.mass;
    const scalarField& rho = cloud.density;
    const scalarField& h = cloud.smoothingLength;
    const neighbourDecoder nbr(x, ghosts, neighbours);

    B.resize(n);
    S.resize(n);
    potential.setSize(n, Zero);     // zero for the halo

    neighbours.forAllParticles
    (
        [&](const label i, const label* nbrs, const label nNbrs)
        {
            if (i >= nLocal)
            {
                return;     // a halo particle or a ghost
            }
            const point xi = x[i];
            const Vector vi = toEigen(U[i]);
            const scalar invHi = 1/h[i];

            // M_I = sum V_J d (x) grad_I W = -sum V_J w_IJ d (x) d
            // L_I = sum V_J (v_J - v_I) (x) grad_I W, uncorrected (47)
            Matrix M = Matrix::Zero();
            Matrix L = Matrix::Zero();
            for (label k = 0; k < nNbrs; ++k)
            {
                vector d;
                label g;
                const label j = nbr.decode<Dim>(nbrs[k], xi, d, g);
                const scalar r2 = magSqr(d);
                if (!kernelShapes::inSupport(r2, h[i]))
                {
                    continue;
                }
                const scalar Vw =
                    (m[j]/rho[j])*K::dWdrOverR(std::sqrt(r2), invHi);
                const Vector de = toEigen(d);
                const Vector vj =
                    toEigen(nbr.velocity(nbrs[k], j, g, U));
                M.noalias() -= Vw*(de*de.transpose());
                L.noalias() -= Vw*((vj - vi)*de.transpose());
            }

            // Linear consistency, then the terms of (44)-(46)
            const Matrix Bi = newtonianTerms::gradientCorrection<Dim>(M);
            const Matrix D = newtonianTerms::deviatoricRate<Dim>(L*Bi);

            B[i] = Bi;
            S[i] = newtonianTerms::stress<Dim>(m[i], nu, D);
            potential[i] = newtonianTerms::potential<Dim>(m[i], nu, D);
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
    vectorField& accel,
    const haloFill& fillHalo
) const
{
    const label n = cloud.size();
    const label nLocal = cloud.nLocal();
    const vectorField& x = cloud.position;
    const scalarField& m = cloud.mass;
    const scalarField& rho = cloud.density;
    const scalarField& h = cloud.smoothingLength;
    const neighbourDecoder nbr(x, ghosts, neighbours);

    std::vector<Matrix> B, S;
    scalarField potential;
    viscousStress(cloud, neighbours, ghosts, nu, U, B, S, potential);

    // The halo's B and S from the ranks that own them
    if (cloud.nHalo() && fillHalo)
    {
        for (std::vector<Matrix>* M : {&B, &S})
        {
            tensorField T(n, Zero);
            for (label i = 0; i < nLocal; ++i)
            {
                for (int a = 0; a < Dim; ++a)
                    for (int b = 0; b < Dim; ++b)
                        T[i](a, b) = (*M)[i](a, b);
            }
            fillHalo(T);
            for (label i = nLocal; i < n; ++i)
            {
                for (int a = 0; a < Dim; ++a)
                    for (int b = 0; b < Dim; ++b)
                        (*M)[i](a, b) = T[i](a, b);
            }
        }
    }

    // S_J B_J of a neighbour, through a mirror image if there is one
    auto SB = [&](const label entry, const label j) -> Matrix
    {
        const imageTransform& Tk = nbr.image(entry);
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

    // T_vis_I = sum_K S_K g_KI - S_I sum_J g_IJ (48), with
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
                    const label j = nbr.decode<Dim>(nbrs[k], xg, d, g);
                    const scalar r2 = magSqr(d);
                    if (g >= 0 || !kernelShapes::inSupport(r2, h[j]))
                    {
                        continue;
                    }
                    const scalar wjg = K::dWdrOverR(std::sqrt(r2), 1/h[j]);
                    T.noalias() += (Vg*wjg)*(SB(nbrs[k], j)*toEigen(d));
                }
                for (int c = 0; c < Dim; ++c) ghostT[gi][c] = T(c);
                return;
            }
            if (i >= nLocal)
            {
                return;     // a halo particle: its own rank's
            }

            const point xi = x[i];
            const scalar invHi = 1/h[i];
            const scalar Vi = m[i]/rho[i];
            const Matrix SBi = S[i]*B[i];

            Vector T = Vector::Zero();
            for (label k = 0; k < nNbrs; ++k)
            {
                vector d;
                label g;
                const label j = nbr.decode<Dim>(nbrs[k], xi, d, g);
                const scalar r2 = magSqr(d);
                const bool inI = kernelShapes::inSupport(r2, h[i]);
                const bool inJ = kernelShapes::inSupport(r2, h[j]);
                if (!inI && (g >= 0 || !inJ))
                {
                    continue;
                }
                const scalar r = std::sqrt(r2);
                const Vector de = toEigen(d);
                if (g < 0 && inJ)
                {
                    const scalar wji = K::dWdrOverR(r, 1/h[j]);
                    T.noalias() += (Vi*wji)*(SB(nbrs[k], j)*de);
                }
                if (inI)
                {
                    const scalar wij = K::dWdrOverR(r, invHi);
                    T.noalias() += ((m[j]/rho[j])*wij)*(SBi*de);
                }
            }
            for (int c = 0; c < Dim; ++c) Tvis[i][c] = T(c);
        }
    );

    transferGhostForces(ghosts, ghostT, Tvis);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nLocal; ++i)
    {
        accel[i] -= Tvis[i]/m[i];
    }

    // 2 pi_dis = sum v . T_vis  (Euler: pi_dis is quadratic in v)
    scalar sum = 0;
    for (label i = 0; i < nLocal; ++i)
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
    for (label i = 0; i < cloud.nLocal(); ++i)
    {
        sum += potential[i];
    }
    return sum;
}


// ************************************************************************* //
