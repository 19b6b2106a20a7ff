/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::frictionModels::noFriction

Description
    No bed friction (the default): the step is the Hamiltonian one, with
    nothing added, not even a loop.
    \verbatim
        friction { type none; }
    \endverbatim

SourceFiles
    noFriction.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_noFriction_H
#define vhSPH_noFriction_H

#include "sphFriction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionModels
{

/*---------------------------------------------------------------------------*\
                          Class noFriction Declaration
\*---------------------------------------------------------------------------*/

class noFriction
:
    public sphFriction
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noFriction
        (
            const dictionary& dict,
            const label dim,
            const boundBox& domain
        );


    //- Destructor
    virtual ~noFriction() = default;


    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        virtual scalar decay
        (
            sphCloud& cloud,
            const scalar tau,
            const scalar g,
            const scalar rhoW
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

} // End namespace frictionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
