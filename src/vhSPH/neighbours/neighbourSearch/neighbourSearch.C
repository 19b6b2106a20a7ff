/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "neighbourSearch.H"
#include "mortonOrder.H"
#include <cstdint>
#include <cstring>
#include <utility>
#include "SubList.H"

// Number of list chunks (fixed, so that results do not depend on threads)
static constexpr Foam::label targetChunkSize = 256;


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Mark the candidates within max(R_i, R_c) of a particle: single precision
//  with a relative allowance of 1e-5 on the squared radius, so that no pair
//  within the radius in double precision is missed (one just beyond it may
//  be kept: the pair loops test the kernel's support in double precision).
//  Compiled for AVX2 and for any x86-64, chosen at run time.
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
void markCandidates
(
    const float* __restrict__ cx,
    const float* __restrict__ cy,
    const float* __restrict__ cz,
    const float* __restrict__ cR2,
    const int n,
    const float xi,
    const float yi,
    const float zi,
    const float Ri2,
    unsigned char* __restrict__ mark
)
{
    for (int c = 0; c < n; ++c)
    {
        const float dx = cx[c] - xi;
        const float dy = cy[c] - yi;
        const float dz = cz[c] - zi;
        const float r2 = dx*dx + dy*dy + dz*dz;
        const float R2 = cR2[c] > Ri2 ? cR2[c] : Ri2;
        mark[c] = r2 < 1.00001f*R2;
    }
}

} // End anonymous namespace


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
    keyBox_(),
    order_(),
    nodes_(),
    root_(0),
    leaves_(),
    chunks_(),
    nPairs_(0),
    kept_(false)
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
            if (a == b)
            {
                continue;
            }
            // Once each: the products of two perpendicular planes in
            // either order are the same image (counted twice, a particle
            // in the corner had 7% too much density)
            const imageTransform ba(single[b].after(single[a]));
            bool known = false;
            for (const imageTransform& r : reflections)
            {
                known = known || ba.sameAs(r);
            }
            if (!known)
            {
                reflections.append(ba);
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

void Foam::neighbourSearch::buildTree
(
    const vectorField& x,
    const scalarField& radius,
    const labelUList& ids
)
{
    const label n = x.size();

    point keyLo;
    vector keySpan;
    mortonOrder(x, ids, dim_, order_, keyBox_, &keyLo, &keySpan);
    // the key at a place along the curve (evaluated again where the split
    // needs it, rather than stored: 8 bytes a point)
    auto keyAt = [&](const label k)
    {
        return mortonKey(x[order_[k]], keyLo, keySpan, dim_);
    };

    // Leaves: the cells of a binary split of the key space (one bit at a
    // time, from the top) holding at most leafSize points, so that a leaf
    // is compact (runs of leafSize along the curve straddled its jumps and
    // some spanned the domain); then each level pairs the nodes of the one
    // below, up to the root (a linear bounding-volume tree)
    DynamicList<label> leafBegin(2*n/leafSize_ + 2);
    {
        // ranges [begin, end) with the bit to split at next
        DynamicList<std::pair<label, label>> ranges(64);
        DynamicList<int> bits(64);
        ranges.append(std::make_pair(label(0), n));
        bits.append(int(21*dim_) - 1);
        while (ranges.size())
        {
            const std::pair<label, label> rg = ranges.remove();
            const int bit = bits.remove();
            if (rg.second - rg.first <= leafSize_ || bit < 0)
            {
                // a leaf (points with one key: in runs of leafSize)
                for (label b = rg.first; b < rg.second; b += leafSize_)
                {
                    leafBegin.append(b);
                }
                continue;
            }
            // the first point with the bit set (the keys are sorted and
            // share the bits above it)
            const uint64_t mask = uint64_t(1) << bit;
            label lo = rg.first, hi = rg.second;
            while (lo < hi)
            {
                const label mid = lo + (hi - lo)/2;
                if (keyAt(mid) & mask) hi = mid; else lo = mid + 1;
            }
            // the upper half first on the stack: the lower is split first
            if (lo < rg.second)
            {
                ranges.append(std::make_pair(lo, rg.second));
                bits.append(bit - 1);
            }
            if (rg.first < lo)
            {
                ranges.append(std::make_pair(rg.first, lo));
                bits.append(bit - 1);
            }
        }
    }
    const label nLeaves = leafBegin.size();
    leafBegin.append(n);
    nodes_.setSize(nLeaves);
    #pragma omp parallel for schedule(static)
    for (label l = 0; l < nLeaves; ++l)
    {
        node nd;
        nd.begin = leafBegin[l];
        nd.end = leafBegin[l + 1];
        nd.left = -1;
        nd.right = -1;
        nd.bbMin = x[order_[nd.begin]];
        nd.bbMax = nd.bbMin;
        nd.maxRadius = 0;
        for (label k = nd.begin; k < nd.end; ++k)
        {
            const point& p = x[order_[k]];
            nd.bbMin = min(nd.bbMin, p);
            nd.bbMax = max(nd.bbMax, p);
            nd.maxRadius = max(nd.maxRadius, radius[order_[k]]);
        }
        nodes_[l] = nd;
    }
    nodes_.setCapacity(2*nLeaves + 1);
    leaves_.setSize(nLeaves);
    DynamicList<label> level(nLeaves);
    for (label l = 0; l < nLeaves; ++l)
    {
        leaves_[l] = l;
        level.append(l);
    }
    while (level.size() > 1)
    {
        DynamicList<label> up((level.size() + 1)/2);
        for (label k = 0; k < level.size(); k += 2)
        {
            if (k + 1 == level.size())
            {
                up.append(level[k]);
                continue;
            }
            const node& a = nodes_[level[k]];
            const node& b = nodes_[level[k + 1]];
            node nd;
            nd.bbMin = min(a.bbMin, b.bbMin);
            nd.bbMax = max(a.bbMax, b.bbMax);
            nd.maxRadius = max(a.maxRadius, b.maxRadius);
            nd.begin = a.begin;
            nd.end = b.end;
            nd.left = level[k];
            nd.right = level[k + 1];
            up.append(nodes_.size());
            nodes_.append(nd);
        }
        level.transfer(up);
    }
    root_ = level[0];
}


inline Foam::scalar Foam::neighbourSearch::boxDistanceSqr
(
    const point& aMin,
    const point& aMax,
    const node& b
) const
{
    // the directions unrolled (dim_ is 1, 2 or 3)
    const scalar gx = max(aMin.x() - b.bbMax.x(), b.bbMin.x() - aMax.x());
    scalar d2 = gx > 0 ? gx*gx : 0;
    if (dim_ > 1)
    {
        const scalar gy = max(aMin.y() - b.bbMax.y(), b.bbMin.y() - aMax.y());
        d2 += gy > 0 ? gy*gy : 0;
    }
    if (dim_ > 2)
    {
        const scalar gz = max(aMin.z() - b.bbMax.z(), b.bbMin.z() - aMax.z());
        d2 += gz > 0 ? gz*gz : 0;
    }
    return d2;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::neighbourSearch::build
(
    const vectorField& x,
    const scalarField& radius,
    const labelUList& ids,
    const label firstListed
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
    kept_ = false;
    forAll(chunks_, c)
    {
        // the lists freed before the new ones grow
        chunks_[c].entries.clear();
    }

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

    buildTree(x, radius, ids);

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
    const label root = root_;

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
        ch.offsets[0] = 0;

        // The chunk's lists, copied at its end into lists of their size
        thread_local DynamicList<label> lists;
        lists.clear();

        DynamicList<label> candidateLeaves(64);
        DynamicList<label> stack(64);

        // Candidates of a leaf, over all its images, as structure of arrays
        // in one frame: the image T(x_J) of each candidate, so that every
        // particle of the leaf compares its own position with them
        DynamicList<label> candCode(512);
        DynamicList<scalar> candX(512), candY(512), candZ(512), candR(512);
        DynamicList<float> fx(512), fy(512), fz(512), fR2(512);
        DynamicList<unsigned char> marks(512);
        DynamicList<label> keep(512);

        for (label leafi = leafBegin; leafi < leafEnd; ++leafi)
        {
            const node& L = nodes[leaves_[leafi]];

            // A leaf with nothing to list: empty lists, no candidates
            bool listed = false;
            for (label k = L.begin; k < L.end && !listed; ++k)
            {
                listed = order[k] >= firstListed;
            }
            if (!listed)
            {
                for (label k = L.begin; k < L.end; ++k)
                {
                    ch.offsets[k - ch.begin + 1] = lists.size();
                }
                continue;
            }

            candCode.clear();
            candX.clear();
            candY.clear();
            candZ.clear();
            candR.clear();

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
                    for (label k = 0; k < 8; ++k)
                    {
                        const point corner
                        (
                            (k & 1) ? L.bbMax.x() : L.bbMin.x(),
                            (k & 2) ? L.bbMax.y() : L.bbMin.y(),
                            (k & 4) ? L.bbMax.z() : L.bbMin.z()
                        );
                        const point p = T.inverse(corner);
                        lo = min(lo, p);
                        hi = max(hi, p);
                    }
                    const scalar reach = max(L.maxRadius, nodes[root].maxRadius);
                    if (boxDistanceSqr(lo, hi, nodes[root]) >= reach*reach)
                    {
                        continue;
                    }
                }

                // Leaves within reach
                candidateLeaves.clear();
                stack.clear();
                stack.append(root);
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

                const label code = imagei << imageShift;
                for (const label nodej : candidateLeaves)
                {
                    const node& N = nodes[nodej];
                    for (label k = N.begin; k < N.end; ++k)
                    {
                        const label j = order[k];
                        const point p = imagei == 0 ? x[j] : T.apply(x[j]);

                        // Beyond the reach of the whole leaf (the box of its
                        // particles): no particle of it lists this one (a
                        // relative allowance of 1e-9 keeps any pair within
                        // reach)
                        const scalar gx =
                            max(L.bbMin.x() - p.x(), p.x() - L.bbMax.x());
                        scalar d2 = gx > 0 ? gx*gx : 0;
                        if (dim > 1)
                        {
                            const scalar gy =
                                max(L.bbMin.y() - p.y(), p.y() - L.bbMax.y());
                            d2 += gy > 0 ? gy*gy : 0;
                        }
                        if (dim > 2)
                        {
                            const scalar gz =
                                max(L.bbMin.z() - p.z(), p.z() - L.bbMax.z());
                            d2 += gz > 0 ? gz*gz : 0;
                        }
                        const scalar reach = max(L.maxRadius, radius[j]);
                        if (d2 > (1 + 1e-9)*reach*reach)
                        {
                            continue;
                        }
                        candCode.append(j | code);
                        candX.append(p.x());
                        candY.append(p.y());
                        candZ.append(p.z());
                        candR.append(radius[j]);
                    }
                }
            }

            // In single precision about the leaf's centre
            const label nCand = candCode.size();
            const point centre = 0.5*(L.bbMin + L.bbMax);
            fx.setSize(nCand);
            fy.setSize(nCand);
            fz.setSize(nCand);
            fR2.setSize(nCand);
            marks.setSize(nCand + 8);
            std::memset(marks.data() + nCand, 0, 8);     // the last word's tail
            keep.setSize(nCand);
            for (label c2 = 0; c2 < nCand; ++c2)
            {
                fx[c2] = float(candX[c2] - centre.x());
                fy[c2] = dim > 1 ? float(candY[c2] - centre.y()) : 0.0f;
                fz[c2] = dim > 2 ? float(candZ[c2] - centre.z()) : 0.0f;
                fR2[c2] = float(min(candR[c2]*candR[c2], scalar(1e30)));
            }

            for (label k = L.begin; k < L.end; ++k)
            {
                const label i = order[k];
                if (i < firstListed)
                {
                    ch.offsets[k - ch.begin + 1] = lists.size();
                    continue;
                }
                const point& xi = x[i];
                markCandidates
                (
                    fx.cdata(), fy.cdata(), fz.cdata(), fR2.cdata(), nCand,
                    float(xi.x() - centre.x()),
                    dim > 1 ? float(xi.y() - centre.y()) : 0.0f,
                    dim > 2 ? float(xi.z() - centre.z()) : 0.0f,
                    float(min(radius[i]*radius[i], scalar(1e30))),
                    marks.data()
                );
                // Keep the marked ones within max(R_I, R_J) in double
                // precision, but the particle itself, visiting only the
                // marks: eight at a time, each set bit of the word one
                // marked candidate.  So a list holds exactly the neighbours
                // within the radius, whatever the leaves (which depend on
                // the other points: a parallel run's halo)
                label m = 0;
                label* kept = keep.data();
                const label* code = candCode.cdata();
                const unsigned char* mk = marks.cdata();
                const scalar Ri = radius[i];
                for (label c8 = 0; c8 < nCand; c8 += 8)
                {
                    uint64_t word;
                    std::memcpy(&word, mk + c8, 8);
                    while (word)
                    {
                        const label c2 = c8 + (__builtin_ctzll(word) >> 3);
                        word &= word - 1;
                        const scalar dx = candX[c2] - xi.x();
                        scalar r2 = dx*dx;
                        if (dim > 1)
                        {
                            const scalar dy = candY[c2] - xi.y();
                            r2 += dy*dy;
                        }
                        if (dim > 2)
                        {
                            const scalar dz = candZ[c2] - xi.z();
                            r2 += dz*dz;
                        }
                        const scalar R = max(Ri, candR[c2]);
                        kept[m] = code[c2];
                        m += (code[c2] != i && r2 < R*R);
                    }
                }
                lists.append(SubList<label>(keep, m));
                ch.offsets[k - ch.begin + 1] = lists.size();
            }
        }

        ch.entries = lists;
        const label nk = ch.end - ch.begin;
        ch.count.setSize(nk);
        for (label local = 0; local < nk; ++local)
        {
            ch.count[local] = ch.offsets[local + 1] - ch.offsets[local];
        }
    }

    forAll(chunks_, c)
    {
        nPairs_ += chunks_[c].entries.size();
    }
}


void Foam::neighbourSearch::keep
(
    const vectorField& x,
    const scalarField& radius,
    const labelUList& ids
)
{
    if (!keyBox_.valid())
    {
        FatalErrorInFunction
            << "Kept lists need a key box (setKeyBox): the order of a"
            << " fresh build would depend on the points" << exit(FatalError);
    }
    // The lists of the build are kept as they are; only build() needs the
    // tree
    nodes_.clearStorage();
    leaves_.clearStorage();
    kept_ = true;
    filter(x, radius, ids);
}


void Foam::neighbourSearch::filter
(
    const vectorField& x,
    const scalarField& radius,
    const labelUList& ids
)
{
    const label n = x.size();
    if (!kept_ || n != order_.size())
    {
        FatalErrorInFunction
            << "No kept lists for " << n << " points" << exit(FatalError);
    }

    // The rank of each point in the tree's order: its key, as mortonOrder
    // makes it, then its id; an entry's rank puts its image first.  In 64
    // bits when the image, the key (21 bits a direction) and the id's
    // offset from the least id fit (1-D and 2-D clouds of up to about 4
    // million ids; the same order as in 128 bits, in half the memory)
    const point keyLo = keyBox_.min();
    const vector keySpan = max(keyBox_.max() - keyLo, vector::uniform(VSMALL));
    label minId = labelMax, maxId = labelMin;
    #pragma omp parallel for schedule(static) reduction(min:minId) reduction(max:maxId)
    for (label j = 0; j < n; ++j)
    {
        minId = min(minId, ids[j]);
        maxId = max(maxId, ids[j]);
    }
    auto bitsFor = [](const uint64_t count)
    {
        int b = 0;
        while (b < 64 && (uint64_t(1) << b) < count) ++b;
        return b;
    };
    const int idBits =
        n ? bitsFor(uint64_t(int64_t(maxId) - int64_t(minId)) + 1) : 0;
    const int keyBits = 21*int(dim_);
    const int imageBits = bitsFor(images_.size());
    const label dim = dim_;

    if (keyBits + idBits + imageBits <= 64)
    {
        std::vector<uint64_t> pointRank(n);
        uint64_t* __restrict__ pr = pointRank.data();
        #pragma omp parallel for schedule(static)
        for (label j = 0; j < n; ++j)
        {
            pr[j] = (mortonKey(x[j], keyLo, keySpan, dim) << idBits)
                  | uint64_t(int64_t(ids[j]) - int64_t(minId));
        }
        // (one image: its rank bits are never set; no shift by 64)
        filterLists<uint64_t>
        (
            x, radius, pr, imageBits ? keyBits + idBits : 0
        );
    }
    else
    {
        typedef unsigned __int128 rank128;
        std::vector<rank128> pointRank(n);
        rank128* __restrict__ pr = pointRank.data();
        #pragma omp parallel for schedule(static)
        for (label j = 0; j < n; ++j)
        {
            pr[j] = (rank128(mortonKey(x[j], keyLo, keySpan, dim)) << 32)
                  | rank128(uint32_t(ids[j]) ^ 0x80000000u);
        }
        filterLists<rank128>(x, radius, pr, 96);
    }
}


template<class rankType>
void Foam::neighbourSearch::filterLists
(
    const vectorField& x,
    const scalarField& radius,
    const rankType* __restrict__ pr,
    const int imageRankShift
)
{
    const label nChunks = chunks_.size();
    const label dim = dim_;
    const labelList& order = order_;
    // raw pointers, so that the stores of the loop (bytes among them) do
    // not make the compiler load the fields' addresses again at each entry
    const point* __restrict__ xp = x.cdata();
    const scalar* __restrict__ rp = radius.cdata();
    const imageTransform* __restrict__ images = images_.cdata();

    label nPairs = 0;
    #pragma omp parallel
    {
        // a thread's buffers
        std::vector<rankType> rank, movedRank;
        std::vector<label> movedEntry;
        std::vector<unsigned char> reach;

        #pragma omp for schedule(dynamic, 1) reduction(+:nPairs)
        for (label c = 0; c < nChunks; ++c)
        {
            chunk& ch = chunks_[c];
            label* __restrict__ all = ch.entries.data();

            for (label k = ch.begin; k < ch.end; ++k)
            {
                const label local = k - ch.begin;
                const label i = order[k];
                label* __restrict__ e = all + ch.offsets[local];
                const label m = ch.offsets[local + 1] - ch.offsets[local];
                const label nIn = ch.count[local];
                if (label(rank.size()) < m)
                {
                    rank.resize(2*m);
                    movedRank.resize(2*m);
                    movedEntry.resize(2*m);
                    reach.resize(2*m);
                }
                rankType* __restrict__ s = rank.data();
                unsigned char* __restrict__ within = reach.data();

                // Each entry within max(R_I, R_J), tested as build() tests
                // it, and its rank
                const point xi = xp[i];
                const scalar Ri = rp[i];
                label nKept = 0, nKeptFirst = 0;
                for (label q = 0; q < m; ++q)
                {
                    const label entry = e[q];
                    const label j = index(entry);
                    const label imagei = image(entry);
                    const point p = imagei == 0 ? xp[j] : images[imagei].apply(xp[j]);
                    const scalar dx = p.x() - xi.x();
                    scalar r2 = dx*dx;
                    if (dim > 1)
                    {
                        const scalar dy = p.y() - xi.y();
                        r2 += dy*dy;
                    }
                    if (dim > 2)
                    {
                        const scalar dz = p.z() - xi.z();
                        r2 += dz*dz;
                    }
                    const scalar R = max(Ri, rp[j]);
                    const bool in = (entry != i && r2 < R*R);
                    within[q] = in;
                    nKept += in;
                    nKeptFirst += in & (q < nIn);
                    // the order of a fresh build: by image (build() visits
                    // them in turn), then along the tree (Morton key, ties
                    // by id: the order of the leaves and within each)
                    s[q] = (rankType(imagei) << imageRankShift) | pr[j];
                }

                // The neighbours first (those of the last filter, in its
                // order, then those that came into reach), the others after
                // them in no order
                if (nKeptFirst != nIn || nKept != nIn)
                {
                    rankType* __restrict__ ts = movedRank.data();
                    label* __restrict__ te = movedEntry.data();
                    label a = 0, b = nKept;
                    for (label q = 0; q < m; ++q)
                    {
                        const label to = within[q] ? a : b;
                        ts[to] = s[q];
                        te[to] = e[q];
                        a += within[q];
                        b += !within[q];
                    }
                    std::memcpy(e, te, m*sizeof(label));
                    std::memcpy(s, ts, nKept*sizeof(rankType));
                }

                // The neighbours sorted by insertion, in place: from the
                // order of the last filter, which the particles' small moves
                // change little
                for (label q = 1; q < nKept; ++q)
                {
                    if (s[q] < s[q - 1])
                    {
                        const rankType t = s[q];
                        const label te = e[q];
                        label p = q;
                        do
                        {
                            s[p] = s[p - 1];
                            e[p] = e[p - 1];
                            --p;
                        } while (p > 0 && t < s[p - 1]);
                        s[p] = t;
                        e[p] = te;
                    }
                }
                ch.count[local] = nKept;
                nPairs += nKept;
            }
        }
    }
    nPairs_ = nPairs;
}


void Foam::neighbourSearch::renumber(const labelUList& oldToNew)
{
    const label n = order_.size();
    #pragma omp parallel for schedule(static)
    for (label k = 0; k < n; ++k)
    {
        order_[k] = oldToNew[order_[k]];
    }
    const label nChunks = chunks_.size();
    #pragma omp parallel for schedule(dynamic, 1)
    for (label c = 0; c < nChunks; ++c)
    {
        for (label& e : chunks_[c].entries)
        {
            e = oldToNew[index(e)] | (image(e) << imageShift);
        }
    }
}


void Foam::neighbourSearch::removePoints(const labelUList& oldToNew)
{
    if (!kept_)
    {
        FatalErrorInFunction
            << "No kept lists to remove points from" << exit(FatalError);
    }

    // The kept lists of the points that stay, chunk by chunk, each in its
    // order (the neighbours of the last filter first)
    const label nChunks = chunks_.size();
    labelList nStay(nChunks, Zero);
    #pragma omp parallel for schedule(dynamic, 1)
    for (label c = 0; c < nChunks; ++c)
    {
        chunk& ch = chunks_[c];
        DynamicList<label> entries(ch.entries.size());
        DynamicList<label> offsets(ch.end - ch.begin + 1);
        DynamicList<label> count(ch.end - ch.begin);
        offsets.append(0);
        for (label k = ch.begin; k < ch.end; ++k)
        {
            if (oldToNew[order_[k]] < 0)
            {
                continue;
            }
            const label local = k - ch.begin;
            const label first = ch.offsets[local];
            label nIn = 0;
            for (label q = first; q < ch.offsets[local + 1]; ++q)
            {
                const label e = ch.entries[q];
                const label j = oldToNew[index(e)];
                if (j >= 0)
                {
                    entries.append(j | (image(e) << imageShift));
                    nIn += (q - first < ch.count[local]);
                }
            }
            offsets.append(entries.size());
            count.append(nIn);
        }
        nStay[c] = count.size();
        ch.entries = entries;
        ch.offsets = offsets;
        ch.count = count;
    }

    // The tree order of the points that stay, and the chunks' ranges in it
    label nNew = 0;
    forAll(order_, k)
    {
        const label p = oldToNew[order_[k]];
        if (p >= 0)
        {
            order_[nNew++] = p;
        }
    }
    order_.setSize(nNew);
    label begin = 0;
    forAll(chunks_, c)
    {
        chunks_[c].begin = begin;
        begin += nStay[c];
        chunks_[c].end = begin;
    }
    nodes_.clear();
    leaves_.clear();
    nPairs_ = 0;
}


size_t Foam::neighbourSearch::byteSize() const
{
    size_t bytes = order_.size()*sizeof(label) + nodes_.capacity()*sizeof(node)
        + leaves_.capacity()*sizeof(label);
    forAll(chunks_, c)
    {
        bytes += chunks_[c].offsets.size()*sizeof(label)
            + chunks_[c].count.size()*sizeof(label)
            + chunks_[c].entries.size()*sizeof(label);
    }
    return bytes;
}


// ************************************************************************* //
