/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::equationsOfState::idealGas

Description
    An ideal gas at constant entropy (adiabatic, reversible; not from the
    paper's examples):
        p = K rho^gamma,   K = p0/rho0^gamma,
        pi = K rho^(gamma-1)/(gamma - 1),   c = sqrt(gamma p/rho).

    \verbatim
        equationOfState
        {
            type    idealGas;
            gamma   1.4;            // ratio of specific heats
            p0      1e5;            // pressure at rho0
            rho0    1.2;
        }
    \endverbatim

SourceFiles
    idealGas.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_idealGasEquationOfState_H
#define vhSPH_idealGasEquationOfState_H

#include "equationOfStateFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace equationsOfState
{

/*---------------------------------------------------------------------------*\
                           Class idealGas Declaration
\*---------------------------------------------------------------------------*/

class idealGas final
:
    public equationOfStateFields<idealGas>
{
    // Private Data

        const scalar gamma_;
        const scalar p0_;
        const scalar rho0_;
        const scalar K_;


public:

    //- Runtime type information
    TypeName("idealGas");


    // Constructors

        idealGas(const dictionary& dict, const vector& g);


    //- Destructor
    virtual ~idealGas() = default;


    // Member Functions

        virtual scalar pi(const scalar rho) const
        {
            return K_*std::pow(rho, gamma_ - 1)/(gamma_ - 1);
        }

        virtual scalar p(const scalar rho) const
        {
            return K_*std::pow(rho, gamma_);
        }

        virtual scalar c(const scalar rho) const
        {
            return std::sqrt(gamma_*K_*std::pow(rho, gamma_ - 1));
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
