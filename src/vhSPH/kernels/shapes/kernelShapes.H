/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Namespace
    Foam::kernelShapes

Description
    SPH kernel shapes as small pure functions (no state, no virtual calls),
    for use inside particle-pair loops.

    Every kernel has support 2h and the form of eq. (14):
        W(r, h) = sigma_d f(q) / h^d,    q = r/h,
    with sigma_d the normalisation in d space dimensions.  Each shape gives
        f(q), f'(q) = df/dq and f'(q)/q (finite at q = 0),
    so that
        dW/dr       = sigma_d f'(q) / h^(d+1)        (eq. 16, corrected)
        (dW/dr)/r   = sigma_d (f'(q)/q) / h^(d+2)
        dW/dh       = -(d W + r dW/dr)/h             (eq. 17).

    Shapes:
      - cubicSpline  the M4 B-spline (Monaghan and Lattanzio 1985)
      - wendlandC2   Wendland (1995) C2; in 1-D the psi_{3,1} function
      - wendlandC4   Wendland C4; in 1-D the psi_{4,2} function
    and f''(q), for the h-derivative of alpha (eq. 21) in the density
    iterations.
    The 1-D Wendland functions differ from the 2-D/3-D ones: the 2-D/3-D
    functions are not positive definite in 1-D.

SourceFiles
    kernelShapes.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_kernelShapes_H
#define vhSPH_kernelShapes_H

#include "scalar.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kernelShapes
{

//- Support radius in units of h, common to every kernel here
constexpr scalar supportRadius = 2.0;

//- Whether a neighbour at squared distance r2 lies in the support of a
//- kernel of smoothing length h: r < 2h
inline bool inSupport(const scalar r2, const scalar h)
{
    const scalar R = supportRadius*h;
    return r2 < R*R;
}


/*---------------------------------------------------------------------------*\
                         Struct cubicSpline Declaration
\*---------------------------------------------------------------------------*/

template<int Dim>
struct cubicSpline
{
    static constexpr int dim = Dim;

    static constexpr scalar sigma()
    {
        return
            Dim == 1 ? 2.0/3.0
          : Dim == 2 ? 10.0/(7.0*constant::mathematical::pi)
          : 1.0/constant::mathematical::pi;
    }

    // Branch-free, as f = (2 - q)+^3/4 - (1 - q)+^3 (x+ = max(x, 0)), so
    // that the pair loops do not mispredict where q crosses 1

    static inline scalar f(const scalar q)
    {
        const scalar a = q < 2 ? 2 - q : 0;
        const scalar b = q < 1 ? 1 - q : 0;
        return 0.25*a*a*a - b*b*b;
    }

    static inline scalar df(const scalar q)
    {
        const scalar a = q < 2 ? 2 - q : 0;
        const scalar b = q < 1 ? 1 - q : 0;
        return -0.75*a*a + 3*b*b;
    }

    //- f'(q)/q, finite at q = 0: -3 + 2.25 q for q < 1
    static inline scalar dfOverQ(const scalar q)
    {
        const scalar a = q < 2 ? 2 - q : 0;
        const scalar inner = -3 + 2.25*q;
        const scalar outer = -0.75*a*a/(q > 1 ? q : 1);
        return q < 1 ? inner : outer;
    }

    //- f''(q)
    static inline scalar d2f(const scalar q)
    {
        const scalar a = q < 2 ? 2 - q : 0;
        const scalar b = q < 1 ? 1 - q : 0;
        return 1.5*a - 6*b;
    }

    //- f and f' together
    static inline void fdf(const scalar q, scalar& fq, scalar& dfq)
    {
        const scalar a = q < 2 ? 2 - q : 0;
        const scalar b = q < 1 ? 1 - q : 0;
        const scalar a2 = a*a;
        const scalar b2 = b*b;
        fq = 0.25*a2*a - b2*b;
        dfq = -0.75*a2 + 3*b2;
    }
};


/*---------------------------------------------------------------------------*\
                         Struct wendlandC2 Declaration
\*---------------------------------------------------------------------------*/

template<int Dim>
struct wendlandC2
{
    static constexpr int dim = Dim;

    static constexpr scalar sigma()
    {
        return
            Dim == 1 ? 5.0/8.0
          : Dim == 2 ? 7.0/(4.0*constant::mathematical::pi)
          : 21.0/(16.0*constant::mathematical::pi);
    }

    static inline scalar f(const scalar q)
    {
        const scalar u = q < 2 ? 1 - 0.5*q : 0;     // zero beyond the support
        if (Dim == 1)
        {
            return u*u*u*(1 + 1.5*q);       // (1-q/2)^3 (1 + 3q/2)
        }
        const scalar u2 = u*u;
        return u2*u2*(1 + 2*q);             // (1-q/2)^4 (1 + 2q)
    }

    static inline scalar dfOverQ(const scalar q)
    {
        const scalar u = q < 2 ? 1 - 0.5*q : 0;     // zero beyond the support
        if (Dim == 1)
        {
            return -3*u*u;
        }
        return -5*u*u*u;
    }

    static inline scalar df(const scalar q)
    {
        return q*dfOverQ(q);
    }

    static inline scalar d2f(const scalar q)
    {
        const scalar u = q < 2 ? 1 - 0.5*q : 0;     // zero beyond the support
        if (Dim == 1)
        {
            return u*(4.5*q - 3);
        }
        return u*u*(10*q - 5);
    }

    static inline void fdf(const scalar q, scalar& fq, scalar& dfq)
    {
        const scalar u = q < 2 ? 1 - 0.5*q : 0;     // zero beyond the support
        const scalar u2 = u*u;
        if (Dim == 1)
        {
            fq = u2*u*(1 + 1.5*q);
            dfq = -3*q*u2;
        }
        else
        {
            fq = u2*u2*(1 + 2*q);
            dfq = -5*q*u2*u;
        }
    }
};


/*---------------------------------------------------------------------------*\
                         Struct wendlandC4 Declaration
\*---------------------------------------------------------------------------*/

template<int Dim>
struct wendlandC4
{
    static constexpr int dim = Dim;

    static constexpr scalar sigma()
    {
        return
            Dim == 1 ? 3.0/4.0
          : Dim == 2 ? 9.0/(4.0*constant::mathematical::pi)
          : 495.0/(256.0*constant::mathematical::pi);
    }

    static inline scalar f(const scalar q)
    {
        const scalar u = q < 2 ? 1 - 0.5*q : 0;     // zero beyond the support
        const scalar u2 = u*u;
        if (Dim == 1)
        {
            // (1-q/2)^5 (1 + 5q/2 + 2q^2)
            return u2*u2*u*(1 + q*(2.5 + 2*q));
        }
        // (1-q/2)^6 (1 + 3q + 35q^2/12)
        return u2*u2*u2*(1 + q*(3 + (35.0/12.0)*q));
    }

    static inline scalar dfOverQ(const scalar q)
    {
        const scalar u = q < 2 ? 1 - 0.5*q : 0;     // zero beyond the support
        const scalar u2 = u*u;
        if (Dim == 1)
        {
            return -3.5*u2*u2*(1 + 2*q);
        }
        return -(14.0/3.0)*u2*u2*u*(1 + 2.5*q);
    }

    static inline scalar df(const scalar q)
    {
        return q*dfOverQ(q);
    }

    static inline scalar d2f(const scalar q)
    {
        const scalar u = q < 2 ? 1 - 0.5*q : 0;     // zero beyond the support
        const scalar u2 = u*u;
        if (Dim == 1)
        {
            return -3.5*u2*u*(1 + q*(1.5 - 6*q));
        }
        return -(14.0/3.0)*u2*u2*(1 + q*(2 - 8.75*q));
    }

    static inline void fdf(const scalar q, scalar& fq, scalar& dfq)
    {
        const scalar u = q < 2 ? 1 - 0.5*q : 0;     // zero beyond the support
        const scalar u2 = u*u;
        const scalar u4 = u2*u2;
        if (Dim == 1)
        {
            fq = u4*u*(1 + q*(2.5 + 2*q));
            dfq = -3.5*q*u4*(1 + 2*q);
        }
        else
        {
            fq = u4*u2*(1 + q*(3 + (35.0/12.0)*q));
            dfq = -(14.0/3.0)*q*u4*u*(1 + 2.5*q);
        }
    }
};


/*---------------------------------------------------------------------------*\
                      Struct kernelFunctions Declaration
\*---------------------------------------------------------------------------*/

//- W, dW/dr and (dW/dr)/r of a shape in its dimension, given r and 1/h:
//  what the pair loops call.  All inline, no branches beyond the shape's.
template<class Shape>
struct kernelFunctions
{
    static constexpr int dim = Shape::dim;

    //- (1/h)^d
    static inline scalar powDim(const scalar invH)
    {
        return dim == 1 ? invH : dim == 2 ? invH*invH : invH*invH*invH;
    }

    //- W(r, h)  (eq. 14)
    static inline scalar W(const scalar r, const scalar invH)
    {
        return Shape::sigma()*powDim(invH)*Shape::f(r*invH);
    }

    //- dW/dr  (eq. 16 with h^(d+1))
    static inline scalar dWdr(const scalar r, const scalar invH)
    {
        return Shape::sigma()*powDim(invH)*invH*Shape::df(r*invH);
    }

    //- (dW/dr)/r: the gradient is (x_J - x_I)*gradWOverR
    static inline scalar dWdrOverR(const scalar r, const scalar invH)
    {
        const scalar invH2 = invH*invH;
        return Shape::sigma()*powDim(invH)*invH2*Shape::dfOverQ(r*invH);
    }

    //- dW/dh = -(d W + r dW/dr)/h  (eq. 17)
    static inline scalar dWdh(const scalar r, const scalar invH)
    {
        return -(dim*W(r, invH) + r*dWdr(r, invH))*invH;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace kernelShapes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
