/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::dissipationModels::riemann

Description
    Shock capturing for bores and hydraulic jumps: the signal-velocity
    artificial viscosity of Monaghan (1997), modelled on Riemann solvers
    (signalVelocityPi.H), as a pair force along the line of centres: linear
    and angular momentum are kept, energy only removed (the rate is counted
    in the energy budget), and only approaching pairs feel it.  A wet-bed
    dam break (Stoker's problem) runs with it at any depth ratio where
    Monaghan's 1992 form at alpha 0.1 lets particles pass through each
    other at the bore.

    \verbatim
        dissipation
        {
            type    riemann;
            alpha   1;              // default 1
            beta    2;              // default 2 (strong shocks)
        }
    \endverbatim

SourceFiles
    riemann.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_riemannDissipation_H
#define vhSPH_riemannDissipation_H

#include "sphDissipation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dissipationModels
{

/*---------------------------------------------------------------------------*\
                          Class riemann Declaration
\*---------------------------------------------------------------------------*/

class riemann
:
    public sphDissipation
{
    // Private Data

        const scalar alpha_;
        const scalar beta_;


public:

    //- Runtime type information
    TypeName("riemann");


    // Constructors

        explicit riemann(const dictionary& dict);


    //- Destructor
    virtual ~riemann() = default;


    // Member Functions

        virtual scalar addAcceleration
        (
            const sphInteractions& interactions,
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const vectorField& U,
            vectorField& accel,
            const haloFill& fillHalo
        ) const
        {
            return interactions.artificialViscosity
            (
                cloud, neighbours, ghosts, pairViscosityCoeffs(), U, accel
            );
        }

        //- Evaluated in the loop of the internal forces
        virtual pairViscosity pairViscosityCoeffs() const
        {
            pairViscosity c;
            c.alpha = alpha_;
            c.beta = beta_;
            c.signalVelocity = true;
            return c;
        }

        virtual string description() const
        {
            return "riemann (signal velocity), alpha = " + Foam::name(alpha_)
                + ", beta = " + Foam::name(beta_);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dissipationModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
