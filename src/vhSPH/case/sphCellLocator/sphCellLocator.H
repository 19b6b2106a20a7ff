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
    round-off) is given the cell on either side.  In parallel each processor
    has its part of the mesh, and findProcessors() says whose part holds a
    point (for the writes: a processor directory holds the particles in its
    cells, as decomposePar and reconstructPar expect).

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

        //- The box of this processor's part of the mesh, and in parallel
        //- that of every processor's
        mutable boundBox localBox_;
        mutable List<boundBox> processorBoxes_;


    // Private Member Functions

        //- The tree, made if it is not
        const indexedOctree<treeDataCell>& tree() const;

        //- The cell of a point that lies on a face, to round-off (or -1)
        label findCellOnFace(const point& p) const;

        //- How well this processor's part holds p: 2 inside a cell, 1 on
        //- a face (to round-off), 0 not
        label holds(const point& p) const;


public:

    // Constructors

        explicit sphCellLocator(const polyMesh& mesh)
        :
            mesh_(mesh),
            cellTree_(),
            localBox_(),
            processorBoxes_()
        {}


    // Member Functions

        //- Cell of each point (-1 outside the mesh, or in parallel outside
        //- this processor's part)
        labelList findCells(const vectorField& x) const;

        //- In a parallel run, the processor whose part of the mesh holds
        //- each point, asked of the processors whose part's box holds it;
        //- a point on a face between processors goes to the lowest (-1:
        //- none holds it) (collective)
        labelList findProcessors(const vectorField& x) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
