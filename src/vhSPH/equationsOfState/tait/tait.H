/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::equationsOfState::tait

Description
    Tait's equation for a weakly compressible liquid (Monaghan 1994; not from
    the paper):
        p = B ((rho/rho0)^gamma - 1) + pBackground,  B = rho0 c0^2/gamma
    with internal energy per unit mass (so that p = rho^2 dpi/drho)
        pi = B rho0^-gamma rho^(gamma-1)/(gamma - 1) + (B - pBackground)/rho.

    \verbatim
        equationOfState
        {
            type        tait;
            rho0        1000;       // reference density
            c0          20;         // wave speed at rho0
            gamma       7;          // default 7
            pBackground 0;          // default 0
        }
    \endverbatim

SourceFiles
    tait.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_taitEquationOfState_H
#define vhSPH_taitEquationOfState_H

#include "equationOfStateFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace equationsOfState
{

/*---------------------------------------------------------------------------*\
                           Class tait Declaration
\*---------------------------------------------------------------------------*/

class tait final
:
    public equationOfStateFields<tait>
{
    // Private Data

        const scalar rho0_;
        const scalar c0_;
        const scalar gamma_;
        const scalar pBackground_;
        const scalar B_;


public:

    //- Runtime type information
    TypeName("tait");


    // Constructors

        tait(const dictionary& dict, const vector& g);


    //- Destructor
    virtual ~tait() = default;


    // Member Functions

        virtual scalar pi(const scalar rho) const
        {
            return B_*std::pow(rho/rho0_, gamma_)/((gamma_ - 1)*rho) + (B_ - pBackground_)/rho;
        }

        virtual scalar p(const scalar rho) const
        {
            return B_*(std::pow(rho/rho0_, gamma_) - 1) + pBackground_;
        }

        virtual scalar c(const scalar rho) const
        {
            return std::sqrt(B_*gamma_*std::pow(rho/rho0_, gamma_ - 1)/rho0_);
        }

        virtual scalar referenceDensity() const
        {
            return rho0_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace equationsOfState
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
