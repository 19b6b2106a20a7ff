/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphModel.H"
#include "sphDictionaryChecks.H"
#include "Pair.H"
#include <Eigen/Core>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphModel, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The components of a vectorField as one contiguous array
Eigen::Map<Eigen::ArrayXd> asArray(Foam::vectorField& v)
{
    return Eigen::Map<Eigen::ArrayXd>
    (
        reinterpret_cast<Foam::scalar*>(v.data()), 3*v.size()
    );
}

Eigen::Map<const Eigen::ArrayXd> asArray(const Foam::vectorField& v)
{
    return Eigen::Map<const Eigen::ArrayXd>
    (
        reinterpret_cast<const Foam::scalar*>(v.cdata()), 3*v.size()
    );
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
    stats_()
{
    sphDict::checkKeywords
    (
        dict,
        {
            "cloudName", "nDimensions", "kernel", "wallCorrection",
            "smoothingLength", "hRatio", "density", "neighbourMargin",
            "equationOfState", "dissipation", "periodic", "checks",
            "wallBarrier"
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
        sphDict::checkKeywords(dd, {"tolerance", "maxIterations"});
        densityControls_.tolerance =
            sphDict::getInRangeOrDefault(dd, "tolerance", 1e-13, 1e-16, 1e-2);
        densityControls_.maxIterations =
            sphDict::getLabelInRangeOrDefault(dd, "maxIterations", 25, 1, 1000);
    }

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
    interactions_->internalForces
    (
        cloud_, search_, ghosts_, contacts_, *wallCorrection_,
        cloud_.acceleration, cloud_.densityRate
    );

    dissipationRate_ = dissipation_->addAcceleration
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
    stats_.minNeighbours = n ? labelMax : 0;
    stats_.maxNeighbours = 0;
    scalar sumNbrs = 0, sumIter = 0;
    for (label i = 0; i < n; ++i)
    {
        const label nn = cloud_.nNeighbours[i];
        stats_.minNeighbours = min(stats_.minNeighbours, nn);
        stats_.maxNeighbours = max(stats_.maxNeighbours, nn);
        sumNbrs += nn;
        sumIter += cloud_.densityIterations[i];
    }
    stats_.meanNeighbours = n ? sumNbrs/n : 0;
    stats_.meanIterations = n ? sumIter/n : 0;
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
    collectStatistics();

    // The density rate for the first guess (57) uses v(0)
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


void Foam::sphModel::step(const scalar dt)
{
    const label n = cloud_.size();

    // Kick and drift (59)-(61); the old acceleration is kept for the
    // predicted velocity
    vectorField vHalf(cloud_.velocity);
    vectorField aOld(cloud_.acceleration);
    asArray(vHalf) += (0.5*dt)*asArray(aOld);
    asArray(cloud_.position) += dt*asArray(vHalf);

    // A particle behind a mirror wall has swapped places with its image:
    // put it back (x -> G(x), v -> dG/dx v), which leaves the mirrored
    // system as it was
    stats_.nMirrorSwaps =
        walls_.reflectBehindMirrors(cloud_.position, vHalf, aOld);
    if (periodic_.any())
    {
        for (label i = 0; i < n; ++i)
        {
            periodic_.wrapPoint(cloud_.position[i]);
        }
    }

    // First guess of the density from its rate (57), and its h
    if (densityControls_.variableH)
    {
        scalarField& rho = cloud_.density;
        scalarField& h = cloud_.smoothingLength;
        const scalarField& C = cloud_.hConstant;
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            rho[i] *= std::exp(dt*cloud_.densityRate[i]/rho[i]);
            const scalar ratio = C[i]/rho[i];
            h[i] = dim_ == 1 ? ratio : dim_ == 2 ? std::sqrt(ratio) : std::cbrt(ratio);
        }
    }

    buildLists();
    solveDensity();

    // Forces at the new positions, with the predicted velocity
    const scalar rateOld = dissipationRate_;
    cloud_.velocity = vHalf;
    asArray(cloud_.velocity) += (0.5*dt)*asArray(aOld);
    computeAccelerations(cloud_.velocity);

    // Second kick
    cloud_.velocity = vHalf;
    asArray(cloud_.velocity) += (0.5*dt)*asArray(cloud_.acceleration);

    dissipated_ += 0.5*dt*(rateOld + dissipationRate_);

    collectStatistics();
}


Foam::scalar Foam::sphModel::stableDeltaT(const scalar maxCo) const
{
    scalar dt = GREAT;
    scalar hMin = GREAT;
    const sphCloud& c = cloud_;
    forAll(c.position, i)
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
