/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "listReuse.H"
#include <cstring>
#include "PstreamReduceOps.H"

// Relative allowance for the rounding of the distances
static constexpr Foam::scalar roundingAllowance = 1e-9;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::listReuse::listReuse()
:
    points_(),
    radius_(),
    ids_(),
    valid_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::listReuse::reset
(
    vectorField& points,
    scalarField& buildRadius,
    const labelUList& ids
)
{
    points_.transfer(points);
    radius_.transfer(buildRadius);
    ids_ = ids;
    valid_ = true;
}


void Foam::listReuse::renumber
(
    const labelUList& newToOld,
    const labelUList& ids
)
{
    const vectorField points(points_);
    const scalarField radius(radius_);
    const label n = newToOld.size();
    #pragma omp parallel for schedule(static)
    for (label p = 0; p < n; ++p)
    {
        points_[p] = points[newToOld[p]];
        radius_[p] = radius[newToOld[p]];
    }
    ids_ = ids;
}


void Foam::listReuse::removePoints
(
    const labelUList& oldToNew,
    const labelUList& ids
)
{
    label nNew = 0;
    forAll(points_, p)
    {
        const label q = oldToNew[p];
        if (q >= 0)
        {
            points_[q] = points_[p];
            radius_[q] = radius_[p];
            nNew = max(nNew, q + 1);
        }
    }
    points_.setSize(nNew);
    radius_.setSize(nNew);
    ids_ = ids;
}


bool Foam::listReuse::sameParticles(const labelUList& ids) const
{
    const label nIds = ids_.size();
    return
        valid_ && ids.size() == nIds
     && (!nIds || !std::memcmp(ids_.cdata(), ids.cdata(), nIds*sizeof(label)));
}


bool Foam::listReuse::sameLocalParticles(const labelUList& ids) const
{
    const label nIds = ids.size();
    return
        valid_ && nIds <= ids_.size()
     && (!nIds || !std::memcmp(ids_.cdata(), ids.cdata(), nIds*sizeof(label)));
}


bool Foam::listReuse::covers
(
    const vectorField& x,
    const scalarField& radius,
    const labelUList& ids
) const
{
    const label n = points_.size();
    const bool same =
        sameParticles(ids) && x.size() == n && radius.size() == n;
    if (!returnReduce(same, andOp<bool>()))
    {
        return false;
    }
    // The largest move
    scalar maxMove2 = 0;
    #pragma omp parallel for schedule(static) reduction(max:maxMove2)
    for (label p = 0; p < n; ++p)
    {
        maxMove2 = max(maxMove2, magSqr(x[p] - points_[p]));
    }
    // (over the ranks: a particle of another rank, not in this one's halo
    // at the build, may have come into reach)
    reduce(maxMove2, maxOp<scalar>());
    const scalar maxMove = std::sqrt(maxMove2);

    // R_P + |u_P| + max |u| <= Rb_P at every point
    label nShort = 0;
    #pragma omp parallel for schedule(static) reduction(+:nShort)
    for (label p = 0; p < n; ++p)
    {
        const scalar d = mag(x[p] - points_[p]);
        nShort +=
            !((radius[p] + d + maxMove)*(1 + roundingAllowance) <= radius_[p]);
    }
    return returnReduce(nShort, sumOp<label>()) == 0;
}


size_t Foam::listReuse::byteSize() const
{
    return points_.size()*sizeof(point) + radius_.size()*sizeof(scalar)
        + ids_.size()*sizeof(label);
}


// ************************************************************************* //
