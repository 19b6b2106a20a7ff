/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::dissipationModels::artificialViscosity

Description
    Monaghan's (1992) artificial viscosity, for bores and shocks (not from
    the paper: it is not derived from a dissipative potential, but it is a
    pair force along the line of centres, so it keeps linear and angular
    momentum, and it only removes energy):
        Pi_IJ = (-alpha cBar mu_IJ + beta mu_IJ^2)/rhoBar  when v_IJ.x_IJ < 0,
        mu_IJ = hBar v_IJ.x_IJ/(r^2 + 0.01 hBar^2),
        a_I  -= sum_J m_J Pi_IJ grad W_IJ (mean of the two kernels).

    \verbatim
        dissipation
        {
            type    artificialViscosity;
            alpha   0.1;
            beta    0;              // default 0
        }
    \endverbatim

SourceFiles
    artificialViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_artificialViscosityDissipation_H
#define vhSPH_artificialViscosityDissipation_H

#include "sphDissipation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dissipationModels
{

/*---------------------------------------------------------------------------*\
                          Class artificialViscosity Declaration
\*---------------------------------------------------------------------------*/

class artificialViscosity
:
    public sphDissipation
{
protected:

    // Protected Data

        const scalar alpha_;
        const scalar beta_;

        //- Monaghan's (1997) signal-velocity form (riemann) instead of
        //- his 1992 form
        const bool signalVelocity_;


    // Protected Constructors

        //- From the coefficients of dict with these defaults (alpha
        //- required when alphaDefault < 0), for the derived forms
        artificialViscosity
        (
            const dictionary& dict,
            const scalar alphaDefault,
            const scalar betaDefault,
            const bool signalVelocity
        );


public:

    //- Runtime type information
    TypeName("artificialViscosity");


    // Constructors

        explicit artificialViscosity(const dictionary& dict);


    //- Destructor
    virtual ~artificialViscosity() = default;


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
            c.signalVelocity = signalVelocity_;
            return c;
        }

        virtual string description() const
        {
            return word(type()) + ", alpha = " + Foam::name(alpha_)
                + ", beta = " + Foam::name(beta_);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dissipationModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
