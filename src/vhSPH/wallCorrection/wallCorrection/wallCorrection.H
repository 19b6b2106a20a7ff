/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::wallCorrection

Description
    The wall correction gamma(eps) of eqs. (5)-(7): the integral of the
    kernel over the fluid half-space of a plane wall at distance y = eps h
    from the particle, with gamma(0) = 1/2 and gamma(eps >= 2) = 1, and its
    derivative gamma'(eps).  For eps < 0 (a particle behind the wall)
    gamma(eps) = 1 - gamma(-eps), so that the wall force keeps pushing the
    particle back.

    Selected by the keyword \c wallCorrection (default \c exact):
      - exact     the half-space integral of the kernel in use, in its
                  dimension, computed once by quadrature
      - paperFit  the 2-D spline fit (50) of the paper (for reproducing it;
                  it is not the integral of the usual kernels)

    Both are stored as a piecewise cubic Hermite table of gamma on [0, 2]
    (2048 intervals, knots at the exact gamma and gamma'), evaluated inline
    without a virtual call; gamma' is the derivative of that same cubic, so
    forces stay the exact derivative of the energy.

SourceFiles
    wallCorrection.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_wallCorrection_H
#define vhSPH_wallCorrection_H

#include "sphKernel.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class wallCorrection Declaration
\*---------------------------------------------------------------------------*/

class wallCorrection
{
    // Private Data

        //- Number of table intervals on [0, 2]
        static constexpr label nIntervals_ = 2048;

        //- Interval width and its inverse
        static constexpr scalar delta_ = 2.0/nIntervals_;
        static constexpr scalar invDelta_ = nIntervals_/2.0;

        //- Cubic coefficients per interval: gamma = c0 + t(c1 + t(c2 + t c3))
        scalarList coeffs_;


protected:

    // Protected Member Functions

        //- Fill the table from the reference values; call from the
        //- constructor of a derived class
        void tabulate();


public:

    //- Runtime type information
    TypeName("wallCorrection");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            wallCorrection,
            dictionary,
            (const dictionary& dict, const sphKernel& kernel),
            (dict, kernel)
        );


    // Constructors

        wallCorrection();


    // Selectors

        //- Select by the keyword "wallCorrection" of dict (default exact)
        static autoPtr<wallCorrection> New
        (
            const dictionary& dict,
            const sphKernel& kernel
        );


    //- Destructor
    virtual ~wallCorrection() = default;


    // Member Functions

        //- Reference (untabulated) gamma(eps) and gamma'(eps) for
        //- 0 <= eps <= 2
        virtual void reference
        (
            const scalar eps,
            scalar& gamma,
            scalar& gammaPrime
        ) const = 0;

        //- Tabulated gamma(eps) and gamma'(eps) for any eps
        inline void evaluate
        (
            const scalar eps,
            scalar& gamma,
            scalar& gammaPrime
        ) const
        {
            const scalar a = eps < 0 ? -eps : eps;
            if (a >= 2)
            {
                gamma = eps < 0 ? 0 : 1;
                gammaPrime = 0;
                return;
            }
            const scalar x = a*invDelta_;
            label i = label(x);
            if (i >= nIntervals_) i = nIntervals_ - 1;
            const scalar t = x - i;
            const scalar* c = &coeffs_[4*i];
            const scalar g = c[0] + t*(c[1] + t*(c[2] + t*c[3]));
            gammaPrime = (c[1] + t*(2*c[2] + 3*t*c[3]))*invDelta_;
            gamma = eps < 0 ? 1 - g : g;
        }

        //- Tabulated gamma(eps)
        scalar gamma(const scalar eps) const
        {
            scalar g, gp;
            evaluate(eps, g, gp);
            return g;
        }

        //- Tabulated gamma'(eps)
        scalar gammaPrime(const scalar eps) const
        {
            scalar g, gp;
            evaluate(eps, g, gp);
            return gp;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
