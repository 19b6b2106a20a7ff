/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::triSurfaceBed

Description
    The bed from a triangulated surface in constant/triSurface/, read with
    OpenFOAM's triSurface readers (STL, OBJ, VTK and the others
    snappyHexMesh reads), z up.  At start it is sampled once onto a regular
    grid over the domain (the background mesh's bounds) of spacing at most
    cellSize: each node takes the highest point of the surface above it.
    b and its gradient are then the grid's bicubic Catmull-Rom interpolant
    (bedGrid), C1 whatever the triangles.
    \verbatim
        bed
        {
            type        triSurface;
            file        "bed.stl";      // in constant/triSurface (or a path)
            cellSize    0.01;           // sampling spacing (well below h)
            smoothing   0;              // sigma of a Gaussian filter of the
                                        // nodes, a length [0: none]
        }
    \endverbatim
    smoothing filters the sampled nodes as for a raster bed (rasterBed).
    A node of the domain that no triangle lies over is fatal.

SourceFiles
    triSurfaceBed.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_triSurfaceBed_H
#define vhSPH_triSurfaceBed_H

#include "sphBed.H"
#include "bedGrid.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class triSurfaceBed Declaration
\*---------------------------------------------------------------------------*/

class triSurfaceBed
:
    public sphBed
{
    // Private Data

        //- The surface file
        fileName file_;

        //- Number of triangles read
        label nTriangles_;

        //- The sampled grid
        bedGrid grid_;


    // Private Member Functions

        //- Sample the surface onto the grid over the domain
        bedGrid sample(const boundBox& domain, const scalar cellSize);


public:

    //- Runtime type information
    TypeName("triSurface");


    // Constructors

        triSurfaceBed
        (
            const dictionary& dict,
            const label dim,
            const boundBox& domain
        );


    //- Destructor
    virtual ~triSurfaceBed() = default;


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

        virtual boundBox coverage() const
        {
            return grid_.coverage();
        }

        virtual fileName file() const
        {
            return file_;
        }

        virtual const bedGrid* nodeGrid() const
        {
            return &grid_;
        }

        virtual string description() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
