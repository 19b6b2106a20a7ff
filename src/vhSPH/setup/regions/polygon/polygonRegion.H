/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::polygonRegion

Description
    A closed polygon region of sphSetParticles (2-D, the x-y plane), by
    the crossing number of its edges (polygonWall::inside):
    \verbatim
        tank { type polygon; points ((0 0 0) (1 0 0) (0 1 0)); rho 1000; }
    \endverbatim

SourceFiles
    polygonRegion.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_polygonRegion_H
#define vhSPH_polygonRegion_H

#include "sphRegion.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class polygonRegion Declaration
\*---------------------------------------------------------------------------*/

class polygonRegion
:
    public sphRegion
{
    // Private Data

        pointField points_;


public:

    //- Runtime type information
    TypeName("polygon");


    // Constructors

        polygonRegion
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const scalar rhoW
        );


    //- Destructor
    virtual ~polygonRegion() = default;


    // Member Functions

        virtual bool contains(const point& p) const;

        virtual boundBox bounds() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
