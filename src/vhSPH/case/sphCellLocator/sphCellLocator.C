/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphCellLocator.H"
#include "Random.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::labelList Foam::sphCellLocator::findCells(const vectorField& x) const
{
    const label n = x.size();
    labelList cells(n, -1);
    const boundBox& bb = mesh_.bounds();

    // A tree of the cells once, then the look-ups in parallel; face planes
    // are exact for the convex cells of a background mesh and much cheaper
    // than the tet decomposition
    if (!cellTree_.valid())
    {
        treeBoundBox overallBb(mesh_.points());
        Random rndGen(261782);
        overallBb = overallBb.extend(rndGen, 1e-4);
        overallBb.min() -= point::uniform(ROOTVSMALL);
        overallBb.max() += point::uniform(ROOTVSMALL);
        cellTree_.reset
        (
            new indexedOctree<treeDataCell>
            (
                treeDataCell(false, mesh_, polyMesh::FACE_PLANES),
                overallBb, 8, 10, 5.0
            )
        );
    }
    const indexedOctree<treeDataCell>& tree = *cellTree_;
    // the demand-driven addressing of findCellOnFace, made before the threads
    mesh_.cells();
    mesh_.cellCells();
    mesh_.cellCentres();
    mesh_.faceAreas();
    mesh_.faceCentres();

    #pragma omp parallel for schedule(dynamic, 1024)
    for (label i = 0; i < n; ++i)
    {
        if (bb.contains(x[i]))
        {
            cells[i] = tree.findInside(x[i]);
            if (cells[i] < 0)
            {
                cells[i] = findCellOnFace(x[i]);
            }
        }
    }
    return cells;
}


Foam::label Foam::sphCellLocator::findCellOnFace(const point& p) const
{
    // A point on a face (to round-off) is inside neither of the cells the
    // face-plane test asks about: take the cell with the nearest centre or
    // one of its neighbours if p is inside it to a tolerance
    const scalar tolerance = 1e-9*mag(mesh_.bounds().span());
    const pointIndexHit nearest = cellTree_->findNearest(p, GREAT);
    if (!nearest.hit())
    {
        return -1;
    }
    auto insideTo = [&](const label celli)
    {
        for (const label facei : mesh_.cells()[celli])
        {
            vector normal = mesh_.faceAreas()[facei];
            normal /= mag(normal) + VSMALL;
            if (mesh_.faceOwner()[facei] != celli)
            {
                normal = -normal;
            }
            if (((p - mesh_.faceCentres()[facei]) & normal) > tolerance)
            {
                return false;
            }
        }
        return true;
    };
    const label celli = nearest.index();
    if (insideTo(celli))
    {
        return celli;
    }
    for (const label cellj : mesh_.cellCells()[celli])
    {
        if (insideTo(cellj))
        {
            return cellj;
        }
    }
    return -1;
}


// ************************************************************************* //
