/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::frictionCoefficient

Description
    The coefficient of a bed friction law (Manning's n, Chezy's C): one
    number, or a field on a regular grid read as the bed's raster is
    (rasterBed: an ESRI ASCII grid or an x y value list, interpolated by
    the bicubic Catmull-Rom spline of bedGrid):
    \verbatim
        n   0.025;                                  // uniform
        n   { type raster; file "constant/manning.asc"; }   // a field
        n   { type raster; file "constant/n.xyz"; scale 1; offset 0; }
    \endverbatim
    The raster's entries are those of the bed's (file, format, scale,
    offset).  Every node must be >= the least value allowed (n >= 0,
    C > 0); between nodes the spline is held within the nodes' range, as
    the spline overshoots at a jump (see bedGrid).  The raster must cover
    the domain.  Bad values and a grid that does not cover the domain are
    fatal, naming the file and the entry.

SourceFiles
    frictionCoefficient.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_frictionCoefficient_H
#define vhSPH_frictionCoefficient_H

#include "rasterBed.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class frictionCoefficient Declaration
\*---------------------------------------------------------------------------*/

class frictionCoefficient
{
    // Private Data

        //- The entry's name (n, C)
        word name_;

        //- The uniform value (when there is no raster)
        scalar uniform_;

        //- The raster, and the range of its nodes
        autoPtr<rasterBed> raster_;
        scalar minNode_;
        scalar maxNode_;


public:

    // Constructors

        //- Entry key of dict (a number or a raster sub-dictionary), for a
        //- domain; values below lowest (or equal to it when strict) fatal
        frictionCoefficient
        (
            const dictionary& dict,
            const word& key,
            const label dim,
            const boundBox& domain,
            const scalar lowest,
            const bool strict
        );


    // Member Functions

        //- A raster
        bool field() const
        {
            return raster_.valid();
        }

        //- The coefficient at the first n points, within the nodes' range
        void values(const UList<point>& x, const label n, UList<scalar>& c) const;

        //- The smallest and largest value
        scalar minValue() const
        {
            return field() ? minNode_ : uniform_;
        }

        scalar maxValue() const
        {
            return field() ? maxNode_ : uniform_;
        }

        //- One line for the log: the value or the raster
        string description() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
