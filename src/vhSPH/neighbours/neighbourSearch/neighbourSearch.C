/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "neighbourSearch.H"
#include <algorithm>

// Number of list chunks (fixed, so that results do not depend on threads)
static constexpr Foam::label targetChunkSize = 2048;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::neighbourSearch::neighbourSearch
(
    const label dim,
    const periodicBox& periodic,
    const List<Pair<vector>>& mirrors,
    const label leafSize
)
:
    dim_(dim),
    leafSize_(leafSize),
    periodic_(periodic),
    images_(),
    order_(),
    nodes_(),
    leaves_(),
    chunks_(),
    nPairs_(0)
{
    // Periodic shifts: each periodic direction by 0, +L, -L
    List<vector> shifts(1, Zero);
    for (direction k = 0; k < 3; ++k)
    {
        const scalar L = periodic_.length[k];
        if (L > 0)
        {
            List<vector> more;
            for (const vector& s : shifts)
            {
                for (const scalar f : {0.0, 1.0, -1.0})
                {
                    vector t(s);
                    t[k] += f*L;
                    more.append(t);
                }
            }
            shifts.transfer(more);
        }
    }

    // Mirror products: none, each plane, each ordered pair of planes
    List<imageTransform> reflections(1, imageTransform());
    List<imageTransform> single;
    for (const Pair<vector>& m : mirrors)
    {
        single.append(imageTransform::mirror(m.first(), m.second()));
    }
    reflections.append(single);
    forAll(single, a)
    {
        forAll(single, b)
        {
            if (a != b)
            {
                reflections.append(single[b].after(single[a]));
            }
        }
    }

    for (const imageTransform& r : reflections)
    {
        for (const vector& s : shifts)
        {
            imageTransform shift;
            shift.b = s;
            images_.append(shift.after(r));
        }
    }

    if (images_.size() > maxImages)
    {
        FatalErrorInFunction
            << images_.size() << " periodic and mirror images; at most "
            << maxImages << " (fewer symmetry planes?)" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::neighbourSearch::buildNode
(
    const vectorField& x,
    const scalarField& radius,
    const labelUList& ids,
    const label begin,
    const label end
)
{
    const label nodei = nodes_.size();

    // Bounding box and largest radius
    point bbMin(x[order_[begin]]);
    point bbMax(bbMin);
    scalar maxR = 0;
    for (label k = begin; k < end; ++k)
    {
        const point& p = x[order_[k]];
        bbMin = min(bbMin, p);
        bbMax = max(bbMax, p);
        maxR = max(maxR, radius[order_[k]]);
    }

    node nd;
    nd.bbMin = bbMin;
    nd.bbMax = bbMax;
    nd.maxRadius = maxR;
    nd.begin = begin;
    nd.end = end;
    nd.left = -1;
    nd.right = -1;
    nodes_.append(nd);

    if (end - begin <= leafSize_)
    {
        // Leaf: sort by id for an order independent of storage
        std::sort
        (
            order_.begin() + begin,
            order_.begin() + end,
            [&](const label a, const label b) { return ids[a] < ids[b]; }
        );
        leaves_.append(nodei);
        return nodei;
    }

    // Split the widest direction at the median; ties broken by id
    direction splitDir = 0;
    scalar widest = -1;
    for (direction k = 0; k < dim_; ++k)
    {
        if (bbMax[k] - bbMin[k] > widest)
        {
            widest = bbMax[k] - bbMin[k];
            splitDir = k;
        }
    }

    const label mid = begin + (end - begin)/2;
    std::nth_element
    (
        order_.begin() + begin,
        order_.begin() + mid,
        order_.begin() + end,
        [&](const label a, const label b)
        {
            const scalar xa = x[a][splitDir];
            const scalar xb = x[b][splitDir];
            return xa < xb || (xa == xb && ids[a] < ids[b]);
        }
    );

    const label left = buildNode(x, radius, ids, begin, mid);
    const label right = buildNode(x, radius, ids, mid, end);
    nodes_[nodei].left = left;
    nodes_[nodei].right = right;

    return nodei;
}


inline Foam::scalar Foam::neighbourSearch::boxDistanceSqr
(
    const point& aMin,
    const point& aMax,
    const node& b
) const
{
    scalar d2 = 0;
    for (direction k = 0; k < dim_; ++k)
    {
        const scalar gap = max(aMin[k] - b.bbMax[k], b.bbMin[k] - aMax[k]);
        if (gap > 0)
        {
            d2 += gap*gap;
        }
    }
    return d2;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::neighbourSearch::build
(
    const vectorField& x,
    const scalarField& radius,
    const labelUList& ids
)
{
    const label n = x.size();

    order_.setSize(n);
    forAll(order_, i)
    {
        order_[i] = i;
    }
    nodes_.clear();
    leaves_.clear();
    nPairs_ = 0;

    if (n == 0)
    {
        chunks_.clear();
        return;
    }

    if (n > indexMask)
    {
        FatalErrorInFunction
            << n << " particles: at most " << indexMask << " per process"
            << exit(FatalError);
    }

    buildNode(x, radius, ids, 0, n);

    // Chunks of whole leaves, about targetChunkSize particles each
    DynamicList<label> chunkFirstLeaf;
    {
        label count = 0;
        forAll(leaves_, leafi)
        {
            if (leafi == 0 || count >= targetChunkSize)
            {
                chunkFirstLeaf.append(leafi);
                count = 0;
            }
            const node& lf = nodes_[leaves_[leafi]];
            count += lf.end - lf.begin;
        }
    }
    const label nChunks = chunkFirstLeaf.size();
    chunks_.setSize(nChunks);

    const List<node>& nodes = nodes_;
    const labelList& order = order_;
    const label dim = dim_;

    #pragma omp parallel for schedule(dynamic, 1)
    for (label c = 0; c < nChunks; ++c)
    {
        const label leafBegin = chunkFirstLeaf[c];
        const label leafEnd =
            (c + 1 < nChunks) ? chunkFirstLeaf[c + 1] : leaves_.size();

        chunk& ch = chunks_[c];
        ch.begin = nodes[leaves_[leafBegin]].begin;
        ch.end = nodes[leaves_[leafEnd - 1]].end;
        ch.offsets.setSize(ch.end - ch.begin + 1);
        ch.neighbours.clear();
        ch.offsets[0] = 0;

        DynamicList<label> candidateLeaves(64);
        DynamicList<label> stack(64);

        // Candidate buffers (contiguous for the distance loop)
        DynamicList<label> candIndex(256);
        DynamicList<point> candPos(256);
        DynamicList<scalar> candRadius(256);

        // Per particle of a leaf, its neighbours over all images (kept
        // between leaves so that nothing is allocated per particle)
        List<DynamicList<label>> found(leafSize_ + 1);

        for (label leafi = leafBegin; leafi < leafEnd; ++leafi)
        {
            const node& L = nodes[leaves_[leafi]];
            const label nLeaf = L.end - L.begin;

            for (label k = 0; k < nLeaf; ++k)
            {
                found[k].clear();
            }

            forAll(images_, imagei)
            {
                const imageTransform& T = images_[imagei];

                // The leaf's box mapped back by the image
                point lo, hi;
                if (imagei == 0)
                {
                    lo = L.bbMin;
                    hi = L.bbMax;
                }
                else
                {
                    lo = point::uniform(GREAT);
                    hi = point::uniform(-GREAT);
                    for (label c = 0; c < 8; ++c)
                    {
                        const point corner
                        (
                            (c & 1) ? L.bbMax.x() : L.bbMin.x(),
                            (c & 2) ? L.bbMax.y() : L.bbMin.y(),
                            (c & 4) ? L.bbMax.z() : L.bbMin.z()
                        );
                        const point p = T.inverse(corner);
                        lo = min(lo, p);
                        hi = max(hi, p);
                    }
                    const scalar reach = max(L.maxRadius, nodes[0].maxRadius);
                    if (boxDistanceSqr(lo, hi, nodes[0]) >= reach*reach)
                    {
                        continue;
                    }
                }

                // Leaves within reach
                candidateLeaves.clear();
                stack.clear();
                stack.append(0);
                while (stack.size())
                {
                    const node& N = nodes[stack.remove()];
                    const scalar reach = max(L.maxRadius, N.maxRadius);
                    if (boxDistanceSqr(lo, hi, N) >= reach*reach)
                    {
                        continue;
                    }
                    if (N.left < 0)
                    {
                        candidateLeaves.append(&N - nodes.cdata());
                    }
                    else
                    {
                        stack.append(N.right);
                        stack.append(N.left);
                    }
                }
                if (candidateLeaves.empty())
                {
                    continue;
                }

                // Gather candidates in tree order
                candIndex.clear();
                candPos.clear();
                candRadius.clear();
                for (const label nodej : candidateLeaves)
                {
                    const node& N = nodes[nodej];
                    for (label k = N.begin; k < N.end; ++k)
                    {
                        const label j = order[k];
                        candIndex.append(j);
                        candPos.append(x[j]);
                        candRadius.append(radius[j]);
                    }
                }
                const label nCand = candIndex.size();
                const label code = imagei << imageShift;

                for (label k = L.begin; k < L.end; ++k)
                {
                    const label i = order[k];
                    const point xi = imagei == 0 ? x[i] : T.inverse(x[i]);
                    const scalar Ri = radius[i];
                    DynamicList<label>& out = found[k - L.begin];

                    for (label c2 = 0; c2 < nCand; ++c2)
                    {
                        const vector d = candPos[c2] - xi;
                        scalar r2 = d.x()*d.x();
                        if (dim > 1) r2 += d.y()*d.y();
                        if (dim > 2) r2 += d.z()*d.z();
                        const scalar R = max(Ri, candRadius[c2]);
                        if (r2 < R*R && (imagei != 0 || candIndex[c2] != i))
                        {
                            out.append(candIndex[c2] | code);
                        }
                    }
                }
            }

            for (label k = L.begin; k < L.end; ++k)
            {
                ch.neighbours.append(found[k - L.begin]);
                ch.offsets[k - ch.begin + 1] = ch.neighbours.size();
            }
        }
    }

    forAll(chunks_, c)
    {
        nPairs_ += chunks_[c].neighbours.size();
    }
}


size_t Foam::neighbourSearch::byteSize() const
{
    size_t bytes = order_.size()*sizeof(label) + nodes_.capacity()*sizeof(node)
        + leaves_.capacity()*sizeof(label);
    forAll(chunks_, c)
    {
        bytes += chunks_[c].offsets.size()*sizeof(label)
            + chunks_[c].neighbours.capacity()*sizeof(label);
    }
    return bytes;
}


// ************************************************************************* //
