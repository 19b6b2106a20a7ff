/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    Sums over particles that do not depend on how the particles are shared
    among the ranks, nor on their order in memory: each rank's terms, keyed
    by the particle's id, are gathered on every rank and added in the order
    of the ids.  For the few sums that feed back into the motion (an open
    boundary's Shepard means over the particles next to it); a plain
    reduce adds the ranks' partial sums, which round differently from the
    serial sum, and the run-up of a tsunami amplifies that round-off to
    visibly different gauges.  Cost: the terms of every rank on every rank,
    so only for sums over a few thousand particles.

SourceFiles
    orderedSum.H

\*---------------------------------------------------------------------------*/

#ifndef orderedSum_H
#define orderedSum_H

#include "DynamicList.H"
#include "FixedList.H"
#include "Pstream.H"
#include "Tuple2.H"
#include <algorithm>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Terms of N sums, keyed by particle id: add() them on each rank, then
//- sums() is the same on every rank and for every decomposition
template<unsigned N>
class orderedSum
{
public:

    typedef FixedList<scalar, N> terms;

private:

    DynamicList<label> ids_;
    DynamicList<terms> terms_;

public:

    //- The terms of particle id
    void add(const label id, const terms& t)
    {
        ids_.append(id);
        terms_.append(t);
    }

    //- The terms of another (those of a thread)
    void append(const orderedSum& other)
    {
        ids_.append(other.ids_);
        terms_.append(other.terms_);
    }

    //- The N sums over every rank's particles, in the order of their ids
    terms sums() const
    {
        List<labelList> ids(Pstream::nProcs());
        List<List<terms>> parts(Pstream::nProcs());
        ids[Pstream::myProcNo()] = ids_;
        parts[Pstream::myProcNo()] = terms_;
        if (Pstream::parRun())
        {
            Pstream::gatherList(ids);
            Pstream::scatterList(ids);
            Pstream::gatherList(parts);
            Pstream::scatterList(parts);
        }

        // (id, rank, index) in the order of the ids
        DynamicList<FixedList<label, 3>> order;
        forAll(ids, proci)
        {
            forAll(ids[proci], k)
            {
                order.append(FixedList<label, 3>({ids[proci][k], proci, k}));
            }
        }
        std::sort
        (
            order.begin(), order.end(),
            [](const FixedList<label, 3>& a, const FixedList<label, 3>& b)
            {
                return a[0] < b[0];
            }
        );

        terms s(scalar(0));
        for (const FixedList<label, 3>& o : order)
        {
            const terms& t = parts[o[1]][o[2]];
            for (unsigned c = 0; c < N; ++c)
            {
                s[c] += t[c];
            }
        }
        return s;
    }
};


} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
