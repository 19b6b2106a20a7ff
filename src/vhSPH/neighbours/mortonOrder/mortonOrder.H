/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Function
    Foam::mortonOrder

Description
    The order of points along a Morton (Z-order) curve: keys of 21 bits per
    direction of motion in the bounding box of the finite points (a point
    that is not finite goes to the box's lower corner), ties broken by id.
    A total order, so the result follows from the positions and ids alone,
    whatever the storage order or the number of threads.  It orders the
    neighbour tree and the particles in memory.

SourceFiles
    mortonOrder.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_mortonOrder_H
#define vhSPH_mortonOrder_H

#include "pointField.H"
#include "labelList.H"
#include "boundBox.H"
#include <cstdint>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The Morton key of a point in the box [lo, lo + span]: 21 bits per
//- direction of motion, interleaved (outside the box or not finite: clamped)
inline uint64_t mortonKey
(
    const point& x,
    const point& lo,
    const vector& span,
    const label dim
)
{
    uint64_t c[3] = {0, 0, 0};
    for (direction k = 0; k < dim; ++k)
    {
        scalar s = (x[k] - lo[k])/span[k];
        if (!(s >= 0)) s = 0;       // NaN too: the checks report it
        if (!(s <= 1)) s = 1;
        c[k] = uint64_t(s*2097151.0);
    }
    uint64_t key = 0;
    for (int b = 20; b >= 0; --b)
    {
        for (direction k = 0; k < dim; ++k)
        {
            key = (key << 1) | ((c[k] >> b) & 1);
        }
    }
    return key;
}


//- Point index at each place along the curve (order.size() == x.size()),
//- the keys in the box of the finite points, or in keyBox when it is
//- valid (then a point's key does not depend on the other points)
void mortonOrder
(
    const vectorField& x,
    const labelUList& ids,
    const label dim,
    labelList& order,
    const boundBox& keyBox = boundBox()
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
