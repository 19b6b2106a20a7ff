/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::exactWallCorrection

Description
    gamma(eps) computed from the kernel in use, in its dimension:
        gamma(eps) = 1/2 + int_0^eps F(s) ds,    gamma'(eps) = F(eps),
    where F(s) is the integral of W (h = 1) over the plane (line, point) at
    distance s from the particle:
        d = 1:  F(s) = sigma f(s)
        d = 2:  F(s) = 2 sigma int_0^sqrt(4 - s^2) f(sqrt(s^2 + t^2)) dt
        d = 3:  F(s) = 2 pi sigma int_s^2 f(r) r dr
    by Gauss-Legendre quadrature split where f changes piece (q = 1), to
    round-off; then tabulated (wallCorrection).

    \verbatim
        wallCorrection  exact;
    \endverbatim

SourceFiles
    exactWallCorrection.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_exactWallCorrection_H
#define vhSPH_exactWallCorrection_H

#include "wallCorrection.H"
#include "gaussLegendre.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                            Class exactWallCorrection Declaration
\*---------------------------------------------------------------------------*/

class exactWallCorrection
:
    public wallCorrection
{
    // Private Data

        //- The kernel (for its shape and dimension)
        const sphKernel& kernel_;

        //- Quadrature rule
        gaussLegendre rule_;

        //- gamma at eps = 0, 0.25, ..., 2 (cumulative integrals)
        scalarList gammaCoarse_;


    // Private Member Functions

        //- int_a^b F(s) ds
        scalar integralF(const scalar a, const scalar b) const;


public:

    //- Runtime type information
    TypeName("exact");


    // Constructors

        exactWallCorrection(const dictionary& dict, const sphKernel& kernel);


    //- Destructor
    virtual ~exactWallCorrection() = default;


    // Member Functions

        //- F(s) = gamma'(s): the kernel integrated over a plane at distance s
        scalar marginal(const scalar s) const;

        virtual void reference
        (
            const scalar eps,
            scalar& gamma,
            scalar& gammaPrime
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
