/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphBed

Description
    The bed elevation b(x, y) of shallow water, run-time selected from the
    sub-dictionary \c bed of constant/sphProperties (flat when absent):
    \verbatim
        bed { type flat; }                                  // b = 0 [default]
        bed { type plane; elevation 0; gradient (0.01 0 0); origin (0 0 0); }
        bed { type raster; file "constant/bed.asc"; }       // ESRI ASCII grid
        bed { type raster; file "constant/bed.xyz"; format xyz; } // x y b lines
        bed { type triSurface; file "bed.stl"; cellSize 0.01; } // constant/triSurface
    \endverbatim
    x and y are the plane of motion (1-D: x), z is up.  The bed enters the
    Hamiltonian as the potential energy of the water columns
        Pi_bed = sum_I m_I g b(x_I)
    (Rodriguez-Paz and Bonet 2005, Computers & Structures 83, who add the
    bed to the shallow-water scheme of Bonet and Rodriguez-Paz 2005 this
    way), so the force on particle I is its exact derivative
        F_I = -m_I g grad b(x_I)
    in the plane of motion, the forces stay the derivative of one energy,
    and the energy budget closes with Pi_bed in the potential energy.  g is
    the magnitude of constant/g, as in the equation of state (63).

    The gradient is that of the smooth interpolant of b itself (bedGrid),
    not Vacondio, Rogers and Stansby's (2012, IJNMF 69) SPH interpolation of
    the bed with its gradient correction: that one balances the SPH
    pressure gradient of the initial lattice, but the forces are then not
    the derivative of an energy.  Here a lake at rest is the minimum of the
    energy, reached from the lattice by relaxation, and a Hamiltonian
    system started there stays there.

    With sampling kernel (bedSampling) a particle sees instead the bed
    averaged over its kernel, as its depth is: balanced over any bed, the
    h-derivative of that potential in the force.

    The bed is evaluated once per particle per step, outside the pair loops:
    one virtual call per step, the loop inside the type.

SourceFiles
    sphBed.C
    sphBedNew.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphBed_H
#define vhSPH_sphBed_H

#include "dictionary.H"
#include "boundBox.H"
#include "scalarField.H"
#include "vectorField.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class bedGrid;

/*---------------------------------------------------------------------------*\
                           Class sphBed Declaration
\*---------------------------------------------------------------------------*/

class sphBed
{
protected:

    // Protected Data

        //- The bed dictionary (its name is the file and entry for messages)
        const dictionary dict_;

        //- Number of space dimensions
        const label dim_;


    // Protected Member Functions

        //- The file of entry key: relative to the case (FOAM_CASE) unless
        //- absolute, with <case>, <constant> and environment variables
        //- expanded; FatalIOError if it does not exist
        fileName caseFile(const word& key, const fileName& dir = "") const;


public:

    //- Runtime type information
    TypeName("sphBed");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sphBed,
            dictionary,
            (
                const dictionary& dict,
                const label dim,
                const boundBox& domain
            ),
            (dict, dim, domain)
        );


    // Constructors

        sphBed(const dictionary& dict, const label dim);


    // Selectors

        //- Select from the sub-dictionary bed of dict (flat if absent), for
        //- a domain (the background mesh's bounds: where a surface is
        //- sampled)
        static autoPtr<sphBed> New
        (
            const dictionary& dict,
            const label dim,
            const boundBox& domain
        );


    //- Destructor
    virtual ~sphBed() = default;


    // Member Functions

        //- b = 0 everywhere: nothing to evaluate
        virtual bool flat() const
        {
            return false;
        }

        //- b at the first n points (outside particle loops: setup, probes)
        virtual void values
        (
            const UList<point>& x,
            const label n,
            UList<scalar>& b
        ) const = 0;

        //- b and its gradient (in x and y) at the first n points, with the
        //- loop over them inside (threads)
        virtual void values
        (
            const UList<point>& x,
            const label n,
            UList<scalar>& b,
            UList<vector>& gradB
        ) const = 0;

        //- b at one point
        scalar value(const point& p) const;

        //- Where b is given; unbounded by default
        virtual boundBox coverage() const;

        //- FatalIOError unless the bed covers the domain in the directions
        //- of motion, naming the file and entry
        void checkCovers(const boundBox& domain) const;

        //- The grid of nodes the bed is interpolated from, if it is one
        //- (raster, triSurface), else nullptr
        virtual const bedGrid* nodeGrid() const
        {
            return nullptr;
        }

        //- The file the bed comes from (empty for an analytical bed)
        virtual fileName file() const
        {
            return fileName::null;
        }

        //- One line describing the bed, for the log
        virtual string description() const = 0;

        const dictionary& dict() const
        {
            return dict_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
