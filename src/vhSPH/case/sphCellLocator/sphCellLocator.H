/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphCellLocator

Description
    The cell of the background mesh that holds each particle (what the
    positions file records, and the check that every particle is inside
    the mesh): a tree of the cells built once, face-plane inside tests
    (exact for the convex cells of a background mesh and much cheaper than
    the tet decomposition), in parallel; a particle exactly on a face (to
    round-off) is given the cell on either side.

SourceFiles
    sphCellLocator.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphCellLocator_H
#define vhSPH_sphCellLocator_H

#include "polyMesh.H"
#include "indexedOctree.H"
#include "treeDataCell.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class sphCellLocator Declaration
\*---------------------------------------------------------------------------*/

class sphCellLocator
{
    // Private Data

        const polyMesh& mesh_;

        //- The tree of the cells (made at the first look-up)
        mutable autoPtr<indexedOctree<treeDataCell>> cellTree_;


    // Private Member Functions

        //- The cell of a point that lies on a face, to round-off (or -1)
        label findCellOnFace(const point& p) const;


public:

    // Constructors

        explicit sphCellLocator(const polyMesh& mesh)
        :
            mesh_(mesh),
            cellTree_()
        {}


    // Member Functions

        //- Cell of each point (-1 outside the mesh)
        labelList findCells(const vectorField& x) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
