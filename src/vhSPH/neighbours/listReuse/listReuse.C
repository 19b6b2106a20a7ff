/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "listReuse.H"
#include <cstring>
#include <cmath>
#include "boundBox.H"
#include "PstreamReduceOps.H"

// Relative allowance for the rounding of the distances
static constexpr Foam::scalar roundingAllowance = 1e-9;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::listReuse::listReuse()
:
    points_(),
    radius_(),
    ids_(),
    origin_(point::zero),
    pointError_(0),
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
    const label n = points.size();
    points_.setSize(n);
    radius_.setSize(n);
    const boundBox bb(points, false);
    origin_ = n ? bb.centre() : point::zero;
    const scalar maxAbs = n ? cmptMax(max(cmptMag(bb.min()), cmptMag(bb.max()))) : 0;
    scalar maxRel = 0;
    #pragma omp parallel for schedule(static) reduction(max:maxRel)
    for (label p = 0; p < n; ++p)
    {
        const vector d(points[p] - origin_);
        points_[p] = floatPoint{float(d.x()), float(d.y()), float(d.z())};
        maxRel = max(maxRel, cmptMax(cmptMag(d)));
        // rounded down: the float radius is never above Rb
        float r = float(buildRadius[p]);
        if (scalar(r) > buildRadius[p])
        {
            r = std::nextafter(r, 0.0f);
        }
        radius_[p] = r;
    }
    // |d - float(d)| <= 2^-24 |d| a component (round to nearest), so
    // within sqrt(3) 2^-24 max|d| < 2^-23 max|d|; the double roundings of
    // x - c and of c + float(d) within 2^-52 max|x| a component each (2^-49
    // covers both, in three components); a floor for points all at c
    pointError_ =
        std::ldexp(maxRel, -23) + std::ldexp(maxAbs, -49) + 1e-300;
    points.clear();
    buildRadius.clear();
    ids_ = ids;
    valid_ = true;
}


Foam::tmp<Foam::scalarField> Foam::listReuse::moves
(
    const UList<point>& x
) const
{
    const label n = x.size();
    tmp<scalarField> tm(new scalarField(n));
    scalarField& m = tm.ref();
    #pragma omp parallel for schedule(static)
    for (label p = 0; p < n; ++p)
    {
        m[p] = moveBound(x[p], p);
    }
    return tm;
}


void Foam::listReuse::renumber
(
    const labelUList& newToOld,
    const labelUList& ids
)
{
    const List<floatPoint> points(points_);
    const List<float> radius(radius_);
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
    return ids.size() == ids_.size() && sameLocalParticles(ids);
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
    const labelUList& ids,
    const label dim,
    bool* relativeUsed
) const
{
    if (relativeUsed)
    {
        *relativeUsed = false;
    }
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
        maxMove2 = max(maxMove2, magSqr(x[p] - buildPoint(p)));
    }
    // (over the ranks: a particle of another rank, not in this one's halo
    // at the build, may have come into reach)
    reduce(maxMove2, maxOp<scalar>());
    const scalar maxMove = std::sqrt(maxMove2) + pointError_;

    // R_P + |u_P| + max |u| <= Rb_P at every point
    label nShort = 0;
    #pragma omp parallel for schedule(static) reduction(+:nShort)
    for (label p = 0; p < n; ++p)
    {
        const scalar d = moveBound(x[p], p);
        nShort +=
            !((radius[p] + d + maxMove)*(1 + roundingAllowance) <= scalar(radius_[p]));
    }
    if (returnReduce(nShort, sumOp<label>()) == 0)
    {
        return true;
    }
    if (dim > 0 && !Pstream::parRun() && coversByRelativeMoves(x, radius, dim))
    {
        if (relativeUsed)
        {
            *relativeUsed = true;
        }
        return true;
    }
    return false;
}


bool Foam::listReuse::coversByRelativeMoves
(
    const vectorField& x,
    const scalarField& radius,
    const label dim
) const
{
    const label n = points_.size();
    if (n == 0)
    {
        return true;
    }

    // The box of all moves: no two points moved apart by more than its
    // diagonal
    vector dLo(vector::uniform(GREAT)), dHi(vector::uniform(-GREAT));
    for (label p = 0; p < n; ++p)
    {
        const vector d(x[p] - buildPoint(p));
        dLo = min(dLo, d);
        dHi = max(dHi, d);
    }
    // (the moves from the floats are within e of the moves: the relative
    // ones within 2e, the distances between the floats within 2e of the
    // distances)
    const scalar e2 = 2*pointError_;
    const scalar maxRelative = mag(dHi - dLo) + e2;

    // Cells of size max Rb over the points of the build (larger where they
    // would be many more than the points)
    boundBox bb;
    for (label p = 0; p < n; ++p)
    {
        bb.add(buildPoint(p));
    }
    scalar S = max(maxBuildRadius(), VSMALL);
    label nc[3] = {1, 1, 1};
    for (label pass = 0; pass < 64; ++pass)
    {
        scalar total = 1;
        for (label k = 0; k < dim; ++k)
        {
            nc[k] = label(min(bb.span()[k]/S, scalar(1e9))) + 1;
            total *= nc[k];
        }
        if (total <= 4*n + 64)
        {
            break;
        }
        S *= 2;
    }
    const point lo = bb.min();
    auto cellOf = [&](const scalar c, const label k)
    {
        const scalar f = std::floor((c - lo[k])/S);
        return f < 0 ? label(0) : f >= nc[k] ? nc[k] - 1 : label(f);
    };
    const label nCells = nc[0]*nc[1]*nc[2];
    List<vector> cLo(nCells, vector::uniform(GREAT));
    List<vector> cHi(nCells, vector::uniform(-GREAT));
    for (label p = 0; p < n; ++p)
    {
        label ijk[3] = {0, 0, 0};
        const point x0(buildPoint(p));
        for (label k = 0; k < dim; ++k) ijk[k] = cellOf(x0[k], k);
        const label c = ijk[0] + nc[0]*(ijk[1] + nc[1]*ijk[2]);
        const vector d(x[p] - x0);
        cLo[c] = min(cLo[c], d);
        cHi[c] = max(cHi[c], d);
    }

    label nShort = 0;
    #pragma omp parallel for schedule(static) reduction(+:nShort)
    for (label p = 0; p < n; ++p)
    {
        if (nShort)
        {
            continue;
        }
        const point x0(buildPoint(p));
        const vector dP(x[p] - x0);
        const scalar Rp = radius[p];
        const scalar Rb = radius_[p];
        const scalar reach = Rp + maxRelative;
        label first[3] = {0, 0, 0}, last[3] = {0, 0, 0};
        for (label k = 0; k < dim; ++k)
        {
            first[k] = cellOf(x0[k] - reach, k);
            last[k] = cellOf(x0[k] + reach, k);
        }
        bool ok = true;
        for (label ck = first[2]; ck <= last[2] && ok; ++ck)
        for (label cj = first[1]; cj <= last[1] && ok; ++cj)
        for (label ci = first[0]; ci <= last[0] && ok; ++ci)
        {
            const label c = ci + nc[0]*(cj + nc[1]*ck);
            if (cLo[c].x() > cHi[c].x())
            {
                continue;       // empty
            }
            // the largest move of a point of c relative to P, and the
            // distance from x0 to the cell (whose points all lie in it)
            const label idx[3] = {ci, cj, ck};
            scalar w2 = 0, g2 = 0;
            for (label k = 0; k < dim; ++k)
            {
                const scalar w = max(dP[k] - cLo[c][k], cHi[c][k] - dP[k]);
                w2 += w*w;
                const scalar cMin = lo[k] + idx[k]*S;
                const scalar cMax = lo[k] + (idx[k] + 1)*S;
                const scalar g = max(max(cMin - x0[k], x0[k] - cMax), scalar(0));
                g2 += g*g;
            }
            const scalar need =
                (Rp + std::sqrt(w2) + e2)*(1 + roundingAllowance);
            const scalar gap = max(std::sqrt(g2) - e2, scalar(0));
            ok = need <= Rb || need*need*(1 + roundingAllowance) <= gap*gap;
        }
        nShort += !ok;
    }
    return nShort == 0;
}


Foam::scalar Foam::listReuse::maxBuildRadius() const
{
    float r = 0;
    for (const float rb : radius_)
    {
        r = std::max(r, rb);
    }
    return r;
}


size_t Foam::listReuse::byteSize() const
{
    return points_.size()*sizeof(floatPoint) + radius_.size()*sizeof(float)
        + ids_.size()*sizeof(label);
}


// ************************************************************************* //
