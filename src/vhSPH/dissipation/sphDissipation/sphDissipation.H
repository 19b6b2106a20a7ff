/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphDissipation

Description
    Run-time selected dissipation, from the sub-dictionary \c dissipation:
    \verbatim
        dissipation
        {
            type    none;           // newtonian, artificialViscosity
        }
    \endverbatim

    - none                 the Hamiltonian system (energy conserved)
    - newtonian            viscous forces from the dissipative potential
                           (43)-(48) with kinematic viscosity nu
    - artificialViscosity  Monaghan's (1992) pair viscosity (alpha, beta),
                           for bores and shocks; not from the paper

    One virtual call per step; the pair loops are sphInteractions'.

SourceFiles
    sphDissipation.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphDissipation_H
#define vhSPH_sphDissipation_H

#include "sphInteractions.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sphDissipation Declaration
\*---------------------------------------------------------------------------*/

class sphDissipation
{
public:

    //- Runtime type information
    TypeName("sphDissipation");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sphDissipation,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        sphDissipation() = default;


    // Selectors

        //- Select from the sub-dictionary "dissipation" of dict (type none
        //- if the sub-dictionary is absent)
        static autoPtr<sphDissipation> New(const dictionary& dict);


    //- Destructor
    virtual ~sphDissipation() = default;


    // Member Functions

        //- Whether there is anything to do
        virtual bool active() const
        {
            return true;
        }

        //- Add the dissipative acceleration for velocities U to accel;
        //- return the rate of energy dissipation (>= 0)
        virtual scalar addAcceleration
        (
            const sphInteractions& interactions,
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const vectorField& U,
            vectorField& accel,
            const haloFill& fillHalo
        ) const = 0;

        //- The pair viscosity to evaluate with the internal forces, in
        //- their loop (none by default: then addAcceleration is called)
        virtual pairViscosity pairViscosityCoeffs() const
        {
            return pairViscosity();
        }

        //- Largest stable time step for the smallest smoothing length
        //- (explicit viscous limit); GREAT when there is none
        virtual scalar maxDeltaT(const scalar hMin) const
        {
            return GREAT;
        }

        //- One line describing the model, for the log
        virtual string description() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
