/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Namespace
    Foam::newtonianTerms

Description
    The paper's dissipative potential of a Newtonian fluid, eqs. (43)-(48),
    what each particle contributes:
        pi_dis  = sum_I m_I psi(d_I)                              (44)
        psi(d)  = nu d' : d',  d' = d - tr(d) I/dim,  2d = L + L^T   (45)
        m dpsi/dd = 2 m nu d' = S  (the stress sigma = 2 mu d', 46)
        L_I = grad v_I = sum_J (v_J - v_I) (x) g_IJ                (47)
    with the corrected gradient g_IJ = -V_J w_IJ B_I d_IJ: B_I = M_I^-1,
    M_I = -sum_J V_J w_IJ d_IJ (x) d_IJ, so that L is exact for linear
    velocity fields (rigid rotation dissipates nothing) where M_I is well
    conditioned (else B_I = I); V_J = m_J/rho_J, w = (dW/dr)/r.
    The force T_vis_I = d pi_dis/d v_I (48) follows by the chain rule:
        T_vis_I = sum_K S_K g_KI - S_I sum_J g_IJ,
    the sums over the particles K that see I and the neighbours J of I
    (sphInteractionsImplViscosity.C runs them).  Quadratic in v, so the
    dissipation rate is v . T_vis = 2 pi_dis >= 0.

SourceFiles
    newtonianTerms.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_newtonianTerms_H
#define vhSPH_newtonianTerms_H

#include "scalar.H"
#include <Eigen/Dense>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace newtonianTerms
{

template<int Dim>
using Matrix = Eigen::Matrix<scalar, Dim, Dim>;


//- B = M^-1 where M is well conditioned (det above 1e-3 of (tr M/dim)^dim),
//- else the identity: the linearly consistent gradient correction
template<int Dim>
inline Matrix<Dim> gradientCorrection(const Matrix<Dim>& M)
{
    Matrix<Dim> B = Matrix<Dim>::Identity();
    const scalar trace = M.trace();
    if (trace > 0)
    {
        const scalar det = M.determinant();
        const scalar scale = std::pow(trace/Dim, scalar(Dim));
        if (det > 1e-3*scale)
        {
            B = M.inverse();
        }
    }
    return B;
}


//- The deviatoric rate of deformation d' of a velocity gradient L (45)
template<int Dim>
inline Matrix<Dim> deviatoricRate(const Matrix<Dim>& L)
{
    Matrix<Dim> D = 0.5*(L + L.transpose());
    D.diagonal().array() -= D.trace()/Dim;
    return D;
}


//- S = m dpsi/dd' = 2 m nu d'  (from 46)
template<int Dim>
inline Matrix<Dim> stress(const scalar m, const scalar nu, const Matrix<Dim>& D)
{
    return (2*m*nu)*D;
}


//- m psi(d') = m nu d':d'  (44, 45)
template<int Dim>
inline scalar potential(const scalar m, const scalar nu, const Matrix<Dim>& D)
{
    return m*nu*(D.array()*D.array()).sum();
}

} // End namespace newtonianTerms
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
