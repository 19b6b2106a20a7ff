/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::dissipationModels::newtonian

Description
    A Newtonian fluid by the paper's dissipative potential (43)-(48):
        pi_dis = sum_I m_I nu d'_I : d'_I,   d' = d - tr(d) I/dim,
        T_vis_I = d pi_dis/d v_I,
    with the velocity gradient (47) from linearly consistent (corrected)
    kernel gradients, so that rigid rotation dissipates nothing and
    angular momentum is kept.  The dissipation rate is 2 pi_dis >= 0.

    \verbatim
        dissipation
        {
            type    newtonian;
            nu      1e-3;           // kinematic viscosity [m^2/s]
        }
    \endverbatim

SourceFiles
    newtonian.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_newtonianDissipation_H
#define vhSPH_newtonianDissipation_H

#include "sphDissipation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dissipationModels
{

/*---------------------------------------------------------------------------*\
                          Class newtonian Declaration
\*---------------------------------------------------------------------------*/

class newtonian
:
    public sphDissipation
{
    // Private Data

        //- Kinematic viscosity
        const scalar nu_;


public:

    //- Runtime type information
    TypeName("newtonian");


    // Constructors

        explicit newtonian(const dictionary& dict);


    //- Destructor
    virtual ~newtonian() = default;


    // Member Functions

        scalar nu() const
        {
            return nu_;
        }

        //- The explicit viscous limit dt <= h^2/(8 nu)
        virtual scalar maxDeltaT(const scalar hMin) const
        {
            return 0.125*hMin*hMin/nu_;
        }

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
            return interactions.newtonianViscosity
            (
                cloud, neighbours, ghosts, nu_, U, accel, fillHalo
            );
        }

        virtual string description() const
        {
            return "newtonian, nu = " + Foam::name(nu_);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dissipationModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
