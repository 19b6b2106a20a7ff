/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::boxRegion

Description
    A box region of sphSetParticles, min <= x < max in the directions of
    motion:
    \verbatim
        dam { type box; min (0 0 0); max (2 1 0); depth 1; }
    \endverbatim

SourceFiles
    boxRegion.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_boxRegion_H
#define vhSPH_boxRegion_H

#include "sphRegion.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class boxRegion Declaration
\*---------------------------------------------------------------------------*/

class boxRegion
:
    public sphRegion
{
    // Private Data

        boundBox box_;


public:

    //- Runtime type information
    TypeName("box");


    // Constructors

        boxRegion
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const scalar rhoW
        );


    //- Destructor
    virtual ~boxRegion() = default;


    // Member Functions

        virtual bool contains(const point& p) const;

        virtual boundBox bounds() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
