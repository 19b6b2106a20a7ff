/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::equationOfStateFields

Description
    The particle loops of an equation of state, written once for every
    model: Model (the class derived from this one, declared final) gives
    pi, p and c of one density, and the loops call them directly, not
    through the virtual table

SourceFiles
    equationOfStateFields.H (the loops are templates, inline)

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_equationOfStateFields_H
#define vhSPH_equationOfStateFields_H

#include "equationOfState.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class equationOfStateFields Declaration
\*---------------------------------------------------------------------------*/

template<class Model>
class equationOfStateFields
:
    public equationOfState
{
    //- The model (final: its calls are not virtual)
    const Model& model() const
    {
        return static_cast<const Model&>(*this);
    }


public:

    // Member Functions

        //- p and c of every particle
        virtual void correct
        (
            const scalarField& rho,
            scalarField& p,
            scalarField& c
        ) const
        {
            const Model& eos = model();
            const label n = rho.size();
            p.setSize(n);
            c.setSize(n);
            #pragma omp parallel for schedule(static)
            for (label i = 0; i < n; ++i)
            {
                p[i] = eos.p(rho[i]);
                c[i] = eos.c(rho[i]);
            }
        }

        //- Sum of m pi(rho) over the first n particles, in their order
        virtual scalar internalEnergy
        (
            const UList<scalar>& mass,
            const UList<scalar>& rho,
            const label n
        ) const
        {
            const Model& eos = model();
            scalar sum = 0;
            for (label i = 0; i < n; ++i)
            {
                sum += mass[i]*eos.pi(rho[i]);
            }
            return sum;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
