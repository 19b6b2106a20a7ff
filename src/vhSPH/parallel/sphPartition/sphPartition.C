/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphPartition.H"
#include "Pstream.H"
#include "PstreamBuffers.H"
#include "PstreamReduceOps.H"
#include "boundBox.H"
#include <algorithm>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphPartition::sphPartition(const label dim)
:
    dim_(dim),
    cutDirection_(max(Pstream::nProcs() - 1, label(0)), Zero),
    cutValue_(max(Pstream::nProcs() - 1, label(0)), GREAT)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::sphPartition::cut
(
    List<std::pair<point, scalar>>& samples,
    const label begin,
    const label end,
    const label nRanks,
    label node
)
{
    if (nRanks <= 1)
    {
        return node;
    }
    const label nLower = nRanks/2;

    // Across the longest side of the samples' box
    boundBox bb;
    for (label k = begin; k < end; ++k)
    {
        bb.add(samples[k].first);
    }
    label dir = 0;
    if (bb.valid())
    {
        for (label d = 1; d < dim_; ++d)
        {
            if (bb.span()[d] > bb.span()[dir]) dir = d;
        }
    }
    std::sort
    (
        samples.begin() + begin, samples.begin() + end,
        [dir](const std::pair<point, scalar>& a, const std::pair<point, scalar>& b)
        {
            return a.first[dir] < b.first[dir];
        }
    );

    // Where the weight below is the lower ranks' share
    scalar total = 0;
    for (label k = begin; k < end; ++k) total += samples[k].second;
    const scalar target = total*nLower/nRanks;
    scalar below = 0;
    label split = begin;
    while (split < end && below + 0.5*samples[split].second < target)
    {
        below += samples[split].second;
        ++split;
    }
    scalar value = GREAT;
    if (split > begin && split < end)
    {
        value = 0.5*(samples[split - 1].first[dir] + samples[split].first[dir]);
    }
    else if (split == begin && begin < end)
    {
        value = samples[begin].first[dir];
    }
    cutDirection_[node] = dir;
    cutValue_[node] = value;

    node = cut(samples, begin, split, nLower, node + 1);
    return cut(samples, split, end, nRanks - nLower, node);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::sphPartition::owner(const point& x) const
{
    label node = 0;
    label first = 0;
    label nRanks = Pstream::nProcs();
    while (nRanks > 1)
    {
        const label nLower = nRanks/2;
        if (x[cutDirection_[node]] < cutValue_[node])
        {
            nRanks = nLower;
            node += 1;
        }
        else
        {
            first += nLower;
            node += nLower;         // past the lower subtree's nLower - 1 cuts
            nRanks -= nLower;
        }
    }
    return first;
}


bool Foam::sphPartition::setCuts
(
    const labelList& directions,
    const scalarList& values
)
{
    const label nCuts = max(Pstream::nProcs() - 1, label(0));
    if (directions.size() != nCuts || values.size() != nCuts)
    {
        return false;
    }
    cutDirection_ = directions;
    cutValue_ = values;
    return true;
}


void Foam::sphPartition::balance(const sphCloud& cloud)
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    const label n = cloud.nLocal();

    // Samples, every (n/nSamples)-th particle, each standing for
    // n/nSamples particles
    constexpr label nSamples = 256;
    List<pointField> samples(nProcs);
    labelList counts(nProcs, Zero);
    counts[me] = n;
    {
        const label m = min(n, nSamples);
        pointField& mine = samples[me];
        mine.setSize(m);
        for (label k = 0; k < m; ++k)
        {
            mine[k] = cloud.position[(k*n)/m];
        }
    }
    Pstream::gatherList(samples);
    Pstream::gatherList(counts);

    if (Pstream::master())
    {
        List<std::pair<point, scalar>> weighted;
        forAll(samples, r)
        {
            const scalar w =
                samples[r].size() ? scalar(counts[r])/samples[r].size() : 0;
            for (const point& p : samples[r])
            {
                weighted.append(std::make_pair(p, w));
            }
        }
        cut(weighted, 0, weighted.size(), nProcs, 0);
    }
    Pstream::scatter(cutDirection_);
    Pstream::scatter(cutValue_);
}


Foam::label Foam::sphPartition::migrate(sphCloud& cloud) const
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    const label n = cloud.nLocal();

    List<DynamicList<label>> send(nProcs);
    DynamicList<label> keep(n);
    for (label i = 0; i < n; ++i)
    {
        const label r = owner(cloud.position[i]);
        if (r == me)
        {
            keep.append(i);
        }
        else
        {
            send[r].append(i);
        }
    }

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    label nSent = 0;
    for (label r = 0; r < nProcs; ++r)
    {
        if (send[r].size())
        {
            UOPstream os(r, pBufs);
            cloud.pack(os, send[r], sphCloud::carried);
            nSent += send[r].size();
        }
    }
    labelList recvSizes;
    pBufs.finishedSends(recvSizes);

    if (nSent)
    {
        cloud.subset(keep);
    }
    for (label r = 0; r < nProcs; ++r)
    {
        if (recvSizes[r])
        {
            UIPstream is(r, pBufs);
            cloud.append(is, sphCloud::carried);
        }
    }
    return nSent;
}


Foam::scalar Foam::sphPartition::imbalance(const label nLocal)
{
    const label nMax = returnReduce(nLocal, maxOp<label>());
    const label nSum = returnReduce(nLocal, sumOp<label>());
    return nSum ? scalar(nMax)*Pstream::nProcs()/nSum : 1;
}


// ************************************************************************* //
