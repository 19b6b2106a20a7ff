/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::equationOfState

Description
    Run-time selected equation of state of a barotropic fluid: the internal
    energy per unit mass pi(rho) (eq. 30), the pressure p = rho^2 dpi/drho
    (eq. 33) and the wave speed c = sqrt(dp/drho).

    \verbatim
        equationOfState
        {
            type        shallowWater;   // tait, idealGas
            ...                         // the model's coefficients
        }
    \endverbatim

    correct() works on whole fields (one virtual call per step).

SourceFiles
    equationOfState.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_equationOfState_H
#define vhSPH_equationOfState_H

#include "dictionary.H"
#include "scalarField.H"
#include "vector.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class equationOfState Declaration
\*---------------------------------------------------------------------------*/

class equationOfState
{
public:

    //- Runtime type information
    TypeName("equationOfState");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            equationOfState,
            dictionary,
            (const dictionary& dict, const vector& g),
            (dict, g)
        );


    // Constructors

        equationOfState() = default;


    // Selectors

        //- Select from the sub-dictionary equationOfState of dict (its
        //- entry type); g is the gravity of constant/g
        static autoPtr<equationOfState> New
        (
            const dictionary& dict,
            const vector& g
        );


    //- Destructor
    virtual ~equationOfState() = default;


    // Member Functions

        //- Internal energy per unit mass
        virtual scalar pi(const scalar rho) const = 0;

        //- Pressure p = rho^2 dpi/drho
        virtual scalar p(const scalar rho) const = 0;

        //- Wave speed sqrt(dp/drho)
        virtual scalar c(const scalar rho) const = 0;

        //- Whether the model is the shallow-water equations (density is
        //- depth times rhoW, gravity acts through the depth)
        virtual bool isShallowWater() const
        {
            return false;
        }

        //- Reference density (rhoW for shallow water)
        virtual scalar referenceDensity() const = 0;

        //- p and c of every particle (the particle loops of a model:
        //- equationOfStateFields)
        virtual void correct
        (
            const scalarField& rho,
            scalarField& p,
            scalarField& c
        ) const = 0;

        //- Sum of m pi(rho) over the first n particles, in their order
        virtual scalar internalEnergy
        (
            const UList<scalar>& mass,
            const UList<scalar>& rho,
            const label n
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
