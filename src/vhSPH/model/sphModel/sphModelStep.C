/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    sphModel::step and its parts, in the order of a step (see sphModel.H).

\*---------------------------------------------------------------------------*/

#include "sphModel.H"
#include "particleRelations.H"
#include "mortonOrder.H"
#include "finiteValues.H"
#include "scopedTimer.H"
#include "PstreamReduceOps.H"
#include "SubField.H"
#include "ListListOps.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::sphModel::step(const scalar dt)
{
    // Bed friction: half a step of its exact decay before the Hamiltonian
    // step and half after it (Strang splitting, sphFriction)
    const bool friction = friction_->active();
    scalar frictionLoss = 0;
    {
        scopedTimer timer(times_.integration);
        reorderParticles();
        if (friction)
        {
            scopedTimer frictionTimer(times_.friction);
            frictionLoss = applyFriction(0.5*dt);
        }
        kickAndDrift(dt);
        if (!applyBoundaries())
        {
            return false;
        }
        predictDensity(dt);
        predictVelocity(dt);
    }
    {
        scopedTimer timer(times_.search);
        buildLists();
    }
    {
        scopedTimer timer(times_.density);
        solveDensity();
    }
    const scalar rateOld = dissipationRate_;
    {
        // Forces at the new positions, with the predicted velocity
        scopedTimer timer(times_.forces);
        cloud_.densityRateOld = cloud_.densityRate;
        lastDeltaT_ = dt;
        computeAccelerations(cloud_.velocity);
    }
    {
        scopedTimer timer(times_.integration);
        kick(dt);
        dissipated_ += 0.5*dt*(rateOld + dissipationRate_);
        if (friction)
        {
            scopedTimer frictionTimer(times_.friction);
            frictionLoss += applyFriction(0.5*dt);
            const scalar work = returnReduce(frictionLoss, sumOp<scalar>());
            frictionWork_ += work;
            dissipated_ += work;
        }
        cloud_.clearHalo();
        collectStatistics();
    }
    ++stepIndex_;
    times_.steps += 1;
    times_.iterations += stats_.density.totalIterations;
    times_.particleSteps += cloud_.nLocal();
    return true;
}


void Foam::sphModel::distribute(const bool rebalance)
{
    if (!parallel_)
    {
        return;
    }
    cloud_.clearHalo();
    bool balanced = false;
    if (rebalance || sphPartition::imbalance(cloud_.nLocal()) > maxImbalance_)
    {
        partition_.balance(cloud_);
        ++stats_.nRebalanced;
        balanced = true;
    }
    // With kept lists, a particle that left its rank's region moves when
    // the lists are built again (buildLists): any rank's particles may be
    // anywhere, the halo finds their neighbours.  The same on every rank
    // (search_.kept() is)
    if (!balanced && keepsLists() && search_.kept())
    {
        migrationDue_ = true;
        stats_.nMigrated = 0;
        stats_.imbalance = sphPartition::imbalance(cloud_.nLocal());
        return;
    }
    migrateParticles();
}


void Foam::sphModel::migrateParticles()
{
    migrationDue_ = false;
    // Every particle on exactly one rank after the move: the count and the
    // sum of the ids are those before it, else the ids lost or doubled, by
    // name
    const labelList idsBefore(SubList<label>(cloud_.id, cloud_.nLocal()));
    const label nBefore = returnReduce(idsBefore.size(), sumOp<label>());
    scalar idSum = 0;
    for (const label id : idsBefore) idSum += id;
    const scalar idSumBefore = returnReduce(idSum, sumOp<scalar>());

    stats_.nMigrated = returnReduce(partition_.migrate(cloud_), sumOp<label>());
    times_.migrated += stats_.nMigrated;
    stats_.imbalance = sphPartition::imbalance(cloud_.nLocal());

    idSum = 0;
    for (label i = 0; i < cloud_.nLocal(); ++i) idSum += cloud_.id[i];
    if
    (
        returnReduce(cloud_.nLocal(), sumOp<label>()) != nBefore
     || returnReduce(idSum, sumOp<scalar>()) != idSumBefore
    )
    {
        List<labelList> before(Pstream::nProcs()), after(Pstream::nProcs());
        before[Pstream::myProcNo()] = idsBefore;
        after[Pstream::myProcNo()] = SubList<label>(cloud_.id, cloud_.nLocal());
        Pstream::gatherList(before);
        Pstream::gatherList(after);
        Pstream::scatterList(before);
        Pstream::scatterList(after);
        labelList a(ListListOps::combine<labelList>(before, accessOp<labelList>()));
        labelList b(ListListOps::combine<labelList>(after, accessOp<labelList>()));
        Foam::sort(a);
        Foam::sort(b);
        DynamicList<label> lost, doubled;
        label i = 0, j = 0;
        while (i < a.size() || j < b.size())
        {
            if (j < b.size() && j + 1 < b.size() && b[j] == b[j + 1])
            {
                doubled.append(b[j]);
            }
            if (i < a.size() && (j >= b.size() || a[i] < b[j]))
            {
                lost.append(a[i++]);
            }
            else if (j < b.size() && (i >= a.size() || b[j] < a[i]))
            {
                ++j;
            }
            else
            {
                ++i;
                ++j;
            }
        }
        FatalErrorInFunction
            << "Moving particles between the ranks lost or doubled some: "
            << nBefore << " particles before, "
            << returnReduce(cloud_.nLocal(), sumOp<label>()) << " after;"
            << " lost ids " << flatOutput(SubList<label>(lost, min(lost.size(), label(20))))
            << ", doubled ids " << flatOutput(SubList<label>(doubled, min(doubled.size(), label(20))))
            << nl << exit(FatalError);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sphModel::reorderParticles()
{
    const label n = cloud_.nLocal();
    // Now and then, store the particles along a Morton (Z-order) curve, so
    // that neighbours are near in memory.  Results do not depend on it: the
    // tree and the order of every sum over neighbours follow from positions
    // and ids alone.
    if (parallel_ && keepsLists())
    {
        return;     // at the builds of the lists (buildLists)
    }
    if (reorderInterval_ > 0 && stepIndex_ % reorderInterval_ == 0 && n > 1)
    {
        labelList order;
        mortonOrder(cloud_.position, cloud_.id, dim_, order);
        const bool keep =
            search_.kept()
         && (listReuse_.sameParticles(cloud_.id) || dropRemovedParticles());
        cloud_.reorder(order);
        if (keep)
        {
            renumberLists(order);
        }
    }
}


void Foam::sphModel::renumberLists(const labelUList& order)
{
    // The points of the search: particle i is old particle order[i], the
    // ghosts follow their particles
    const labelList newToOld(selectGhosts(order));
    labelList oldToNew(newToOld.size());
    forAll(newToOld, p)
    {
        oldToNew[newToOld[p]] = p;
    }
    listReuse_.renumber(newToOld, cloud_.id);
    search_.renumber(oldToNew);
}


Foam::labelList Foam::sphModel::selectGhosts(const labelUList& particles)
{
    const label nOld = ghosts_.nReal;
    const label n = particles.size();
    label ng = 0;
    for (const label p : particles)
    {
        ng += ghosts_.offsets[p + 1] - ghosts_.offsets[p];
    }
    labelList newToOld(n + ng);
    sphGhosts ghosts;
    ghosts.clear(n);
    ghosts.position.setSize(ng);
    ghosts.parent.setSize(ng);
    ghosts.jacobian.setSize(ng);
    ghosts.mirror.setSize(ng);
    DynamicList<label> ghostIds(ng);
    label g = 0;
    for (label i = 0; i < n; ++i)
    {
        const label p = particles[i];
        newToOld[i] = p;
        for (label go = ghosts_.offsets[p]; go < ghosts_.offsets[p + 1]; ++go)
        {
            ghosts.position[g] = ghosts_.position[go];
            ghosts.parent[g] = i;
            ghosts.jacobian[g] = ghosts_.jacobian[go];
            ghosts.mirror[g] = ghosts_.mirror[go];
            ghostIds.append(ghostIds_[go]);
            newToOld[n + g] = nOld + go;
            ++g;
        }
        ghosts.offsets[i + 1] = g;
    }
    ghosts_ = ghosts;
    ghostIds_.transfer(ghostIds);
    return newToOld;
}


void Foam::sphModel::kickAndDrift(const scalar dt)
{
    const label n = cloud_.nLocal();
    vector* __restrict__ vh = cloud_.halfStepVelocity.data();
    vector* __restrict__ x = cloud_.position.data();
    const vector* __restrict__ v = cloud_.velocity.cdata();
    const vector* __restrict__ a = cloud_.acceleration.cdata();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        vh[i] = v[i] + (0.5*dt)*a[i];       // (59, 61)
        x[i] += dt*vh[i];                   // (60)
    }
}


bool Foam::sphModel::applyBoundaries()
{
    const label n = cloud_.nLocal();
    vectorField& vHalf = cloud_.halfStepVelocity;

    // A particle behind a mirror wall has swapped places with its image:
    // put it back (x -> G(x), v -> dG/dx v), which leaves the mirrored
    // system as it was; the old acceleration goes with it (the predicted
    // velocity uses it)
    stats_.nMirrorSwaps =
        walls_.reflectBehindMirrors(cloud_.position, vHalf, cloud_.acceleration);

    // Particles behind a gamma wall, when crossings are only reported: put
    // them back (reflected in the wall), counted, so the run can go on.  A
    // particle behind a polygon is behind every edge's line: it is put back
    // across the wall's nearest edge only (reflecting it in each edge in
    // turn threw it across the domain), once for each wall it is behind
    stats_.nReflected = 0;
    stats_.reflected = sphWalls::crossing();
    if (reflectCrossings_ && walls_.size())
    {
        wallContacts behindOnly;
        walls_.build
        (
            SubField<vector>(cloud_.position, n), scalarField(n, Zero),
            behindOnly, SubList<label>(cloud_.wallOf, n)
        );
        for (label i = 0; i < n; ++i)
        {
            const label begin = behindOnly.offsets[i];
            const label end = behindOnly.offsets[i + 1];
            bool counted = false;
            for (label c = begin; c < end; ++c)
            {
                // the nearest contact behind this contact's wall
                const label w = behindOnly.wall[c];
                label nearest = -1;
                for (label k = begin; k < end; ++k)
                {
                    if
                    (
                        behindOnly.wall[k] == w && behindOnly.distance[k] < 0
                     && (nearest < 0 || behindOnly.distance[k] > behindOnly.distance[nearest])
                    )
                    {
                        nearest = k;
                    }
                }
                if (nearest != c)
                {
                    continue;
                }
                const scalar y = behindOnly.distance[c];
                const vector& nw = behindOnly.normal[c];
                if (stats_.reflected.particle < 0 || y < stats_.reflected.distance)
                {
                    stats_.reflected.particle = i;
                    stats_.reflected.wall = w;
                    stats_.reflected.distance = y;
                }
                cloud_.position[i] -= 2*y*nw;
                vHalf[i] -= 2*min(vHalf[i] & nw, scalar(0))*nw;
                if (!counted)
                {
                    ++stats_.nReflected;
                    counted = true;
                }
            }
        }
        stats_.reflected.count = stats_.nReflected;
    }
    if (periodic_.any())
    {
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            periodic_.wrapPoint(cloud_.position[i]);
        }
    }

    // A particle out of the domain (or not finite): stop here
    stats_.outside = -1;
    if (domain_.valid())
    {
        label first = n;
        #pragma omp parallel for schedule(static) reduction(min:first)
        for (label i = 0; i < n; ++i)
        {
            const point& p = cloud_.position[i];
            if (!isFiniteValue(p) || !domain_.contains(p))
            {
                first = min(first, i);
            }
        }
        if (first < n)
        {
            stats_.outside = first;
        }
    }
    // every rank stops when one has a particle out
    return !returnReduce(stats_.outside >= 0, orOp<bool>());
}


void Foam::sphModel::predictDensity(const scalar dt)
{
    if (!densityControls_.variableH)
    {
        return;
    }
    scalarField& rho = cloud_.density;
    scalarField& h = cloud_.smoothingLength;
    const scalarField& m = cloud_.mass;
    const scalar hd = cloud_.hConstantPerMass();
    const scalarField& rate = cloud_.densityRate;
    const scalarField& rateOld = cloud_.densityRateOld;
    const scalar ab2 = lastDeltaT_ > 0 ? 0.5*dt/lastDeltaT_ : 0;
    const scalar minH = densityControls_.minH;
    const scalar blend = densityControls_.minHBlend;
    const label n = cloud_.nLocal();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        // the rate at the half step: rhoDot + dt/2 d(rhoDot)/dt
        const scalar rateMid = rate[i] + ab2*(rate[i] - rateOld[i]);
        // (57), at most a factor e per step (the solution corrects the rest)
        rho[i] *= std::exp(min(max(dt*rateMid/rho[i], scalar(-1)), scalar(1)));
        h[i] = particleRelations::hFromDensity(hd*m[i], rho[i], dim_);
        // not below the floor (the lists' radius: a floored particle would
        // otherwise rebuild them every step); a NaN h stays NaN
        if (blend > 0)
        {
            scalar slope;
            h[i] = particleRelations::flooredH(h[i], minH, blend, slope);
        }
        else if (h[i] < minH)
        {
            h[i] = minH;
        }
    }
}


void Foam::sphModel::predictVelocity(const scalar dt)
{
    // v(n+1/2) + dt/2 a(n): the velocity of the forces of the step
    const label n = cloud_.nLocal();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        cloud_.velocity[i] =
            cloud_.halfStepVelocity[i] + (0.5*dt)*cloud_.acceleration[i];
    }
}


void Foam::sphModel::buildLists()
{
    const scalar factor =
        kernel_->supportRadius()
       *(densityControls_.variableH ? 1 + neighbourMargin_ : 1);
    ++times_.listUpdates;

    // Lists kept over steps (with a key box: the tree order is then that
    // of the positions alone), filtered while they still hold every pair
    // on every rank.  In parallel, the halo (the particles of other ranks
    // within reach, after the local ones) is then that of the build
    const bool keep = keepsLists();
    bool radiiSet = false;
    if (keep && search_.kept() && (!parallel_ || keptLocalParticles()))
    {
        if (parallel_)
        {
            makeHalo(factor, true);
        }
        setSearchRadii(factor);
        findContacts();
        radiiSet = true;
        if
        (
            returnReduce
            (
                listReuse_.sameParticles(cloud_.id) || dropRemovedParticles(),
                andOp<bool>()
            )
        )
        {
            walls_.moveGhosts(cloud_.position, ghosts_);
            const vectorField points(searchPositions());
            const scalarField radius(searchRadii(searchRadius_));
            // by the largest move, else (serial, no images) by the moves
            // relative to each other, the ghosts then checked apart
            bool relative = false;
            const label nL = cloud_.nLocal();
            if
            (
                listReuse_.covers
                (
                    points, radius, cloud_.id,
                    search_.images().size() == 1 ? dim_ : 0, &relative
                )
             && (
                    !relative
                 || walls_.ghostsHeld
                    (
                        SubField<vector>(cloud_.position, nL),
                        listReuse_.moves(SubList<point>(cloud_.position, nL))(),
                        ghosts_,
                        max(SubField<scalar>(searchRadius_, nL)),
                        listReuse_.maxBuildRadius()
                    )
                )
            )
            {
                search_.filter(points, radius, searchIds());
                return;
            }
        }
    }

    // Built: in parallel first the particles to their ranks (with kept
    // lists they move only now), now and then stored along the Morton
    // curve (memory locality only: the lists' order follows from positions
    // and ids alone), and the halo for the lists' radius
    ++times_.listBuilds;
    listReuse_.clear();
    if (parallel_)
    {
        cloud_.clearHalo();
        // the particle a warning of this step names, by its id
        const label reflectedId =
            stats_.reflected.particle >= 0
          ? cloud_.id[stats_.reflected.particle] : -1;
        if (migrationDue_)
        {
            migrateParticles();
        }
        if
        (
            keep && reorderInterval_ > 0 && cloud_.nLocal() > 1
         && stepIndex_ - lastReorder_ >= reorderInterval_
        )
        {
            labelList order;
            mortonOrder(cloud_.position, cloud_.id, dim_, order);
            cloud_.reorder(order);
            lastReorder_ = stepIndex_;
        }
        if (reflectedId >= 0)
        {
            // (-1 when it moved to another rank: the warning then names
            // none)
            stats_.reflected.particle = -1;
            for (label i = 0; i < cloud_.nLocal(); ++i)
            {
                if (cloud_.id[i] == reflectedId)
                {
                    stats_.reflected.particle = i;
                }
            }
        }
        makeHalo(factor*(keep ? 1 + neighbourSkin_ : 1), false);
        radiiSet = false;
    }
    if (!radiiSet)
    {
        setSearchRadii(factor);
        findContacts();
    }

    // Mirror ghosts of every particle: the search runs over the particles
    // (and the halo) and their ghosts, whose ids follow the largest id of
    // all ranks
    const label nL = cloud_.nLocal();
    label idBase = 0;
    for (label i = 0; i < nL; ++i) idBase = max(idBase, cloud_.id[i] + 1);
    reduce(idBase, maxOp<label>());

    if (keep)
    {
        // With the skin: the ghosts of the particles within the larger
        // reach, and the lists, kept
        const scalarField buildRadius((1 + neighbourSkin_)*searchRadius_);
        walls_.buildGhosts
        (
            cloud_.position, buildRadius, cloud_.id, ghosts_, ghostIds_, idBase
        );
        vectorField points(searchPositions());
        scalarField listRadius(searchRadii(buildRadius));
        const labelList ids(searchIds());
        search_.build(points, listRadius, ids);
        search_.keep(points, searchRadii(searchRadius_), ids);
        listReuse_.reset(points, listRadius, cloud_.id);
        keptNLocal_ = nL;
        return;
    }

    walls_.buildGhosts
    (
        cloud_.position, searchRadius_, cloud_.id, ghosts_, ghostIds_, idBase
    );
    if (ghosts_.empty())
    {
        search_.build(cloud_.position, searchRadius_, cloud_.id);
    }
    else
    {
        search_.build(searchPositions(), searchRadii(searchRadius_), searchIds());
    }
}


bool Foam::sphModel::dropRemovedParticles()
{
    if (parallel_ || !search_.kept() || !listReuse_.valid())
    {
        return false;
    }
    const labelList& built = listReuse_.ids();
    const label nB = built.size();
    const label n = cloud_.size();
    if (n >= nB || ghosts_.nReal != nB)
    {
        return false;
    }

    // The particles now among those of the build, in its order
    DynamicList<label> stay(n);
    for (label i = 0; i < nB && stay.size() < n; ++i)
    {
        if (built[i] == cloud_.id[stay.size()])
        {
            stay.append(i);
        }
    }
    label maxBuilt = -1, maxNow = -1;
    for (const label id : built) maxBuilt = max(maxBuilt, id);
    for (label i = 0; i < n; ++i) maxNow = max(maxNow, cloud_.id[i]);
    if (stay.size() != n || maxBuilt != maxNow)
    {
        return false;
    }

    // Their ghosts, and the search's points that stay
    labelList oldToNew(nB + ghosts_.size(), -1);
    const labelList newToOld(selectGhosts(stay));
    forAll(newToOld, p)
    {
        oldToNew[newToOld[p]] = p;
    }

    search_.removePoints(oldToNew);
    listReuse_.removePoints(oldToNew, cloud_.id);
    keptNLocal_ = n;
    ++times_.listTrims;
    return true;
}


void Foam::sphModel::findContacts()
{
    const label nL = cloud_.nLocal();
    walls_.build
    (
        SubField<vector>(cloud_.position, nL),
        SubField<scalar>(searchRadius_, nL),
        contacts_,
        SubList<label>(cloud_.wallOf, nL)
    );
}


void Foam::sphModel::makeHalo(const scalar factor, const bool reuse)
{
    cloud_.clearHalo();
    if (!reuse)
    {
        const label nL = cloud_.nLocal();
        const SubField<vector> xLocal(cloud_.position, nL);
        const scalarField radius(factor*SubField<scalar>(cloud_.smoothingLength, nL));
        sphGhosts localGhosts;
        DynamicList<label> localGhostIds;
        walls_.buildGhosts
        (
            xLocal, radius, SubList<label>(cloud_.id, nL), localGhosts,
            localGhostIds
        );
        halo_.build
        (
            xLocal, radius, search_.images(), localGhosts.position,
            localGhosts.parent, dim_
        );
    }
    halo_.exchange(cloud_, sphCloud::haloSearch, true);
}


void Foam::sphModel::setSearchRadii(const scalar factor)
{
    const label n = cloud_.size();
    searchRadius_.setSize(n);
    scalar maxRadius = 0;
    scalar* __restrict__ R = searchRadius_.data();
    const scalar* __restrict__ h = cloud_.smoothingLength.cdata();
    #pragma omp parallel for schedule(static) reduction(max:maxRadius)
    for (label i = 0; i < n; ++i)
    {
        R[i] = factor*h[i];
        maxRadius = max(maxRadius, R[i]);
    }
    reduce(maxRadius, maxOp<scalar>());

    for (direction k = 0; k < 3; ++k)
    {
        if (periodic_.length[k] > 0 && periodic_.length[k] <= maxRadius)
        {
            const dictionary& pd = dict_.subDict("periodic");
            FatalIOErrorInFunction(pd)
                << "Entry '" << word(k == 0 ? "x" : k == 1 ? "y" : "z")
                << "' of periodic in " << dict_.name() << ": the periodic"
                << " length " << periodic_.length[k] << " is not more than"
                << " the largest kernel radius " << maxRadius
                << " (2h(1 + neighbourMargin)); make the periodic box longer"
                << nl << exit(FatalIOError);
        }
    }
}


bool Foam::sphModel::keptLocalParticles() const
{
    const label nL = cloud_.nLocal();
    bool same = nL == keptNLocal_;
    if (same)
    {
        // the ids of the build's local particles come first in its ids
        same = listReuse_.sameLocalParticles(SubList<label>(cloud_.id, nL));
    }
    return returnReduce(same, andOp<bool>());
}


Foam::tmp<Foam::vectorField> Foam::sphModel::searchPositions() const
{
    const label n = cloud_.size();
    const label ng = ghosts_.size();
    tmp<vectorField> tpoints(new vectorField(n + ng));
    vectorField& points = tpoints.ref();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        points[i] = cloud_.position[i];
    }
    #pragma omp parallel for schedule(static)
    for (label g = 0; g < ng; ++g)
    {
        points[n + g] = ghosts_.position[g];
    }
    return tpoints;
}


Foam::tmp<Foam::scalarField> Foam::sphModel::searchRadii
(
    const scalarField& radius
) const
{
    const label n = cloud_.size();
    const label ng = ghosts_.size();
    tmp<scalarField> tr(new scalarField(n + ng));
    scalarField& r = tr.ref();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        r[i] = radius[i];
    }
    #pragma omp parallel for schedule(static)
    for (label g = 0; g < ng; ++g)
    {
        r[n + g] = radius[ghosts_.parent[g]];
    }
    return tr;
}


Foam::labelList Foam::sphModel::searchIds() const
{
    const label n = cloud_.size();
    const label ng = ghosts_.size();
    labelList ids(n + ng);
    for (label i = 0; i < n; ++i)
    {
        ids[i] = cloud_.id[i];
    }
    for (label g = 0; g < ng; ++g)
    {
        ids[n + g] = ghostIds_[g];
    }
    return ids;
}


void Foam::sphModel::solveDensity()
{
    stats_.nRebuilds = 0;
    for (label attempt = 0; ; ++attempt)
    {
        // dh/drho where the bed is seen over the kernel (its h-derivative)
        const bool bedOverKernel =
            bedSampling_.kernel() && !bed_->flat() && densityControls_.variableH;
        hSlope_.setSize(bedOverKernel ? cloud_.size() : 0);
        stats_.density = interactions_->solveDensity
        (
            cloud_, search_, ghosts_, contacts_, *wallCorrection_,
            densityControls_, hSlope_
        );

        // The buffers' densities (and h) are prescribed, not solved: the
        // reach that counts is that of their prescribed h (a buffer's
        // outer row, half its kernel empty, solved to an h beyond the
        // lists at every step and had them built and solved again)
        prescribeBufferDensities();
        stats_.density.nOutOfReach = 0;
        label firstOutOfReach = -1;
        const scalar support = kernel_->supportRadius();
        if (densityControls_.variableH)
        {
            for (label i = 0; i < cloud_.nLocal(); ++i)
            {
                if (support*cloud_.smoothingLength[i] > searchRadius_[i]*(1 + 1e-12))
                {
                    if (firstOutOfReach < 0) firstOutOfReach = i;
                    ++stats_.density.nOutOfReach;
                }
            }
        }
        const label nOutOfReach =
            returnReduce(stats_.density.nOutOfReach, sumOp<label>());
        if (nOutOfReach && attempt >= 3)
        {
            // Given up: these particles' kernels reach past their lists
            // (pairs missed).  Said the first times it happens
            static label nSaid = 0;
            if (nSaid < 10)
            {
                ++nSaid;
                string where;
                if (firstOutOfReach >= 0)
                {
                    const label i = firstOutOfReach;
                    OStringStream os;
                    os  << "; on this rank particle " << cloud_.id[i]
                        << " at " << cloud_.position[i] << ", 2h "
                        << support*cloud_.smoothingLength[i]
                        << " against its list radius " << searchRadius_[i];
                    where = os.str();
                }
                WarningInFunction
                    << nOutOfReach << " particle(s) still reach past their"
                    << " neighbour lists after " << attempt << " rebuilds in"
                    << " one step (h grew more than neighbourMargin "
                    << neighbourMargin_ << " of constant/sphProperties allows"
                    << " in each); their sums miss pairs this step"
                    << where.c_str()
                    << (nSaid == 10 ? " (not said again)" : "") << endl;
            }
        }
        if (nOutOfReach == 0 || attempt >= 3)
        {
            break;
        }
        // h grew past the lists: rebuild with the new h and continue
        buildLists();
        ++stats_.nRebuilds;
    }

    // What the forces need of the halo: its density, h and beta
    if (parallel_)
    {
        halo_.exchange(cloud_, sphCloud::haloForces, false);
    }

    eos_->correct(cloud_.density, cloud_.pressure, cloud_.soundSpeed);
}


void Foam::sphModel::prescribeBufferDensities()
{
    if (bufferDensity_.empty())
    {
        return;
    }
    scopedTimer timer(times_.openBoundaries);
    const label n = cloud_.nLocal();
    const label nb = bufferDensity_.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const label b = cloud_.bufferOf[i];
        if (b >= 0 && b < nb && bufferDensity_[b] > 0)
        {
            cloud_.density[i] = bufferDensity_[b];
            cloud_.smoothingLength[i] = particleRelations::hFromDensity
            (
                cloud_.hConstant(i), cloud_.density[i], dim_
            );
            cloud_.beta[i] = bufferBeta_[b];
        }
    }
}


void Foam::sphModel::holdBuffers()
{
    if (bufferDensity_.empty())
    {
        return;
    }
    scopedTimer timer(times_.openBoundaries);
    const label n = cloud_.nLocal();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (cloud_.bufferOf[i] >= 0)
        {
            cloud_.acceleration[i] = Zero;
            cloud_.densityRate[i] = 0;
        }
    }
}


void Foam::sphModel::holdWallParticles()
{
    if (!walls_.hasBoundaryParticles())
    {
        return;
    }
    const label n = cloud_.nLocal();
    for (label i = 0; i < n; ++i)
    {
        if (cloud_.wallOf[i] >= 0)
        {
            cloud_.velocity[i] = Zero;
            cloud_.halfStepVelocity[i] = Zero;
            cloud_.acceleration[i] = Zero;
            cloud_.densityRate[i] = 0;
        }
    }
}


void Foam::sphModel::evaluateBed(const bool forForces)
{
    const label n = cloud_.nLocal();
    if (!bed_->flat())
    {
        scopedTimer timer(times_.bed);
        bedGradient_.setSize(n);
        bedElevation_.setSize(n);
        if (!bedSampling_.kernel())
        {
            bed_->values(cloud_.position, n, bedElevation_, bedGradient_);
            bedQ_.clear();
            return;
        }

        // Over the kernel: b, grad b and db/dh (bedSampling; a particle's
        // own length l set to its h where it is 0: new, or reset), and the
        // bed's part of dE/drho_I per unit mass, g db/dh dh/drho, with the
        // halo's from their ranks
        scalarField& ell = cloud_.bedLength;
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            if (!(ell[i] > 0))
            {
                ell[i] = cloud_.smoothingLength[i];
            }
        }
        bedDbdh_.setSize(n);
        bedSampling_.sample
        (
            *bed_, cloud_.position, cloud_.smoothingLength, ell, n,
            bedElevation_, bedGradient_, bedDbdh_
        );
        if (!densityControls_.variableH || !forForces)
        {
            // constant h: no h-derivative; or the bed only (a restart's
            // energy), before the density solve that gives dh/drho
            bedQ_.clear();
            return;
        }
        bedQ_.setSize(cloud_.size());
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            bedQ_[i] = gBed_*bedDbdh_[i]*hSlope_[i];
        }
        if (parallel_)
        {
            halo_.fill(bedQ_, n);
        }
    }
}


void Foam::sphModel::bedAtParticles
(
    const sphCloud& cloud,
    const label n,
    UList<scalar>& b
) const
{
    // a particle whose length is not set yet sees the bed at its h
    scalarField ell(n);
    for (label i = 0; i < n; ++i)
    {
        ell[i] =
            cloud.bedLength[i] > 0 ? cloud.bedLength[i] : cloud.smoothingLength[i];
    }
    bedSampling_.sample(*bed_, cloud.position, cloud.smoothingLength, ell, n, b);
}


void Foam::sphModel::resetBedLengths()
{
    if (!bedSampling_.kernel())
    {
        return;     // the lengths are for the bed seen through the kernel
    }
    for (label i = 0; i < cloud_.nLocal(); ++i)
    {
        cloud_.bedLength[i] = 0;
    }
}


void Foam::sphModel::computeAccelerations(const vectorField& U)
{
    evaluateBed();

    // A pair viscosity goes in the loop of the internal forces
    const pairViscosity pairVisc = dissipation_->pairViscosityCoeffs();
    const scalar pairPower = interactions_->internalForces
    (
        cloud_, search_, ghosts_, contacts_, *wallCorrection_,
        cloud_.acceleration, cloud_.densityRate, bedQ_, pairVisc
    );

    dissipationRate_ =
        pairVisc.active()
      ? pairPower
      : dissipation_->addAcceleration
        (
            *interactions_, cloud_, search_, ghosts_, U, cloud_.acceleration,
            fillHalo_
        );
    reduce(dissipationRate_, sumOp<scalar>());      // a total over the ranks

    barrier_.addAcceleration(cloud_, contacts_, cloud_.acceleration);

    if (mag(bodyForce_) > 0)
    {
        vectorField& a = cloud_.acceleration;
        forAll(a, i)
        {
            a[i] += bodyForce_;
        }
    }

    // The bed: the potential sum m_I g b(x_I) gives F_I = -m_I g grad b
    if (!bed_->flat())
    {
        scopedTimer timer(times_.bed);
        vectorField& a = cloud_.acceleration;
        const label n = cloud_.nLocal();
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            a[i] -= gBed_*inPlane(bedGradient_[i]);
        }
    }

    holdBuffers();
    holdWallParticles();
}


void Foam::sphModel::kick(const scalar dt)
{
    const label n = cloud_.nLocal();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        cloud_.velocity[i] =
            cloud_.halfStepVelocity[i] + (0.5*dt)*cloud_.acceleration[i];
    }
}


Foam::scalar Foam::sphModel::applyFriction(const scalar tau)
{
    // One virtual call; the particle loop is the law's template
    return friction_->decay
    (
        cloud_, tau, gBed_, eos_->referenceDensity()
    );
}


void Foam::sphModel::collectStatistics()
{
    const label n = cloud_.nLocal();
    label minN = n ? labelMax : 0, maxN = 0;
    label sumNbrs = 0, sumIter = 0;
    #pragma omp parallel for schedule(static) reduction(min:minN) reduction(max:maxN) reduction(+:sumNbrs, sumIter)
    for (label i = 0; i < n; ++i)
    {
        const label nn = cloud_.nNeighbours[i];
        minN = min(minN, nn);
        maxN = max(maxN, nn);
        sumNbrs += nn;
        sumIter += cloud_.densityIterations[i];
    }
    if (parallel_)
    {
        reduce(minN, minOp<label>());
        reduce(maxN, maxOp<label>());
    }
    const label nAll = returnReduce(n, sumOp<label>());
    stats_.minNeighbours = minN;
    stats_.maxNeighbours = maxN;
    stats_.meanNeighbours = nAll ? scalar(returnReduce(sumNbrs, sumOp<label>()))/nAll : 0;
    stats_.meanIterations = nAll ? scalar(returnReduce(sumIter, sumOp<label>()))/nAll : 0;
    stats_.behindWall = walls_.behind
    (
        contacts_, SubField<vector>(cloud_.position, n),
        SubList<label>(cloud_.wallOf, n)
    );
}


// ************************************************************************* //
