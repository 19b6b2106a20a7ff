/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphPartition.H"
#include "mortonOrder.H"
#include "Pstream.H"
#include "PstreamBuffers.H"
#include "PstreamReduceOps.H"
#include <algorithm>
#include <limits>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphPartition::sphPartition(const boundBox& domain, const label dim)
:
    domain_(domain),
    dim_(dim),
    splitters_(Pstream::nProcs() + 1, std::numeric_limits<uint64_t>::max())
{
    splitters_[0] = 0;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

uint64_t Foam::sphPartition::key(const point& x) const
{
    return mortonKey
    (
        x, domain_.min(), max(domain_.span(), vector::uniform(VSMALL)), dim_
    );
}


Foam::label Foam::sphPartition::owner(const uint64_t key) const
{
    // The last r with splitters_[r] <= key
    const label nProcs = splitters_.size() - 1;
    const label r =
        label(std::upper_bound(splitters_.begin(), splitters_.end(), key) - splitters_.begin()) - 1;
    return min(max(r, label(0)), nProcs - 1);
}


bool Foam::sphPartition::setSplitters(const List<uint64_t>& s)
{
    if (s.size() != Pstream::nProcs() + 1)
    {
        return false;
    }
    splitters_ = s;
    return true;
}


void Foam::sphPartition::balance(const sphCloud& cloud)
{
    const label nProcs = Pstream::nProcs();
    const label n = cloud.nLocal();

    // Samples of the sorted local keys, each standing for n/nSamples
    // particles
    constexpr label nSamples = 64;
    List<uint64_t> keys(n);
    for (label i = 0; i < n; ++i)
    {
        keys[i] = key(cloud.position[i]);
    }
    std::sort(keys.begin(), keys.end());
    List<List<uint64_t>> samples(nProcs);
    labelList counts(nProcs, Zero);
    counts[Pstream::myProcNo()] = n;
    List<uint64_t>& mine = samples[Pstream::myProcNo()];
    if (n)
    {
        mine.setSize(nSamples);
        forAll(mine, k)
        {
            mine[k] = keys[min(n - 1, label((k + 0.5)*n/nSamples))];
        }
    }
    Pstream::gatherList(samples);
    Pstream::gatherList(counts);

    List<uint64_t> s(nProcs + 1, std::numeric_limits<uint64_t>::max());
    s[0] = 0;
    if (Pstream::master())
    {
        List<std::pair<uint64_t, scalar>> weighted;
        scalar total = 0;
        forAll(samples, r)
        {
            const scalar w = samples[r].size() ? scalar(counts[r])/samples[r].size() : 0;
            for (const uint64_t k : samples[r])
            {
                weighted.append(std::make_pair(k, w));
            }
            total += counts[r];
        }
        std::sort(weighted.begin(), weighted.end());
        scalar cumulative = 0;
        label next = 1;
        forAll(weighted, k)
        {
            // the splitter at the sample where the running count passes a
            // whole share (the sample's weight taken as centred on it)
            const scalar mid = cumulative + 0.5*weighted[k].second;
            while (next < nProcs && mid >= next*total/nProcs)
            {
                s[next++] = weighted[k].first;
            }
            cumulative += weighted[k].second;
        }
        for (label r = 1; r < nProcs; ++r)
        {
            s[r] = max(s[r], s[r - 1]);
        }
    }
    Pstream::scatter(s);
    splitters_ = s;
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
        const label r = owner(key(cloud.position[i]));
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
