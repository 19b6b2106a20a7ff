/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::rasterBed

Description
    The bed from a regular grid in a file, interpolated by the bicubic
    Catmull-Rom spline of bedGrid (C1: a continuous bed force):
      - esriAscii: the ESRI ASCII grid (.asc) that DEMs are exchanged in, a
        header of ncols, nrows, xllcorner or xllcenter, yllcorner or
        yllcenter, cellsize (or dx and dy) and an optional NODATA_value,
        then nrows rows of ncols values, the northernmost first.  The grid
        covers its cells (to half a cell beyond the outer nodes).
      - xyz: lines "x y b" (blanks or commas; # comments), the nodes of a
        regular grid in any order (as the Okushiri benchmark's bathymetry).
        It covers the nodes.
    \verbatim
        bed
        {
            type    raster;
            file    "constant/bed.asc";  // relative to the case; .gz read too
            format  esriAscii;           // [from the extension: .asc esriAscii,
                                         //  .xyz .txt .dat .csv xyz]
            scale   1;                   // b = scale value + offset [1]
            offset  0;                   // [0]
            smoothing 0;                 // sigma of a Gaussian filter of the
                                         // nodes, a length [0: none]
        }
    \endverbatim
    smoothing filters the nodes (bedGrid::smoothed) before they are
    interpolated: a bed step or slope break sharper than the kernel (2h)
    cannot be balanced by the SPH pressure of a lake at rest, one smoothed
    over about h can (README, lakeAtRest).  The bed the model sees, its
    force, its potential energy and the eta written are those of the
    smoothed bed.

    Every rank reads the file.  A missing value (NODATA), a header entry
    missing, unknown or out of range, a value that is not a number, a count
    that does not match the header, a point off the grid, twice or missing,
    and a grid that does not cover the domain are fatal, naming the file and
    the entry (or line).

SourceFiles
    rasterBed.C
    rasterBedIO.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_rasterBed_H
#define vhSPH_rasterBed_H

#include "sphBed.H"
#include "bedGrid.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class rasterBed Declaration
\*---------------------------------------------------------------------------*/

class rasterBed
:
    public sphBed
{
    // Private Data

        //- The file and its format
        fileName file_;
        word format_;

        //- The interpolant
        bedGrid grid_;


    // Private Member Functions (rasterBedIO.C)

        //- An ESRI ASCII grid
        bedGrid readEsriAscii(const scalar scale, const scalar offset) const;

        //- An x y b point list on a regular grid
        bedGrid readPointList(const scalar scale, const scalar offset) const;

        //- FatalIOError about the file, at a line (or none, 0), naming an
        //- entry: the message, then exit
        [[noreturn]] void badFile
        (
            const label line,
            const std::string& entry,
            const std::string& what
        ) const;


public:

    //- Runtime type information
    TypeName("raster");


    // Constructors

        rasterBed
        (
            const dictionary& dict,
            const label dim,
            const boundBox& domain
        );


    //- Destructor
    virtual ~rasterBed() = default;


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

        const bedGrid& grid() const
        {
            return grid_;
        }

        virtual const bedGrid* nodeGrid() const
        {
            return &grid_;
        }

        virtual string description() const;

        //- The same with the values named valueName (a friction raster)
        string describe(const word& valueName) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
