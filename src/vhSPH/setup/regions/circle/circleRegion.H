/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::circleRegion

Description
    A disc region of sphSetParticles (2-D), |x - centre| < radius:
    \verbatim
        column { type circle; centre (0 0 0); radius 0.5; depth 1; }
    \endverbatim

SourceFiles
    circleRegion.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_circleRegion_H
#define vhSPH_circleRegion_H

#include "sphRegion.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class circleRegion Declaration
\*---------------------------------------------------------------------------*/

class circleRegion
:
    public sphRegion
{
    // Private Data

        point centre_;
        scalar radius_;


public:

    //- Runtime type information
    TypeName("circle");


    // Constructors

        circleRegion
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const scalar rhoW
        );


    //- Destructor
    virtual ~circleRegion() = default;


    // Member Functions

        virtual bool contains(const point& p) const;

        virtual boundBox bounds() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
