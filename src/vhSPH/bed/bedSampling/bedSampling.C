/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "bedSampling.H"
#include "sphDictionaryChecks.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::bedSampling::samplingType>
Foam::bedSampling::samplingTypeNames
({
    { samplingType::point, "point" },
    { samplingType::kernel, "kernel" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::bedSampling::makeRule(const sphKernel& kernel)
{
    const scalar R = kernel.supportRadius();
    const label nRings = max(label(1), label(std::round(R/spacing_)));
    const scalar dr = R/nRings;
    DynamicList<vector> s;
    DynamicList<scalar> w;
    // the golden angle: each ring turned against the one inside it
    const scalar turn = constant::mathematical::pi*(3 - std::sqrt(5.0));
    for (label k = 0; k < nRings; ++k)
    {
        const scalar r = (k + 0.5)*dr;     // the panel's midpoint
        const scalar f = kernel.f(r);
        if (dim_ < 2)
        {
            s.append(vector(r, 0, 0));
            w.append(f*dr);
            s.append(vector(-r, 0, 0));
            w.append(f*dr);
        }
        else
        {
            const scalar circumference = constant::mathematical::twoPi*r;
            const label nOn = max(label(3), label(std::round(circumference/dr)));
            for (label j = 0; j < nOn; ++j)
            {
                const scalar theta = k*turn + constant::mathematical::twoPi*j/nOn;
                s.append(vector(r*std::cos(theta), r*std::sin(theta), 0));
                w.append(f*r*dr*constant::mathematical::twoPi/nOn);
            }
        }
    }
    scalar sum = 0;
    forAll(w, q)
    {
        sum += w[q];
    }
    offsets_.transfer(s);
    weights_.transfer(w);
    forAll(weights_, q)
    {
        weights_[q] /= sum;
    }
}


inline Foam::point Foam::bedSampling::placed(const point& y, vector& flip) const
{
    point p(y);
    periodic_.wrapPoint(p);
    flip = vector::one;
    for (direction k = 0; k < min(dim_, label(2)); ++k)
    {
        if (periodic_.length[k] > 0)
        {
            continue;
        }
        const scalar lo = domain_.min()[k], hi = domain_.max()[k];
        if (p[k] < lo)
        {
            p[k] = min(2*lo - p[k], hi);
            flip[k] = -1;
        }
        else if (p[k] > hi)
        {
            p[k] = max(2*hi - p[k], lo);
            flip[k] = -1;
        }
    }
    return p;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bedSampling::bedSampling
(
    const dictionary& bedDict,
    const sphKernel& kern,
    const label dim,
    const boundBox& domain,
    const periodicBox& periodic
)
:
    type_
    (
        sphDict::getEnumOrDefault
        (
            bedDict, "sampling", samplingTypeNames, samplingType::point
        )
    ),
    dim_(dim),
    offsets_(),
    weights_(),
    spacing_
    (
        sphDict::getInRangeOrDefault
        (
            bedDict, "samplingSpacing", dim < 2 ? 0.25 : 0.5, 0.01, 2
        )
    ),
    domain_(domain),
    periodic_(periodic),
    tables_(bedDict.getOrDefault<bool>("samplingTables", true)),
    levels_()
{
    for (const word key : {"samplingSpacing", "samplingTables"})
    {
        if (bedDict.found(key) && !kernel())
        {
            WarningInFunction
                << "Entry '" << key << "' of " << bedDict.name()
                << " is for sampling kernel; sampling is point, it is not"
                << " used" << endl;
        }
    }
    if (kernel())
    {
        makeRule(kern);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bedSampling::average
(
    const sphBed& bed,
    const UList<point>& x,
    const UList<scalar>& len,
    const label n,
    UList<scalar>& b,
    UList<vector>& gradB,
    UList<scalar>* dbdh
) const
{
    const bedGrid* grid = tables_ ? bed.nodeGrid() : nullptr;
    if (grid)
    {
        averageTabulated(bed, *grid, x, len, n, b, gradB, dbdh);
    }
    else
    {
        averageByRule(bed, x, len, n, b, gradB, dbdh);
    }
}


void Foam::bedSampling::makeLevels
(
    const sphBed& bed,
    const bedGrid& grid,
    const label kLo,
    const label kHi
) const
{
    pointField nodes;
    const scalar lnR = std::log(levelRatio);
    for (label k = kLo; k <= kHi; ++k)
    {
        if (levels_.count(k))
        {
            continue;
        }
        if (nodes.empty())
        {
            nodes = grid.nodes();
        }
        const label nn = nodes.size();
        const scalar l = std::pow(levelRatio, scalar(k));
        const scalarField len(nn, l);
        scalarField values(nn), dbdl(nn);
        vectorField unused(nn);
        averageByRule(bed, nodes, len, nn, values, unused, &dbdl);
        // d b~/du, u = log(l)/log(r)
        dbdl *= l*lnR;
        levels_.emplace
        (
            k,
            std::make_pair(bedGrid(grid, values), bedGrid(grid, dbdl))
        );
    }
}


void Foam::bedSampling::averageTabulated
(
    const sphBed& bed,
    const bedGrid& grid,
    const UList<point>& x,
    const UList<scalar>& len,
    const label n,
    UList<scalar>& b,
    UList<vector>& gradB,
    UList<scalar>* dbdh
) const
{
    if (n == 0)
    {
        return;
    }
    // The levels the lengths need: k and k + 1 around each
    const scalar lnR = std::log(levelRatio);
    scalar lo = GREAT, hi = 0;
    for (label i = 0; i < n; ++i)
    {
        lo = min(lo, len[i]);
        hi = max(hi, len[i]);
    }
    const label kLo = label(std::floor(std::log(lo)/lnR));
    const label kHi = label(std::floor(std::log(hi)/lnR)) + 1;
    makeLevels(bed, grid, kLo, kHi);
    List<const std::pair<bedGrid, bedGrid>*> level(kHi - kLo + 1);
    forAll(level, a)
    {
        level[a] = &levels_.at(kLo + a);
    }

    const scalar yLo = grid.coverage().min().y();
    const scalar yHi = grid.coverage().max().y();
    const bool line = dim_ < 2;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        point p(x[i]);
        if (line) p.y() = min(max(p.y(), yLo), yHi);
        const scalar u = std::log(len[i])/lnR;
        const label k = label(std::floor(u));
        const scalar t = u - k, t2 = t*t, t3 = t2*t;

        // the cubic Hermite in u of the levels k, k + 1: values f and
        // derivatives df/du, and its derivative in t
        const scalar w[4] =
            {2*t3 - 3*t2 + 1, t3 - 2*t2 + t, -2*t3 + 3*t2, t3 - t2};
        const scalar dw[4] =
            {6*t2 - 6*t, 3*t2 - 4*t + 1, -6*t2 + 6*t, 3*t2 - 2*t};
        const std::pair<bedGrid, bedGrid>& L0 = *level[k - kLo];
        const std::pair<bedGrid, bedGrid>& L1 = *level[k + 1 - kLo];
        vector g0, d0, g1, d1;
        const scalar f0 = L0.first.value(p, g0);
        const scalar e0 = L0.second.value(p, d0);
        const scalar f1 = L1.first.value(p, g1);
        const scalar e1 = L1.second.value(p, d1);
        b[i] = w[0]*f0 + w[1]*e0 + w[2]*f1 + w[3]*e1;
        gradB[i] = w[0]*g0 + w[1]*d0 + w[2]*g1 + w[3]*d1;
        if (dbdh)
        {
            (*dbdh)[i] =
                (dw[0]*f0 + dw[1]*e0 + dw[2]*f1 + dw[3]*e1)/(len[i]*lnR);
        }
    }
}


void Foam::bedSampling::averageByRule
(
    const sphBed& bed,
    const UList<point>& x,
    const UList<scalar>& len,
    const label n,
    UList<scalar>& b,
    UList<vector>& gradB,
    UList<scalar>* dbdh
) const
{
    // In batches of particles: their samples' points, the bed there in one
    // call (its loop threaded), then each particle's sums
    const label nq = offsets_.size();
    const label batch = max(label(1), label(131072/nq));
    const label room = min(batch, n)*nq;
    List<point> pts(room);
    List<vector> flips(room);
    scalarList bq(room);
    List<vector> gq(room);
    for (label start = 0; start < n; start += batch)
    {
        const label nb = min(batch, n - start);
        #pragma omp parallel for schedule(static)
        for (label k = 0; k < nb; ++k)
        {
            const label i = start + k;
            const point& xi = x[i];
            const scalar li = len[i];
            for (label q = 0; q < nq; ++q)
            {
                pts[k*nq + q] = placed(xi + li*offsets_[q], flips[k*nq + q]);
            }
        }
        bed.values(pts, nb*nq, bq, gq);
        #pragma omp parallel for schedule(static)
        for (label k = 0; k < nb; ++k)
        {
            scalar bs = 0, ds = 0;
            vector gs(Zero);
            for (label q = 0; q < nq; ++q)
            {
                const label p = k*nq + q;
                const vector g(cmptMultiply(flips[p], gq[p]));
                const scalar w = weights_[q];
                bs += w*bq[p];
                gs += w*g;
                ds += w*(g & offsets_[q]);
            }
            const label i = start + k;
            b[i] = bs;
            gradB[i] = gs;
            if (dbdh)
            {
                (*dbdh)[i] = ds;
            }
        }
    }
}


void Foam::bedSampling::sample
(
    const sphBed& bed,
    const UList<point>& x,
    const UList<scalar>& h,
    const UList<scalar>& ell,
    const label n,
    UList<scalar>& b,
    UList<vector>& gradB,
    UList<scalar>& dbdh
) const
{
    if (!kernel())
    {
        bed.values(x, n, b, gradB);
        for (label i = 0; i < n; ++i)
        {
            dbdh[i] = 0;
        }
        return;
    }

    // b_I = (b~(x_I, h_I) + b~(x_I, l_I))/2: its h-derivative is half b~'s
    average(bed, x, h, n, b, gradB, &dbdh);
    scalarField bl(n);
    vectorField gl(n);
    average(bed, x, ell, n, bl, gl, nullptr);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        b[i] = 0.5*(b[i] + bl[i]);
        gradB[i] = 0.5*(gradB[i] + gl[i]);
        dbdh[i] *= 0.5;
    }
}


void Foam::bedSampling::sample
(
    const sphBed& bed,
    const UList<point>& x,
    const UList<scalar>& h,
    const UList<scalar>& ell,
    const label n,
    UList<scalar>& b
) const
{
    if (!kernel())
    {
        bed.values(x, n, b);
        return;
    }
    vectorField gradB(n);
    scalarField dbdh(n);
    sample(bed, x, h, ell, n, b, gradB, dbdh);
}


Foam::string Foam::bedSampling::description() const
{
    if (!kernel())
    {
        return "the bed at each particle's position (sampling point)";
    }
    OStringStream os;
    os  << "the bed averaged over each particle's kernel (sampling kernel): "
        << offsets_.size() << " samples, spacing " << spacing_ << " h"
        << (tables_ ? ", tabulated over lengths for a bed on a grid" : "");
    return os.str();
}


// ************************************************************************* //
