/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::paperFitWallCorrection

Description
    The paper's 2-D spline fit (50) (from Kulasegaram et al.):
        gamma  = 1 + (0.0625 - 0.0531 eps)(eps - 2)^3
        gamma' = (0.2937 - 0.2124 eps)(eps - 2)^2        0 <= eps <= 2
    Kept only to reproduce the paper: it is not the half-space integral of
    the 2-D cubic spline or Wendland kernels (gamma'(0) = 1.1748 against
    0.6821 for the cubic spline).  2-D only.

    \verbatim
        wallCorrection  paperFit;
    \endverbatim

SourceFiles
    paperFitWallCorrection.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_paperFitWallCorrection_H
#define vhSPH_paperFitWallCorrection_H

#include "wallCorrection.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class paperFitWallCorrection Declaration
\*---------------------------------------------------------------------------*/

class paperFitWallCorrection
:
    public wallCorrection
{
public:

    //- Runtime type information
    TypeName("paperFit");


    // Constructors

        paperFitWallCorrection(const dictionary& dict, const sphKernel& kernel);


    //- Destructor
    virtual ~paperFitWallCorrection() = default;


    // Member Functions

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
