/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphModel.H"
#include "finiteValues.H"
#include "sphDictionaryChecks.H"
#include "Pair.H"
#include "mortonOrder.H"
#include <chrono>
#include <algorithm>
#include <cstdint>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphModel, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Wall-clock seconds
inline double wallClock()
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now().time_since_epoch()
    ).count();
}

Foam::periodicBox readPeriodic
(
    const Foam::dictionary& dict,
    const Foam::boundBox& bounds,
    const Foam::label dim
)
{
    using namespace Foam;

    periodicBox box;
    if (!dict.found("periodic", keyType::LITERAL))
    {
        return box;
    }
    const dictionary& pd = sphDict::subDict(dict, "periodic");
    sphDict::checkKeywords(pd, {"x", "y", "z"});

    const wordList dirs({"x", "y", "z"});
    forAll(dirs, k)
    {
        if (!pd.found(dirs[k], keyType::LITERAL))
        {
            continue;
        }
        if (k >= dim)
        {
            FatalIOErrorInFunction(pd)
                << "Periodic direction '" << dirs[k] << "' in " << pd.name()
                << " is not a direction of motion (nDimensions "
                << dim << ")" << nl << exit(FatalIOError);
        }
        ITstream& is = pd.lookup(dirs[k], keyType::LITERAL);
        if (is.size() == 1)
        {
            box.length[k] = sphDict::getPositive(pd, dirs[k]);
            box.origin[k] = bounds.valid() ? bounds.min()[k] : 0;
        }
        else
        {
            const Pair<scalar> range(pd.get<Pair<scalar>>(dirs[k]));
            if (!(range.second() > range.first()))
            {
                sphDict::badValue
                (
                    pd, dirs[k], "a length or a range (min max) with max > min",
                    "(" + Foam::name(range.first()) + " "
                  + Foam::name(range.second()) + ")"
                );
            }
            box.origin[k] = range.first();
            box.length[k] = range.second() - range.first();
        }
    }
    return box;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphModel::sphModel
(
    const dictionary& dict,
    const vector& g,
    const dictionary& wallsDict,
    const boundBox& bounds,
    const polyMesh* meshPtr
)
:
    dict_(dict),
    dim_(sphDict::getLabelInRange(dict, "nDimensions", 1, 3)),
    kernel_(sphKernel::New(dict, dim_)),
    wallCorrection_(wallCorrection::New(dict, *kernel_)),
    interactions_(kernel_->newInteractions()),
    eos_(equationOfState::New(dict, g)),
    dissipation_(sphDissipation::New(dict)),
    walls_(wallsDict, dim_, meshPtr),
    densityControls_(),
    hRatio_(sphDict::getPositiveOrDefault(dict, "hRatio", 1.3)),
    neighbourMargin_
    (
        sphDict::getInRangeOrDefault(dict, "neighbourMargin", 0.02, 0, 1)
    ),
    barrierFraction_
    (
        sphDict::getInRangeOrDefault(dict, "wallBarrier", 0.25, 0, 1)
    ),
    barrierK_(0),
    g_(g),
    bodyForce_(inPlane(g)),
    periodic_(readPeriodic(dict, bounds, dim_)),
    cloud_(),
    search_(dim_, periodic_, walls_.mirrors()),
    ghosts_(),
    contacts_(),
    searchRadius_(),
    dissipated_(0),
    dissipationRate_(0),
    lastDeltaT_(0),
    stepIndex_(0),
    reorderInterval_
    (
        sphDict::getLabelInRangeOrDefault(dict, "reorderInterval", 10, 0, labelMax)
    ),
    reflectCrossings_(false),
    domain_(),
    stats_()
{
    sphDict::checkKeywords
    (
        dict,
        {
            "cloudName", "nDimensions", "kernel", "wallCorrection",
            "smoothingLength", "hRatio", "density", "neighbourMargin",
            "equationOfState", "dissipation", "periodic", "checks",
            "wallBarrier", "reorderInterval", "meshFields"
        }
    );

    densityControls_.variableH =
        sphDict::getChoiceOrDefault
        (
            dict, "smoothingLength", "variable", {"variable", "constant"}
        ) == "variable";

    if (dict.found("density", keyType::LITERAL))
    {
        const dictionary& dd = sphDict::subDict(dict, "density");
        sphDict::checkKeywords(dd, {"tolerance", "maxIterations", "maxHRatio"});
        densityControls_.tolerance =
            sphDict::getInRangeOrDefault(dd, "tolerance", 1e-13, 1e-16, 1e-2);
        densityControls_.maxIterations =
            sphDict::getLabelInRangeOrDefault(dd, "maxIterations", 25, 1, 1000);
        densityControls_.maxHRatio =
            sphDict::getInRangeOrDefault(dd, "maxHRatio", 100, 1, 1e12);
    }
    densityControls_.referenceDensity = eos_->referenceDensity();

    barrierK_ = sqr(eos_->c(eos_->referenceDensity()));

    // Shallow water: gravity acts through the depth; what of g lies in the
    // plane of motion acts as a body force (a tilted bed)
    if (eos_->isShallowWater() && mag(bodyForce_) > 1e-12*mag(g_))
    {
        WarningInFunction
            << "Shallow water with gravity " << g_ << " that has components"
            << " in the plane of motion: they act as a body force "
            << bodyForce_ << " (a tilted bed)" << endl;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sphModel::reorderParticles()
{
    const label n = cloud_.size();
    // Now and then, store the particles along a Morton (Z-order) curve, so
    // that neighbours are near in memory.  Results do not depend on it: the
    // tree and the order of every sum over neighbours follow from positions
    // and ids alone.
    if (reorderInterval_ > 0 && stepIndex_ % reorderInterval_ == 0 && n > 1)
    {
        labelList order;
        mortonOrder(cloud_.position, cloud_.id, dim_, order);
        cloud_.reorder(order);
    }

}


void Foam::sphModel::buildLists()
{
    const label n = cloud_.size();

    searchRadius_.setSize(n);
    const scalar factor =
        kernel_->supportRadius()
       *(densityControls_.variableH ? 1 + neighbourMargin_ : 1);
    scalar maxRadius = 0;
    for (label i = 0; i < n; ++i)
    {
        searchRadius_[i] = factor*cloud_.smoothingLength[i];
        maxRadius = max(maxRadius, searchRadius_[i]);
    }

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

    walls_.build(cloud_.position, searchRadius_, contacts_);

    // Mirror ghosts: the search runs over the particles and their ghosts
    DynamicList<label> ghostIds;
    walls_.buildGhosts
    (
        cloud_.position, searchRadius_, cloud_.id, ghosts_, ghostIds
    );
    if (ghosts_.empty())
    {
        search_.build(cloud_.position, searchRadius_, cloud_.id);
    }
    else
    {
        const label ng = ghosts_.size();
        vectorField points(n + ng);
        scalarField radius(n + ng);
        labelList ids(n + ng);
        for (label i = 0; i < n; ++i)
        {
            points[i] = cloud_.position[i];
            radius[i] = searchRadius_[i];
            ids[i] = cloud_.id[i];
        }
        for (label g = 0; g < ng; ++g)
        {
            points[n + g] = ghosts_.position[g];
            radius[n + g] = searchRadius_[ghosts_.parent[g]];
            ids[n + g] = ghostIds[g];
        }
        search_.build(points, radius, ids);
    }
}


void Foam::sphModel::solveDensity()
{
    stats_.nRebuilds = 0;
    for (label attempt = 0; ; ++attempt)
    {
        stats_.density = interactions_->solveDensity
        (
            cloud_, search_, ghosts_, contacts_, *wallCorrection_,
            densityControls_, searchRadius_
        );
        if (stats_.density.nOutOfReach == 0 || attempt >= 3)
        {
            break;
        }
        // h grew past the lists: rebuild with the new h and continue
        buildLists();
        ++stats_.nRebuilds;
    }

    eos_->correct
    (
        cloud_.density, cloud_.pressure, cloud_.soundSpeed,
        cloud_.internalEnergy
    );
}


void Foam::sphModel::computeAccelerations(const vectorField& U)
{
    // A pair viscosity goes in the loop of the internal forces
    const pairViscosity pairVisc = dissipation_->pairViscosityCoeffs();
    const scalar pairPower = interactions_->internalForces
    (
        cloud_, search_, ghosts_, contacts_, *wallCorrection_,
        cloud_.acceleration, cloud_.densityRate, pairVisc
    );

    dissipationRate_ =
        pairVisc.active()
      ? pairPower
      : dissipation_->addAcceleration
        (
            *interactions_, cloud_, search_, ghosts_, U, cloud_.acceleration
        );

    addBarrier(cloud_.acceleration);

    if (mag(bodyForce_) > 0)
    {
        vectorField& a = cloud_.acceleration;
        forAll(a, i)
        {
            a[i] += bodyForce_;
        }
    }
}


void Foam::sphModel::collectStatistics()
{
    const label n = cloud_.size();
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
    stats_.minNeighbours = minN;
    stats_.maxNeighbours = maxN;
    stats_.meanNeighbours = n ? scalar(sumNbrs)/n : 0;
    stats_.meanIterations = n ? scalar(sumIter)/n : 0;
    stats_.behindWall = walls_.behind(contacts_, cloud_.position);
}


inline Foam::scalar Foam::sphModel::barrierReach(const label i) const
{
    // h at the reference density (a constant of the particle)
    const scalar h =
        densityControls_.variableH
      ? pow(cloud_.hConstant[i]/eos_->referenceDensity(), 1.0/dim_)
      : cloud_.smoothingLength[i];
    return barrierFraction_*h;
}


Foam::scalar Foam::sphModel::addBarrier(vectorField& accel) const
{
    if (barrierFraction_ <= 0 || contacts_.empty())
    {
        return 0;
    }
    scalar energy = 0;
    const label n = cloud_.size();
    for (label i = 0; i < n; ++i)
    {
        const label first = contacts_.offsets[i];
        const label last = contacts_.offsets[i + 1];
        if (first == last)
        {
            continue;
        }
        const scalar r0 = barrierReach(i);
        for (label c = first; c < last; ++c)
        {
            // At or behind the wall: the barrier at 1% of its reach
            const scalar y = max(contacts_.distance[c], 0.01*r0);
            if (y < r0)
            {
                const scalar s = r0/y - 1;
                energy += cloud_.mass[i]*barrierK_*s*s;
                accel[i] += (2*barrierK_*s*r0/(y*y))*contacts_.normal[c];
            }
        }
    }
    return energy;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphModel::initialise()
{
    const label n = cloud_.size();
    const scalar hd = pow(hRatio_, dim_);

    forAll(cloud_.position, i)
    {
        periodic_.wrapPoint(cloud_.position[i]);
        cloud_.velocity[i] = inPlane(cloud_.velocity[i]);

        // rho h^d = hRatio^d m  (eq. 8): h0 = hRatio (m/rho0)^(1/d)
        cloud_.hConstant[i] = hd*cloud_.mass[i];
        cloud_.smoothingLength[i] =
            hRatio_*pow(cloud_.mass[i]/cloud_.density[i], 1.0/dim_);
    }

    buildLists();
    solveDensity();
    computeAccelerations(cloud_.velocity);
    cloud_.densityRateOld = cloud_.densityRate;
    lastDeltaT_ = 0;
    collectStatistics();
    (void)n;
}


void Foam::sphModel::restart()
{
    const scalar hd = pow(hRatio_, dim_);
    forAll(cloud_.position, i)
    {
        cloud_.hConstant[i] = hd*cloud_.mass[i];
        if (densityControls_.variableH)
        {
            const scalar ratio = cloud_.hConstant[i]/cloud_.density[i];
            cloud_.smoothingLength[i] =
                dim_ == 1 ? ratio : dim_ == 2 ? std::sqrt(ratio) : std::cbrt(ratio);
        }
    }
    eos_->correct
    (
        cloud_.density, cloud_.pressure, cloud_.soundSpeed,
        cloud_.internalEnergy
    );

    // The lists and contacts of the written state (the time step's barrier
    // limit and the statistics use them), as the run that wrote it had them
    buildLists();
    collectStatistics();
}


bool Foam::sphModel::step(const scalar dt)
{
    const label n = cloud_.size();
    double t0 = wallClock();

    reorderParticles();

    // Kick and drift (59)-(61); the old acceleration is kept for the
    // predicted velocity
    vectorField vHalf(n);
    vectorField& aOld = cloud_.acceleration;     // until the new forces
    {
        vector* __restrict__ vh = vHalf.data();
        vector* __restrict__ x = cloud_.position.data();
        const vector* __restrict__ v = cloud_.velocity.cdata();
        const vector* __restrict__ a = aOld.cdata();
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            vh[i] = v[i] + (0.5*dt)*a[i];
            x[i] += dt*vh[i];
        }
    }

    // A particle behind a mirror wall has swapped places with its image:
    // put it back (x -> G(x), v -> dG/dx v), which leaves the mirrored
    // system as it was
    stats_.nMirrorSwaps =
        walls_.reflectBehindMirrors(cloud_.position, vHalf, aOld);

    // Particles behind a gamma wall, when crossings are only reported: put
    // them back (reflected in the wall), counted, so the run can go on
    stats_.nReflected = 0;
    if (reflectCrossings_ && walls_.size())
    {
        wallContacts behindOnly;
        walls_.build(cloud_.position, scalarField(n, Zero), behindOnly);
        for (label i = 0; i < n; ++i)
        {
            for (label c = behindOnly.offsets[i]; c < behindOnly.offsets[i + 1]; ++c)
            {
                const scalar y = behindOnly.distance[c];
                if (y < 0)
                {
                    const vector& nw = behindOnly.normal[c];
                    cloud_.position[i] -= 2*y*nw;
                    vHalf[i] -= 2*min(vHalf[i] & nw, scalar(0))*nw;
                    ++stats_.nReflected;
                }
            }
        }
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
            return false;
        }
    }

    // First guess of the density from its rate (57), and its h
    if (densityControls_.variableH)
    {
        scalarField& rho = cloud_.density;
        scalarField& h = cloud_.smoothingLength;
        const scalarField& C = cloud_.hConstant;
        const scalarField& rate = cloud_.densityRate;
        const scalarField& rateOld = cloud_.densityRateOld;
        const scalar ab2 = lastDeltaT_ > 0 ? 0.5*dt/lastDeltaT_ : 0;
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            // the rate at the half step: rhoDot + dt/2 d(rhoDot)/dt
            const scalar rateMid = rate[i] + ab2*(rate[i] - rateOld[i]);
            // at most a factor e per step (the solution corrects the rest)
            rho[i] *= std::exp(min(max(dt*rateMid/rho[i], scalar(-1)), scalar(1)));
            const scalar ratio = C[i]/rho[i];
            h[i] = dim_ == 1 ? ratio : dim_ == 2 ? std::sqrt(ratio) : std::cbrt(ratio);
        }
    }

    double t1 = wallClock();
    times_.integration += t1 - t0;

    buildLists();
    double t2 = wallClock();
    times_.search += t2 - t1;

    solveDensity();
    double t3 = wallClock();
    times_.density += t3 - t2;
    const label rebuildsTime = stats_.nRebuilds;
    (void)rebuildsTime;

    // Forces at the new positions, with the predicted velocity
    const scalar rateOld = dissipationRate_;
    cloud_.densityRateOld = cloud_.densityRate;
    lastDeltaT_ = dt;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        cloud_.velocity[i] = vHalf[i] + (0.5*dt)*aOld[i];
    }
    computeAccelerations(cloud_.velocity);
    double t4 = wallClock();
    times_.forces += t4 - t3;

    // Second kick
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        cloud_.velocity[i] = vHalf[i] + (0.5*dt)*cloud_.acceleration[i];
    }

    dissipated_ += 0.5*dt*(rateOld + dissipationRate_);

    collectStatistics();
    times_.integration += wallClock() - t4;
    ++stepIndex_;
    times_.steps += 1;
    times_.iterations += stats_.density.totalIterations;
    times_.particleSteps += n;
    return true;
}


Foam::scalar Foam::sphModel::stableDeltaT(const scalar maxCo) const
{
    scalar dt = GREAT;
    scalar hMin = GREAT;
    const sphCloud& c = cloud_;
    const label n = c.size();
    #pragma omp parallel for schedule(static) reduction(min:dt, hMin)
    for (label i = 0; i < n; ++i)
    {
        const scalar speed = c.soundSpeed[i] + mag(c.velocity[i]);
        if (speed > 0)
        {
            dt = min(dt, c.smoothingLength[i]/speed);
        }
        hMin = min(hMin, c.smoothingLength[i]);
    }
    // The contact barrier: maxCo/omega, omega^2 = phi''(y) of the deepest
    // contact
    scalar dtBarrier = GREAT;
    if (barrierFraction_ > 0 && !contacts_.empty())
    {
        for (label i = 0; i < c.size(); ++i)
        {
            for (label k = contacts_.offsets[i]; k < contacts_.offsets[i + 1]; ++k)
            {
                const scalar r0 = barrierReach(i);
                const scalar y = max(contacts_.distance[k], 0.01*r0);
                if (y < r0)
                {
                    const scalar s = r0/y - 1;
                    const scalar omega2 =
                        barrierK_*(2*r0*r0/(y*y*y*y) + 4*s*r0/(y*y*y));
                    dtBarrier = min(dtBarrier, 1/std::sqrt(omega2));
                }
            }
        }
    }

    // eq. (62), the barrier and the explicit viscous limit
    return min(maxCo*min(dt, dtBarrier), dissipation_->maxDeltaT(hMin));
}


Foam::sphModel::totals Foam::sphModel::computeTotals() const
{
    totals t;
    const sphCloud& c = cloud_;
    forAll(c.position, i)
    {
        const scalar m = c.mass[i];
        const vector& v = c.velocity[i];
        t.mass += m;
        t.momentum += m*v;
        t.angularMomentum += m*(c.position[i] ^ v);
        t.kinetic += 0.5*m*magSqr(v);
        t.internal += m*c.internalEnergy[i];
        t.potential -= m*(bodyForce_ & c.position[i]);
    }
    t.wallContact = barrierEnergy();
    t.dissipated = dissipated_;
    return t;
}


Foam::scalar Foam::sphModel::internalEnergy() const
{
    scalar sum = 0;
    forAll(cloud_.density, i)
    {
        sum += cloud_.mass[i]*eos_->pi(cloud_.density[i]);
    }
    return sum + barrierEnergy();
}


Foam::scalar Foam::sphModel::barrierEnergy() const
{
    vectorField scratch(cloud_.size(), Zero);
    return addBarrier(scratch);
}


Foam::scalar Foam::sphModel::bytesPerParticle() const
{
    const label n = max(cloud_.size(), label(1));
    const size_t bytes =
        sphCloud::bytesPerParticle()*cloud_.size()
      + search_.byteSize()
      + searchRadius_.size()*sizeof(scalar)
      + contacts_.offsets.size()*sizeof(label)
      + contacts_.distance.capacity()*(sizeof(scalar) + sizeof(vector) + sizeof(label));
    return scalar(bytes)/n;
}


// ************************************************************************* //
