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
    in the energy budget), and only approaching pairs feel it.  The pair
    loops are artificialViscosity's, with the signal-velocity Pi.  With
    equal masses, the wet-bed dam break (Stoker's problem, damBreakWet1D)
    runs with it at every h1/h0 from 0.01 to 0.9; Monaghan's 1992 form at
    alpha 0.1 gives errors 4.6 (depth) and 6.6 (velocity) times larger.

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

#include "artificialViscosity.H"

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
    public artificialViscosity
{
public:

    //- Runtime type information
    TypeName("riemann");


    // Constructors

        //- alpha 1 and beta 2 by default, the signal-velocity form
        explicit riemann(const dictionary& dict);


    //- Destructor
    virtual ~riemann() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dissipationModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
