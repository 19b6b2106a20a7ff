/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::dissipationModels::noDissipation

Description
    No dissipation: the Hamiltonian system of the paper (energy conserved up
    to time-stepping error).
    \verbatim
        dissipation { type none; }
    \endverbatim

SourceFiles
    noDissipation.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_noDissipationDissipation_H
#define vhSPH_noDissipationDissipation_H

#include "sphDissipation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dissipationModels
{

/*---------------------------------------------------------------------------*\
                          Class noDissipation Declaration
\*---------------------------------------------------------------------------*/

class noDissipation
:
    public sphDissipation
{


public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        explicit noDissipation(const dictionary& dict);


    //- Destructor
    virtual ~noDissipation() = default;


    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        virtual scalar addAcceleration
        (
            const sphInteractions&,
            const sphCloud&,
            const neighbourSearch&,
            const sphGhosts&,
            const vectorField&,
            vectorField&,
            const haloFill&
        ) const
        {
            return 0;
        }

        virtual string description() const
        {
            return "none";
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dissipationModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
