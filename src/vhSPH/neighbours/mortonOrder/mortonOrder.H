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

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Point index at each place along the curve (order.size() == x.size())
void mortonOrder
(
    const vectorField& x,
    const labelUList& ids,
    const label dim,
    labelList& order
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
