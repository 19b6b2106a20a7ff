/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::planeBed

Description
    A uniform slope:
        b(x) = elevation + gradient . (x - origin)
    with the gradient's x and y components (1-D: x).
    \verbatim
        bed
        {
            type        plane;
            gradient    (0.02 0 0);     // db/dx, db/dy (required)
            elevation   0;              // b at the origin [0]
            origin      (0 0 0);        // [(0 0 0)]
        }
    \endverbatim

SourceFiles
    planeBed.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_planeBed_H
#define vhSPH_planeBed_H

#include "sphBed.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class planeBed Declaration
\*---------------------------------------------------------------------------*/

class planeBed
:
    public sphBed
{
    // Private Data

        //- b at the origin, the origin, the gradient (z component 0)
        scalar elevation_;
        point origin_;
        vector gradient_;


    // Private Member Functions

        inline scalar b(const point& p) const
        {
            return elevation_ + (gradient_ & (p - origin_));
        }


public:

    //- Runtime type information
    TypeName("plane");


    // Constructors

        planeBed
        (
            const dictionary& dict,
            const label dim,
            const boundBox& domain
        );


    //- Destructor
    virtual ~planeBed() = default;


    // Member Functions

        virtual void values
        (
            const UList<point>& x,
            const label n,
            UList<scalar>& b
        ) const;

        virtual void values
        (
            const UList<point>& x,
            const label n,
            UList<scalar>& b,
            UList<vector>& gradB
        ) const;

        virtual string description() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
