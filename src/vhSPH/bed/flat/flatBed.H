/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::flatBed

Description
    A flat bed, b = 0: the paper's shallow water (the default).
    \verbatim
        bed { type flat; }
    \endverbatim

SourceFiles
    flatBed.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_flatBed_H
#define vhSPH_flatBed_H

#include "sphBed.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class flatBed Declaration
\*---------------------------------------------------------------------------*/

class flatBed
:
    public sphBed
{
public:

    //- Runtime type information
    TypeName("flat");


    // Constructors

        flatBed
        (
            const dictionary& dict,
            const label dim,
            const boundBox& domain
        );


    //- Destructor
    virtual ~flatBed() = default;


    // Member Functions

        virtual bool flat() const
        {
            return true;
        }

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

        virtual string description() const
        {
            return "flat (b = 0)";
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
