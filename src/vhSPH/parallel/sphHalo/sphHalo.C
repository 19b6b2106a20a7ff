/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphHalo.H"
#include "Pstream.H"
#include "PstreamBuffers.H"
#include "SubList.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Squared distance of a point to a box in the first dim directions
inline Foam::scalar boxDistanceSqr
(
    const Foam::point& p,
    const Foam::boundBox& b,
    const Foam::label dim
)
{
    Foam::scalar d2 = 0;
    for (Foam::direction k = 0; k < dim; ++k)
    {
        const Foam::scalar gap =
            Foam::max(b.min()[k] - p[k], p[k] - b.max()[k]);
        if (gap > 0)
        {
            d2 += gap*gap;
        }
    }
    return d2;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphHalo::sphHalo()
:
    sendMap_(Pstream::nProcs()),
    recvCounts_(Pstream::nProcs(), Zero),
    recvStart_(Pstream::nProcs(), Zero),
    nSent_(0),
    bytesSent_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphHalo::build
(
    const UList<point>& x,
    const scalarField& radius,
    const UList<imageTransform>& images,
    const UList<point>& ghostPosition,
    const labelUList& ghostParent,
    const label dim
)
{
    // The boxes of runs of consecutive particles (the storage order is
    // along a Morton curve): a rank whose particles lie in two places asks
    // only for what is near them
    const label n = x.size();
    const label nBoxes = min(n, label(16));
    List<boundBox> boxes(nBoxes);
    scalarList reach(nBoxes, Zero);
    for (label b = 0; b < nBoxes; ++b)
    {
        for (label i = (n*b)/nBoxes; i < (n*(b + 1))/nBoxes; ++i)
        {
            boxes[b].add(x[i]);
            reach[b] = max(reach[b], radius[i]);
        }
    }
    build(x, radius, images, ghostPosition, ghostParent, dim, boxes, reach);
}


void Foam::sphHalo::build
(
    const UList<point>& x,
    const scalarField& radius,
    const UList<imageTransform>& images,
    const UList<point>& ghostPosition,
    const labelUList& ghostParent,
    const label dim,
    const boundBox& targetBox,
    const scalar targetRadius
)
{
    build
    (
        x, radius, images, ghostPosition, ghostParent, dim,
        List<boundBox>(1, targetBox), scalarList(1, targetRadius)
    );
}


void Foam::sphHalo::build
(
    const UList<point>& x,
    const scalarField& radius,
    const UList<imageTransform>& images,
    const UList<point>& ghostPosition,
    const labelUList& ghostParent,
    const label dim,
    const UList<boundBox>& targetBoxes,
    const scalarList& targetRadii
)
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    const label n = x.size();

    // A mirror ghost of a circle is not an isometric image: a margin
    const scalar safety = returnReduce(ghostPosition.size(), sumOp<label>()) ? 1.05 : 1.0;

    // The boxes every rank asks for, their reach, and their union
    List<List<boundBox>> boxes(nProcs);
    List<scalarList> radii(nProcs);
    boxes[me] = targetBoxes;
    radii[me] = targetRadii;
    Pstream::gatherList(boxes);
    Pstream::scatterList(boxes);
    Pstream::gatherList(radii);
    Pstream::scatterList(radii);
    List<boundBox> all(nProcs);
    scalarList allRadius(nProcs, Zero);
    forAll(boxes, r)
    {
        forAll(boxes[r], b)
        {
            if (boxes[r][b].valid())
            {
                all[r].add(boxes[r][b]);
                allRadius[r] = max(allRadius[r], radii[r][b]);
            }
        }
    }

    // Ghosts by parent
    labelList ghostStart(n + 1, Zero);
    for (const label p : ghostParent) ++ghostStart[p + 1];
    for (label i = 0; i < n; ++i) ghostStart[i + 1] += ghostStart[i];
    labelList ghostOf(ghostParent.size());
    {
        labelList fillAt(SubList<label>(ghostStart, n));
        forAll(ghostParent, g) ghostOf[fillAt[ghostParent[g]]++] = g;
    }

    // Whether a point, through some image, lies within reach of rank r's
    // boxes: first the union, then each box
    auto near = [&](const point& p, const label r, const scalar Ri) -> bool
    {
        const scalar R = safety*max(allRadius[r], Ri);
        if (boxDistanceSqr(p, all[r], dim) >= R*R)
        {
            return false;
        }
        forAll(boxes[r], b)
        {
            if (!boxes[r][b].valid()) continue;
            const scalar Rb = safety*max(radii[r][b], Ri);
            if (boxDistanceSqr(p, boxes[r][b], dim) < Rb*Rb)
            {
                return true;
            }
        }
        return false;
    };

    // The ranks this rank's particles (and ghosts) can reach at all, through
    // some image: O(neighbouring ranks) per particle, not O(ranks)
    boundBox mine;
    for (const point& p : x) mine.add(p);
    for (const point& p : ghostPosition) mine.add(p);
    const scalar myReach = n ? max(radius) : 0;
    DynamicList<label> candidates;
    for (label r = 0; r < nProcs && mine.valid(); ++r)
    {
        if (r == me || !all[r].valid())
        {
            continue;
        }
        const scalar R = safety*max(allRadius[r], myReach);
        for (const imageTransform& T : images)
        {
            boundBox image;
            for (label k = 0; k < 8; ++k)
            {
                image.add
                (
                    T.apply
                    (
                        point
                        (
                            (k & 1) ? mine.max().x() : mine.min().x(),
                            (k & 2) ? mine.max().y() : mine.min().y(),
                            (k & 4) ? mine.max().z() : mine.min().z()
                        )
                    )
                );
            }
            scalar d2 = 0;
            for (direction c = 0; c < dim; ++c)
            {
                const scalar gap =
                    max(image.min()[c] - all[r].max()[c], all[r].min()[c] - image.max()[c]);
                if (gap > 0) d2 += gap*gap;
            }
            if (d2 < R*R)
            {
                candidates.append(r);
                break;
            }
        }
    }

    List<DynamicList<label>> send(nProcs);
    for (const label r : candidates)
    {
        for (label i = 0; i < n; ++i)
        {
            bool found = false;
            for (label t = 0; t < images.size() && !found; ++t)
            {
                found = near(images[t].apply(x[i]), r, radius[i]);
                for (label k = ghostStart[i]; k < ghostStart[i + 1] && !found; ++k)
                {
                    found =
                        near(images[t].apply(ghostPosition[ghostOf[k]]), r, radius[i]);
                }
            }
            if (found)
            {
                send[r].append(i);
            }
        }
    }
    forAll(send, r)
    {
        sendMap_[r].transfer(send[r]);
    }

    // How many each rank receives from each (messages only where there
    // is something to send)
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    forAll(sendMap_, r)
    {
        if (sendMap_[r].size())
        {
            UOPstream os(r, pBufs);
            os << sendMap_[r].size();
        }
    }
    labelList recvSizes;
    pBufs.finishedSends(recvSizes);
    recvCounts_ = Zero;
    forAll(recvCounts_, r)
    {
        if (recvSizes[r])
        {
            UIPstream is(r, pBufs);
            is >> recvCounts_[r];
        }
    }
    label start = 0;
    forAll(recvCounts_, r)
    {
        recvStart_[r] = start;
        start += recvCounts_[r];
    }
}


Foam::label Foam::sphHalo::size() const
{
    return sum(recvCounts_);
}


void Foam::sphHalo::exchange
(
    sphCloud& cloud,
    const unsigned flags,
    const bool append
)
{
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    scalar bytesPer = 0;
    cloud.forAllFields
    (
        [&](const sphCloud::fieldInfo& info, const auto& fld)
        {
            if (info.has(flags)) bytesPer += sizeof(fld[0]);
        }
    );
    forAll(sendMap_, r)
    {
        if (sendMap_[r].size())
        {
            UOPstream os(r, pBufs);
            cloud.pack(os, sendMap_[r], flags);
            nSent_ += sendMap_[r].size();
            bytesSent_ += bytesPer*sendMap_[r].size();
        }
    }
    labelList recvSizes;
    pBufs.finishedSends(recvSizes);

    if (append)
    {
        cloud.setHalo(size());
    }
    const label nLocal = cloud.nLocal();
    forAll(recvCounts_, r)
    {
        if (recvCounts_[r])
        {
            UIPstream is(r, pBufs);
            cloud.unpack(is, nLocal + recvStart_[r], flags);
        }
    }
}


// ************************************************************************* //
