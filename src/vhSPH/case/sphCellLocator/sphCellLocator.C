/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphCellLocator.H"
#include "Random.H"
#include "PstreamBuffers.H"
#include "UIndirectList.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::indexedOctree<Foam::treeDataCell>&
Foam::sphCellLocator::tree() const
{
    // A tree of the cells once; face planes are exact for the convex cells
    // of a background mesh and much cheaper than the tet decomposition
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
    return *cellTree_;
}


Foam::labelList Foam::sphCellLocator::findCells(const vectorField& x) const
{
    const label n = x.size();
    labelList cells(n, -1);
    const boundBox& bb = mesh_.bounds();

    const indexedOctree<treeDataCell>& tree = this->tree();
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


Foam::label Foam::sphCellLocator::holds(const point& p) const
{
    if (!localBox_.valid())
    {
        localBox_ = boundBox(mesh_.points(), false);
        localBox_.inflate(1e-9);
    }
    if (!localBox_.contains(p))
    {
        return 0;
    }
    if (tree().findInside(p) >= 0)
    {
        return 2;
    }
    return findCellOnFace(p) >= 0 ? 1 : 0;
}


Foam::labelList Foam::sphCellLocator::findProcessors(const vectorField& x) const
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    const label n = x.size();

    if (processorBoxes_.empty())
    {
        processorBoxes_.setSize(nProcs);
        processorBoxes_[me] = boundBox(mesh_.points(), false);
        Pstream::gatherList(processorBoxes_);
        Pstream::scatterList(processorBoxes_);
    }
    const scalar tolerance = 1e-9*mag(mesh_.bounds().span());

    // This processor's answer for each point, and the questions to others
    labelList best(n, -1);
    labelList bestCode(n, Zero);
    List<DynamicList<label>> asked(nProcs);
    forAll(x, i)
    {
        const label code = holds(x[i]);
        if (code)
        {
            best[i] = me;
            bestCode[i] = code;
        }
        if (code == 2)
        {
            continue;           // inside one of this part's cells
        }
        for (label r = 0; r < nProcs; ++r)
        {
            if (r != me)
            {
                boundBox b(processorBoxes_[r]);
                b.inflate(tolerance/max(mag(b.span()), VSMALL));
                if (b.valid() && b.contains(x[i]))
                {
                    asked[r].append(i);
                }
            }
        }
    }

    // The questions, and the answers
    PstreamBuffers queries(Pstream::commsTypes::nonBlocking);
    forAll(asked, r)
    {
        if (asked[r].size())
        {
            UOPstream os(r, queries);
            os << pointField(UIndirectList<point>(x, asked[r]));
        }
    }
    labelList recvSizes;
    queries.finishedSends(recvSizes);
    PstreamBuffers answers(Pstream::commsTypes::nonBlocking);
    for (label r = 0; r < nProcs; ++r)
    {
        if (recvSizes[r])
        {
            UIPstream is(r, queries);
            const pointField p(is);
            labelList codes(p.size());
            forAll(p, k)
            {
                codes[k] = holds(p[k]);
            }
            UOPstream os(r, answers);
            os << codes;
        }
    }
    answers.finishedSends(recvSizes);
    for (label r = 0; r < nProcs; ++r)
    {
        if (recvSizes[r])
        {
            UIPstream is(r, answers);
            const labelList codes(is);
            forAll(codes, k)
            {
                const label i = asked[r][k];
                if
                (
                    codes[k] > bestCode[i]
                 || (codes[k] && codes[k] == bestCode[i] && r < best[i])
                )
                {
                    best[i] = r;
                    bestCode[i] = codes[k];
                }
            }
        }
    }
    return best;
}
