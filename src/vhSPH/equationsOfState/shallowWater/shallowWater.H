/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::equationsOfState::shallowWater

Description
    The shallow-water equations as a 2-D (or 1-D) barotropic fluid (section 8):
    the density is the mass per unit projected area, rho = depth rhoW
    (eq. 63), and the internal energy per unit mass
        pi(rho) = g rho/(2 rhoW)
    gives p = rho^2 dpi/drho = rhoW g depth^2/2 (the depth-integrated
    hydrostatic pressure) and c = sqrt(g depth).  g is the magnitude of
    constant/g.

    \verbatim
        equationOfState
        {
            type    shallowWater;
            rhoW    1000;           // water density [kg/m^3] (default 1000)
        }
    \endverbatim

SourceFiles
    shallowWater.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_shallowWaterEquationOfState_H
#define vhSPH_shallowWaterEquationOfState_H

#include "equationOfStateFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace equationsOfState
{

/*---------------------------------------------------------------------------*\
                           Class shallowWater Declaration
\*---------------------------------------------------------------------------*/

class shallowWater final
:
    public equationOfStateFields<shallowWater>
{
    // Private Data

        //- Water density
        const scalar rhoW_;

        //- Magnitude of gravity
        const scalar g_;


public:

    //- Runtime type information
    TypeName("shallowWater");


    // Constructors

        shallowWater(const dictionary& dict, const vector& g);


    //- Destructor
    virtual ~shallowWater() = default;


    // Member Functions

        virtual scalar pi(const scalar rho) const
        {
            return 0.5*g_*rho/rhoW_;
        }

        virtual scalar p(const scalar rho) const
        {
            return 0.5*g_*rho*rho/rhoW_;
        }

        virtual scalar c(const scalar rho) const
        {
            return std::sqrt(g_*max(rho, scalar(0))/rhoW_);
        }

        virtual bool isShallowWater() const
        {
            return true;
        }

        virtual scalar referenceDensity() const
        {
            return rhoW_;
        }

        //- Magnitude of gravity
        scalar g() const
        {
            return g_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace equationsOfState
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
