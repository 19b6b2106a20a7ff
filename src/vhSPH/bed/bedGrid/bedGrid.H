/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::bedGrid

Description
    Bed elevation b(x, y) on a regular grid of nodes
        (x0 + i dx, y0 + j dy),  i < nx, j < ny,
    interpolated by the bicubic Catmull-Rom spline (Keys' cubic convolution
    with a = -1/2; Keys 1981, IEEE Trans. ASSP 29):
        b(x, y) = sum_{a,c = -1..2} w_a(s) w_c(t) b_{i+a, j+c}
        w_-1 = (-t^3 + 2t^2 - t)/2,   w_0 = (3t^3 - 5t^2 + 2)/2,
        w_1  = (-3t^3 + 4t^2 + t)/2,  w_2 = (t^3 - t^2)/2,
    with s, t the position within the cell.  It passes through the nodes,
    is C1 (the gradient, and so the bed force, is continuous), reproduces
    polynomials of degree 2 (error O(dx^3) in b, O(dx^2) in its gradient),
    and the gradient is the exact derivative of the same interpolant, so
    the bed force stays the derivative of the bed's potential energy.
    Nodes beyond the edges take Keys' boundary values
    b_-1 = 3 b_0 - 3 b_1 + b_2 (exact for quadratics); a grid of two nodes
    in a direction is linear there, of one node constant.

    Not monotone: at a sharp step in the nodes the interpolant under- and
    overshoots by up to 7.4% of the step within one cell either side.

SourceFiles
    bedGrid.C
    bedGridI.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_bedGrid_H
#define vhSPH_bedGrid_H

#include "scalarField.H"
#include "vector.H"
#include "boundBox.H"
#include "string.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class bedGrid Declaration
\*---------------------------------------------------------------------------*/

class bedGrid
{
    // Private Data

        //- Position of node (0, 0) and the spacings
        scalar x0_, y0_, dx_, dy_;

        //- Number of nodes in x and y (each at least 2; a single row or
        //- column is doubled)
        label nx_, ny_;

        //- The nodes with one boundary node on every side, row after row:
        //- node (i, j) at (i + 1) + (j + 1)(nx + 2)
        scalarField padded_;

        //- Where the data holds (the cells of a raster, the nodes of a
        //- point list): b is defined beyond the nodes only within it
        boundBox coverage_;

        //- The standard deviation of the Gaussian its nodes were smoothed
        //- by (smoothed()); 0: as given
        scalar smoothing_;


    // Private Member Functions

        //- Cell index and position in it along one direction
        inline static void locate
        (
            const scalar x,
            const scalar x0,
            const scalar d,
            const label n,
            label& i,
            scalar& t
        );


        //- Catmull-Rom weights at t and their derivatives in t
        inline static void weights(const scalar t, scalar w[4], scalar dw[4]);


public:

    // Constructors

        //- Empty (b = 0 nowhere)
        bedGrid();

        //- From the nodes' values, node (i, j) at i + j nx; a grid of one
        //- node in a direction is constant along it (its spacing unused)
        bedGrid
        (
            const scalar x0,
            const scalar y0,
            const scalar dx,
            const scalar dy,
            const label nx,
            const label ny,
            const scalarField& values,
            const boundBox& coverage
        );


        //- The layout of another grid (its nodes, spacings, coverage)
        //- with other node values, nx() ny() of them, node (i, j) at
        //- i + j nx()
        bedGrid(const bedGrid& layout, const scalarField& values);


    // Member Functions

        //- The nodes' positions, node (i, j) at i + j nx(), z = 0 (a
        //- doubled row or column at its one position)
        pointField nodes() const;

        //- b at p (its x and y)
        inline scalar value(const point& p) const;

        //- b at p and its gradient (db/dx, db/dy, 0)
        inline scalar value(const point& p, vector& gradient) const;

        //- Where b is given (x and y; z unbounded)
        const boundBox& coverage() const
        {
            return coverage_;
        }

        label nx() const { return nx_; }
        label ny() const { return ny_; }
        scalar dx() const { return dx_; }
        scalar dy() const { return dy_; }

        //- The grid with its nodes smoothed by a Gaussian of standard
        //- deviation sigma (a length):
        //-     b~_i = sum_k w_k b_{i+k} / sum_k w_k,  w_k = exp(-(k d)^2/(2 sigma^2)),
        //- |k| <= 4 sigma/d, separable (along x, then y), the edge node
        //- repeated beyond the edges.  A direction of one node, or sigma
        //- below a hundredth of its spacing, is left as it is
        bedGrid smoothed(const scalar sigma) const;

        //- "nx x ny nodes, spacing dx x dy, b in [lo, hi], bicubic
        //- Catmull-Rom" (a direction of one node: "spacing dx along x"),
        //- with the smoothing when there is one, the values named
        //- valueName: for the beds' and the friction rasters' descriptions
        string description(const word& valueName = "b") const;

        //- The smallest and largest node value
        scalar minValue() const;
        scalar maxValue() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "bedGridI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
