/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphHalo.H"
#include "Pstream.H"
#include "PstreamBuffers.H"
#include "SubList.H"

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
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    const label n = x.size();

    // A mirror ghost of a circle is not an isometric image: a margin
    const scalar safety = ghostPosition.size() ? 1.05 : 1.0;

    // The boxes of every rank's particles (and their ghosts), and their
    // largest list radius
    List<boundBox> boxes(nProcs);
    scalarList radii(nProcs, Zero);
    {
        boundBox bb;
        for (const point& p : x) bb.add(p);
        boxes[me] = bb;
        radii[me] = n ? max(radius) : 0;
    }
    Pstream::gatherList(boxes);
    Pstream::scatterList(boxes);
    Pstream::gatherList(radii);
    Pstream::scatterList(radii);

    // The ranks (and images) that this rank's box can reach at all
    DynamicList<label> candidates;
    if (n)
    {
        for (label r = 0; r < nProcs; ++r)
        {
            if (r == me || !boxes[r].valid())
            {
                continue;
            }
            candidates.append(r);
        }
    }

    forAll(sendMap_, r)
    {
        sendMap_[r].clear();
    }
    labelList ghostStart(n + 1, Zero);
    for (const label p : ghostParent) ++ghostStart[p + 1];
    for (label i = 0; i < n; ++i) ghostStart[i + 1] += ghostStart[i];
    labelList ghostOf(ghostParent.size());
    {
        labelList fillAt(SubList<label>(ghostStart, n));
        forAll(ghostParent, g) ghostOf[fillAt[ghostParent[g]]++] = g;
    }

    List<DynamicList<label>> send(nProcs);
    for (const label r : candidates)
    {
        const boundBox& B = boxes[r];
        for (label i = 0; i < n; ++i)
        {
            const scalar reach = safety*max(radii[r], radius[i]);
            const scalar reach2 = reach*reach;
            bool near = false;
            for (label t = 0; t < images.size() && !near; ++t)
            {
                near = boxDistanceSqr(images[t].apply(x[i]), B, dim) < reach2;
                for (label k = ghostStart[i]; k < ghostStart[i + 1] && !near; ++k)
                {
                    near =
                        boxDistanceSqr
                        (
                            images[t].apply(ghostPosition[ghostOf[k]]), B, dim
                        ) < reach2;
                }
            }
            if (near)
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
