/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphWalls.H"
#include "SubField.H"
#include "polyMesh.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphWalls::sphWalls
(
    const dictionary& dict,
    const label dim,
    const polyMesh* meshPtr
)
:
    walls_()
{
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << e.keyword() << "' in " << dict.name()
                << " is not a wall: every entry should be a dictionary"
                << " { type ...; }" << nl << exit(FatalIOError);
        }
        walls_.append(sphWall::New(e.keyword(), e.dict(), dim, meshPtr));
    }
    if (meshPtr)
    {
        checkOpenEnds(dict, meshPtr->bounds(), dim);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::sphWalls::onOrBehind
(
    const sphWall& wall,
    const point& p,
    const scalar tol
)
{
    if (wall.isMirror() || wall.ghostMirror())
    {
        return mirrorDistance(wall, p) < tol;
    }
    DynamicList<sphWall::contact> near;
    wall.contacts(vectorField(1, p), scalarField(1, tol), near);
    for (const sphWall::contact& c : near)
    {
        if (c.distance < tol)
        {
            return true;
        }
    }
    return false;
}


void Foam::sphWalls::checkOpenEnds
(
    const dictionary& dict,
    const boundBox& meshBounds,
    const label dim
) const
{
    // An open wall (a polyline) is one-sided: an end inside the fluid lets
    // the fluid flow round it, where the side of the wall is not defined
    // and the gamma correction of the particles there is wrong (negative
    // densities, NaN).  Each end must lie on the mesh's edge or beyond, on
    // or behind another wall, or on the rest of the wall itself.
    const scalar tol = 1e-6*meshBounds.mag();
    forAll(walls_, w)
    {
        const List<point> ends(walls_[w].openEnds());
        forAll(ends, e)
        {
            const point& p = ends[e];
            bool closed = walls_[w].closesOwnEnd(e, tol);
            for (direction k = 0; k < dim && !closed; ++k)
            {
                closed =
                    p[k] <= meshBounds.min()[k] + tol
                 || p[k] >= meshBounds.max()[k] - tol;
            }
            forAll(walls_, v)
            {
                if (v != w && !closed)
                {
                    closed = onOrBehind(walls_[v], p, tol);
                }
            }
            if (!closed)
            {
                const word& name = walls_[w].name();
                FatalIOErrorInFunction(dict.subDict(name))
                    << "Wall '" << name << "' (" << dict.name() << "): the "
                    << (e == 0 ? "first" : "last") << " of its 'points', "
                    << p << ", is an open end: inside the mesh (bounds "
                    << meshBounds << "), and on or behind no other wall, so"
                    << " the fluid can flow round it to the back of the wall"
                    << " (a gap), where the wall's side is not defined" << nl
                    << "    End the polyline on the mesh's edge or on another"
                    << " wall (within " << tol << "), or make it a closed"
                    << " polygon" << nl << exit(FatalIOError);
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sphWalls::mirrorDistance
(
    const sphWall& wall,
    const point& p
)
{
    if (wall.isMirror())
    {
        const Pair<vector> plane(wall.mirrorPlane());
        return (p - plane.first()) & plane.second();
    }
    point g;
    tensor J;
    scalar y;
    wall.mirror(p, g, J, y);
    return y;
}


bool Foam::sphWalls::hasBoundaryParticles() const
{
    for (const sphWall& w : walls_)
    {
        if (w.boundaryParticles()) return true;
    }
    return false;
}


void Foam::sphWalls::build
(
    const vectorField& x,
    const scalarField& reach,
    wallContacts& result,
    const labelUList& wallOf
) const
{
    const label n = x.size();
    result.clear(n);
    if (walls_.empty())
    {
        return;
    }

    // The boundary particles of walls (wallOf >= 0) are behind their wall
    // by design: they have no contacts
    const bool masked = wallOf.size() == n && n > 0;

    // Contacts of every wall, in blocks of particles (in parallel; a fixed
    // number of blocks, so the result does not depend on the threads), in
    // wall order and particle order within a block
    const label nBlocks = min(n, label(64));
    List<DynamicList<sphWall::contact>> blockContacts(nBlocks);
    List<DynamicList<label>> blockWall(nBlocks);
    #pragma omp parallel for schedule(dynamic, 1)
    for (label b = 0; b < nBlocks; ++b)
    {
        const label begin = (n*b)/nBlocks;
        const label end = (n*(b + 1))/nBlocks;
        const SubField<vector> xb(x, end - begin, begin);
        const SubField<scalar> rb(reach, end - begin, begin);
        forAll(walls_, w)
        {
            const label start = blockContacts[b].size();
            walls_[w].contacts(xb, rb, blockContacts[b]);
            if (masked)
            {
                label keep = start;
                for (label c = start; c < blockContacts[b].size(); ++c)
                {
                    if (wallOf[begin + blockContacts[b][c].particle] < 0)
                    {
                        blockContacts[b][keep++] = blockContacts[b][c];
                    }
                }
                blockContacts[b].setSize(keep);
            }
            for (label c = start; c < blockContacts[b].size(); ++c)
            {
                blockContacts[b][c].particle += begin;
                blockWall[b].append(w);
            }
        }
    }
    DynamicList<sphWall::contact> all;
    DynamicList<label> wallOfContact;
    for (label b = 0; b < nBlocks; ++b)
    {
        all.append(blockContacts[b]);
        wallOfContact.append(blockWall[b]);
    }

    // Stable counting sort by particle
    labelList& offsets = result.offsets;
    for (const sphWall::contact& c : all)
    {
        ++offsets[c.particle + 1];
    }
    for (label i = 0; i < n; ++i)
    {
        offsets[i + 1] += offsets[i];
    }
    const label nContacts = all.size();
    result.distance.setSize(nContacts);
    result.normal.setSize(nContacts);
    result.wall.setSize(nContacts);
    result.barrierOnly.setSize(nContacts);
    labelList fill(SubList<label>(offsets, n));
    forAll(all, c)
    {
        const label slot = fill[all[c].particle]++;
        result.distance[slot] = all[c].distance;
        result.normal[slot] = all[c].normal;
        result.wall[slot] = wallOfContact[c];
        result.barrierOnly[slot] = walls_[wallOfContact[c]].boundaryParticles();
    }
}


Foam::List<Foam::Pair<Foam::vector>> Foam::sphWalls::mirrors() const
{
    List<Pair<vector>> result;
    for (const sphWall& w : walls_)
    {
        if (w.isMirror())
        {
            result.append(w.mirrorPlane());
        }
    }
    return result;
}


Foam::labelList Foam::sphWalls::ghostMirrorWalls() const
{
    DynamicList<label> result;
    forAll(walls_, w)
    {
        if (walls_[w].ghostMirror())
        {
            result.append(w);
        }
    }
    return labelList(std::move(result));
}


void Foam::sphWalls::buildGhosts
(
    const vectorField& x,
    const scalarField& reach,
    const labelUList& ids,
    sphGhosts& ghosts,
    DynamicList<label>& ghostIds,
    const label idBase0
) const
{
    const label n = x.size();
    ghosts.clear(n);
    ghostIds.clear();

    const labelList mirrorWalls(ghostMirrorWalls());
    if (mirrorWalls.empty())
    {
        return;
    }

    label idBase = idBase0;
    if (idBase < 0)
    {
        idBase = 0;
        forAll(ids, i) idBase = max(idBase, ids[i] + 1);
    }
    const scalar maxReach = max(reach);
    const label nW = mirrorWalls.size();
    const label nPairs = nW*(nW - 1)/2;
    // Two images of the images closer than this (relative to the reach)
    // are one: the mirrors commute
    constexpr scalar commuteTolerance = 1e-9;

    // In parallel blocks of particles, joined in order
    const label nBlocks = min(n, label(64));
    List<DynamicList<point>> bPos(nBlocks);
    List<DynamicList<label>> bParent(nBlocks), bIds(nBlocks);
    List<DynamicList<tensor>> bJac(nBlocks);
    List<DynamicList<label>> bMirror(nBlocks);
    #pragma omp parallel for schedule(dynamic, 1)
    for (label b = 0; b < nBlocks; ++b)
    {
        const label begin = (n*b)/nBlocks;
        const label end = (n*(b + 1))/nBlocks;
        // Each wall's image of the particle, and whether it is in reach
        List<point> g(nW);
        List<tensor> J(nW);
        boolList near(nW);
        for (label i = begin; i < end; ++i)
        {
            forAll(mirrorWalls, k)
            {
                scalar y;
                walls_[mirrorWalls[k]].mirror(x[i], g[k], J[k], y);
                near[k] = y >= 0 && y < maxReach;
                if (near[k])
                {
                    bPos[b].append(g[k]);
                    bParent[b].append(i);
                    bJac[b].append(J[k]);
                    bIds[b].append(idBase + ids[i]*nW + k);
                    bMirror[b].append(k);
                }
            }

            // In the corner of two walls whose mirrors commute (two
            // perpendicular planes; a circle and a plane through its
            // centre) the images of the images close the mirrored system:
            // G_l(G_k(x)) = G_k(G_l(x)), once, with the Jacobian
            // dG_l/dx(G_k x) dG_k/dx(x).  Without it a particle in a
            // right-angled corner missed 5-7% of its density and was
            // pulled into the corner (Wendland C2, hRatio 1.3-1.6).  Walls
            // at other angles do not commute: their corner has no exact
            // image system, and it is left with the single images
            label pairk = 0;
            for (label k = 0; k < nW; ++k)
            {
                for (label l = k + 1; l < nW; ++l, ++pairk)
                {
                    if (!near[k] || !near[l])
                    {
                        continue;
                    }
                    point gkl, glk;
                    tensor Jkl, Jlk;
                    scalar ykl, ylk;
                    walls_[mirrorWalls[l]].mirror(g[k], gkl, Jkl, ykl);
                    walls_[mirrorWalls[k]].mirror(g[l], glk, Jlk, ylk);
                    if (mag(gkl - glk) > commuteTolerance*maxReach)
                    {
                        continue;
                    }
                    bPos[b].append(gkl);
                    bParent[b].append(i);
                    bJac[b].append(Jkl & J[k]);
                    bIds[b].append(idBase*(1 + nW) + ids[i]*nPairs + pairk);
                    bMirror[b].append(nW + pairk);
                }
            }
        }
    }
    DynamicList<point> pos;
    DynamicList<label> parent;
    DynamicList<tensor> jac;
    DynamicList<label> mirror;
    for (label b = 0; b < nBlocks; ++b)
    {
        mirror.append(bMirror[b]);
        pos.append(bPos[b]);
        parent.append(bParent[b]);
        jac.append(bJac[b]);
        ghostIds.append(bIds[b]);
    }
    for (const label p : parent)
    {
        ++ghosts.offsets[p + 1];
    }
    for (label i = 0; i < n; ++i)
    {
        ghosts.offsets[i + 1] += ghosts.offsets[i];
    }
    ghosts.position = pointField(std::move(pos));
    ghosts.parent.transfer(parent);
    ghosts.jacobian = tensorField(std::move(jac));
    ghosts.mirror.transfer(mirror);
}


void Foam::sphWalls::moveGhosts
(
    const vectorField& x,
    sphGhosts& ghosts
) const
{
    const labelList mirrorWalls(ghostMirrorWalls());
    const label nW = mirrorWalls.size();

    // The pair (k, l) of each corner index, as buildGhosts counts them
    List<Pair<label>> pairs;
    for (label k = 0; k < nW; ++k)
    {
        for (label l = k + 1; l < nW; ++l)
        {
            pairs.append(Pair<label>(k, l));
        }
    }

    // The same calls as buildGhosts makes, so the same bits
    const label ng = ghosts.size();
    #pragma omp parallel for schedule(static)
    for (label g = 0; g < ng; ++g)
    {
        const point& xp = x[ghosts.parent[g]];
        const label code = ghosts.mirror[g];
        scalar y;
        if (code < nW)
        {
            walls_[mirrorWalls[code]].mirror
            (
                xp, ghosts.position[g], ghosts.jacobian[g], y
            );
        }
        else
        {
            const Pair<label>& kl = pairs[code - nW];
            point gk;
            tensor Jk, Jkl;
            walls_[mirrorWalls[kl.first()]].mirror(xp, gk, Jk, y);
            walls_[mirrorWalls[kl.second()]].mirror
            (
                gk, ghosts.position[g], Jkl, y
            );
            ghosts.jacobian[g] = Jkl & Jk;
        }
    }
}


bool Foam::sphWalls::ghostsHeld
(
    const vectorField& x,
    const UList<scalar>& move,
    const sphGhosts& ghosts,
    const scalar reach,
    const scalar buildReach
) const
{
    const labelList mirrorWalls(ghostMirrorWalls());
    const label nW = mirrorWalls.size();
    if (nW == 0)
    {
        return true;
    }
    const label n = x.size();
    label nMissing = 0;
    #pragma omp parallel for schedule(static) reduction(+:nMissing)
    for (label i = 0; i < n; ++i)
    {
        // (the wall distances are 1-Lipschitz: a particle moved by d is
        // within d of its distance then)
        if ((reach + move[i])*(1 + 1e-9) <= buildReach)
        {
            continue;
        }
        label nNear = 0, nearWall = -1;
        for (label k = 0; k < nW; ++k)
        {
            point g;
            tensor J;
            scalar y;
            walls_[mirrorWalls[k]].mirror(x[i], g, J, y);
            // as buildGhosts tests it, with a rounding allowance
            if (y >= 0 && y < reach*(1 + 1e-9))
            {
                ++nNear;
                nearWall = k;
            }
        }
        bool held = nNear == 0;
        if (nNear == 1)
        {
            for (label g = ghosts.offsets[i]; g < ghosts.offsets[i + 1]; ++g)
            {
                held = held || ghosts.mirror[g] == nearWall;
            }
        }
        nMissing += !held;
    }
    return nMissing == 0;
}


Foam::label Foam::sphWalls::reflectBehindMirrors
(
    vectorField& x,
    vectorField& v,
    vectorField& a
) const
{
    label count = 0;
    forAll(walls_, w)
    {
        const sphWall& wall = walls_[w];
        const label n = x.size();
        if (wall.isMirror())
        {
            const Pair<vector> plane(wall.mirrorPlane());
            const vector& nw = plane.second();
            #pragma omp parallel for schedule(static) reduction(+:count)
            for (label i = 0; i < n; ++i)
            {
                const scalar y = (x[i] - plane.first()) & nw;
                if (y < 0)
                {
                    x[i] -= 2*y*nw;
                    v[i] -= 2*(v[i] & nw)*nw;
                    a[i] -= 2*(a[i] & nw)*nw;
                    ++count;
                }
            }
        }
        else if (wall.ghostMirror())
        {
            #pragma omp parallel for schedule(static) reduction(+:count)
            for (label i = 0; i < n; ++i)
            {
                point g;
                tensor J;
                scalar y;
                wall.mirror(x[i], g, J, y);
                if (y < 0)
                {
                    x[i] = g;
                    v[i] = J & v[i];
                    a[i] = J & a[i];
                    ++count;
                }
            }
        }
    }
    return count;
}


Foam::boolList Foam::sphWalls::outside(const vectorField& x) const
{
    boolList result(x.size(), false);
    const scalarField noReach(x.size(), Zero);
    forAll(walls_, w)
    {
        const sphWall& wall = walls_[w];
        if (wall.isMirror() || wall.ghostMirror())
        {
            forAll(x, i)
            {
                if (mirrorDistance(wall, x[i]) < 0) result[i] = true;
            }
        }
        else
        {
            // with no reach, the contacts are the points behind the wall
            DynamicList<sphWall::contact> behindWall;
            wall.contacts(x, noReach, behindWall);
            for (const sphWall::contact& c : behindWall)
            {
                if (c.distance < 0) result[c.particle] = true;
            }
        }
    }
    return result;
}


Foam::sphWalls::crossing Foam::sphWalls::behind
(
    const wallContacts& contacts,
    const vectorField& x,
    const labelUList& wallOf
) const
{
    crossing result;
    const bool masked = wallOf.size() == x.size() && x.size() > 0;
    forAll(walls_, w)
    {
        if (!walls_[w].isMirror() && !walls_[w].ghostMirror())
        {
            continue;
        }
        // in parallel: the count, and the deepest particle (the first of
        // equals, as a loop in order finds it)
        const label n = x.size();
        label count = 0;
        label worst = -1;
        scalar worstY = 0;
        #pragma omp parallel reduction(+:count)
        {
            label myWorst = -1;
            scalar myY = 0;
            #pragma omp for schedule(static) nowait
            for (label i = 0; i < n; ++i)
            {
                if (masked && wallOf[i] >= 0)
                {
                    continue;   // a wall's boundary particle, behind by design
                }
                const scalar y = mirrorDistance(walls_[w], x[i]);
                if (y < 0)
                {
                    ++count;
                    if (myWorst < 0 || y < myY)
                    {
                        myWorst = i;
                        myY = y;
                    }
                }
            }
            #pragma omp critical(sphWallsBehind)
            if
            (
                myWorst >= 0
             && (
                    worst < 0 || myY < worstY
                 || (myY == worstY && myWorst < worst)
                )
            )
            {
                worst = myWorst;
                worstY = myY;
            }
        }
        result.count += count;
        if (worst >= 0 && (result.particle < 0 || worstY < result.distance))
        {
            result.particle = worst;
            result.wall = w;
            result.distance = worstY;
        }
    }
    const label n = contacts.offsets.size() - 1;
    for (label i = 0; i < n; ++i)
    {
        bool counted = false;
        for (label c = contacts.offsets[i]; c < contacts.offsets[i + 1]; ++c)
        {
            if (contacts.distance[c] < 0)
            {
                if (!counted)
                {
                    ++result.count;
                    counted = true;
                }
                if (result.particle < 0 || contacts.distance[c] < result.distance)
                {
                    result.particle = i;
                    result.wall = contacts.wall[c];
                    result.distance = contacts.distance[c];
                }
            }
        }
    }
    return result;
}


// ************************************************************************* //
