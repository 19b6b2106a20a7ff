/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphModel.H"
#include "particleRelations.H"
#include "sphDictionaryChecks.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphModel, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The box at whose faces the bed seen through the kernel is mirrored
//- (bedSampling): the domain, its faces moved to the mirror walls normal
//- to an axis (a plane with boundary mirror, a symmetryPlane) within it,
//- as their ghosts mirror the water there (the Okushiri still lake's
//- mirror plane x = 0 lies 0.3 m inside its mesh, where the bed is
//- nearly flat: mirrored, its deep water's eta went from 6.36e-3 to
//- 6.28e-3 d_max; the rest of that error is the packing at the walls)
Foam::boundBox bedMirrorBox
(
    const Foam::boundBox& domain,
    const Foam::sphWalls& walls,
    const Foam::label dim
)
{
    using namespace Foam;
    boundBox box(domain);
    forAll(walls, w)
    {
        const Pair<vector> plane(walls[w].mirrorPlane());
        const vector& n = plane.second();
        for (direction k = 0; k < min(dim, label(2)); ++k)
        {
            if (mag(mag(n[k]) - 1) > 1e-12) continue;
            const scalar at = plane.first()[k];
            if (at <= domain.min()[k] || at >= domain.max()[k]) continue;
            if (n[k] > 0)
            {
                box.min()[k] = max(box.min()[k], at);
            }
            else
            {
                box.max()[k] = min(box.max()[k], at);
            }
        }
    }
    return box;
}


//- smoothingLength and the sub-dictionary density of sphProperties
Foam::densityControls readDensityControls
(
    const Foam::dictionary& dict,
    const Foam::equationOfState& eos
)
{
    using namespace Foam;

    densityControls controls;
    controls.variableH =
        sphDict::getChoiceOrDefault
        (
            dict, "smoothingLength", "variable", {"variable", "constant"}
        ) == "variable";

    if (dict.found("density", keyType::LITERAL))
    {
        const dictionary& dd = sphDict::subDict(dict, "density");
        sphDict::checkKeywords
        (
            dd,
            {"tolerance", "maxIterations", "maxHRatio", "maxH", "minH", "minHBlend"}
        );
        controls.tolerance =
            sphDict::getInRangeOrDefault(dd, "tolerance", 1e-13, 1e-16, 1e-2);
        controls.maxIterations =
            sphDict::getLabelInRangeOrDefault(dd, "maxIterations", 25, 1, 1000);
        controls.maxHRatio =
            sphDict::getInRangeOrDefault(dd, "maxHRatio", 100, 1, 1e12);
        controls.maxH = sphDict::getPositiveOrDefault(dd, "maxH", GREAT);
        controls.minH = sphDict::getNonNegativeOrDefault(dd, "minH", 0);
        controls.minHBlend =
            sphDict::getInRangeOrDefault(dd, "minHBlend", 0, 0, 0.9);
        if (controls.minHBlend > 0 && !(controls.minH > 0))
        {
            FatalIOErrorInFunction(dd)
                << "minHBlend " << controls.minHBlend << " without minH in "
                << dd.name() << nl
                << "    The blend is the width of the floor minH: give minH"
                << exit(FatalIOError);
        }
        if (controls.minH > controls.maxH)
        {
            FatalIOErrorInFunction(dd)
                << "minH " << controls.minH << " above maxH " << controls.maxH
                << " in " << dd.name() << nl
                << "    The floor on h must not exceed its cap"
                << exit(FatalIOError);
        }
    }
    controls.referenceDensity = eos.referenceDensity();
    return controls;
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
    interactions_(sphInteractions::New(*kernel_)),
    eos_(equationOfState::New(dict, g)),
    dissipation_(sphDissipation::New(dict)),
    bed_(sphBed::New(dict, dim_, bounds)),
    friction_(sphFriction::New(dict, dim_, bounds)),
    walls_(wallsDict, dim_, meshPtr),
    densityControls_(readDensityControls(dict, *eos_)),
    barrier_
    (
        dict,
        densityControls_.variableH,
        eos_->referenceDensity(),
        eos_->c(eos_->referenceDensity()),
        dim_
    ),
    hRatio_(sphDict::getPositiveOrDefault(dict, "hRatio", 1.3)),
    neighbourMargin_
    (
        sphDict::getInRangeOrDefault(dict, "neighbourMargin", 0.02, 0, 1)
    ),
    neighbourSkin_
    (
        sphDict::getInRangeOrDefault(dict, "neighbourSkin", 0.2, 0, 1)
    ),
    g_(g),
    bodyForce_(inPlane(g)),
    gBed_(mag(g)),
    bedGradient_(),
    bedElevation_(),
    periodic_(periodicBox::read(dict, bounds, dim_)),
    bedSampling_
    (
        bed_->dict(), *kernel_, dim_, bedMirrorBox(bounds, walls_, dim_),
        periodic_
    ),
    bedDbdh_(),
    hSlope_(),
    bedQ_(),
    cloud_(),
    parallel_(Pstream::parRun()),
    partition_(dim_),
    halo_(),
    fillHalo_(),
    maxImbalance_(1.1),
    search_(dim_, periodic_, walls_.mirrors()),
    ghosts_(),
    contacts_(),
    searchRadius_(),
    listReuse_(),
    ghostIds_(),
    migrationDue_(false),
    keptNLocal_(-1),
    lastReorder_(0),
    dissipated_(0),
    dissipationRate_(0),
    frictionWork_(0),
    lastDeltaT_(0),
    stepIndex_(0),
    reorderInterval_
    (
        sphDict::getLabelInRangeOrDefault(dict, "reorderInterval", 10, 0, labelMax)
    ),
    reflectCrossings_(false),
    domain_(),
    bufferDensity_(),
    bufferBeta_(),
    stats_()
{
    sphDict::checkKeywords
    (
        dict,
        {
            "cloudName", "nDimensions", "kernel", "wallCorrection",
            "smoothingLength", "hRatio", "density", "neighbourMargin",
            "neighbourSkin",
            "equationOfState", "dissipation", "periodic", "checks",
            "wallBarrier", "reorderInterval", "meshFields", "bed",
            "openBoundaries", "friction"
        }
    );

    // rho h^d = hRatio^d m (eq. 8): h0 = hRatio (m/rho0)^(1/d)
    cloud_.setHConstantPerMass(pow(hRatio_, dim_));

    // A bed is the shallow water's, over the whole domain
    if (!bed_->flat())
    {
        if (!eos_->isShallowWater() || dim_ > 2)
        {
            FatalIOErrorInFunction(bed_->dict())
                << "Entry 'bed' of " << dict.name() << ": a bed (type "
                << bed_->type() << ") is for the shallow-water equations"
                << " in 1-D or 2-D; this case has equationOfState "
                << eos_->type() << " in " << dim_ << "-D" << nl
                << exit(FatalIOError);
        }
        bed_->checkCovers(bounds);

        // The smoothing of a bed grid (bedGrid::smoothed) clamps it at the
        // grid's edges: across a periodic direction it does not wrap, so
        // within about 4 sigma of the period's ends the bed is not the
        // periodic one smoothed
        const scalar sigma =
            bed_->dict().getOrDefault<scalar>("smoothing", 0);
        if (sigma > 0 && periodic_.any())
        {
            WarningInFunction
                << "Entry 'smoothing' of " << bed_->dict().name() << " = "
                << sigma << " in a periodic domain (periodic of "
                << dict.name() << "): the grid is smoothed clamped at its"
                << " edges, not wrapped, so within about 4 sigma = "
                << 4*sigma << " of the period's ends the bed is not the"
                << " periodic one smoothed; write the smoothed bed into the"
                << " grid instead (tutorials/shallowWater/lakeAtRest/"
                << "makeBed.py step2D)" << endl;
        }
    }

    // Bed friction acts on water columns of a depth
    if (friction_->active() && !eos_->isShallowWater())
    {
        FatalIOErrorInFunction(friction_->dict())
            << "Entry 'friction' of " << dict.name() << ": bed friction"
            << " (type " << friction_->type() << ") is for the shallow-water"
            << " equations; this case has equationOfState " << eos_->type()
            << nl << exit(FatalIOError);
    }

    if (parallel_)
    {
        fillHalo_ = [this](tensorField& values)
        {
            halo_.fill(values, cloud_.nLocal());
        };
    }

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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphModel::initialise()
{
    // rho h^d = hRatio^d m (eq. 8), again: the cloud may have been assigned
    cloud_.setHConstantPerMass(pow(hRatio_, dim_));
    forAll(cloud_.position, i)
    {
        periodic_.wrapPoint(cloud_.position[i]);
        cloud_.velocity[i] = inPlane(cloud_.velocity[i]);
        cloud_.smoothingLength[i] = particleRelations::hFromDensity
        (
            cloud_.hConstant(i), cloud_.density[i], dim_
        );
    }

    buildLists();
    solveDensity();
    computeAccelerations(cloud_.velocity);
    cloud_.densityRateOld = cloud_.densityRate;
    lastDeltaT_ = 0;
    cloud_.clearHalo();
    collectStatistics();
}


void Foam::sphModel::restart()
{
    cloud_.setHConstantPerMass(pow(hRatio_, dim_));
    forAll(cloud_.position, i)
    {
        if (densityControls_.variableH)
        {
            cloud_.smoothingLength[i] = particleRelations::hFromDensity
            (
                cloud_.hConstant(i), cloud_.density[i], dim_
            );
        }
    }
    eos_->correct(cloud_.density, cloud_.pressure, cloud_.soundSpeed);
    evaluateBed(false);

    // The lists and contacts of the written state (the time step's barrier
    // limit and the statistics use them), as the run that wrote it had them
    buildLists();
    cloud_.clearHalo();
    collectStatistics();
}


void Foam::sphModel::setDomain(const boundBox& bb)
{
    domain_ = bb;
    search_.setKeyBox(bb);
}


Foam::scalar Foam::sphModel::stableDeltaT(const scalar maxCo) const
{
    scalar dt = GREAT;
    scalar hMin = GREAT;
    const sphCloud& c = cloud_;
    const label n = c.nLocal();
    #pragma omp parallel for schedule(static) reduction(min:dt, hMin)
    for (label i = 0; i < n; ++i)
    {
        dt = min
        (
            dt,
            particleRelations::cflTimeScale
            (
                c.smoothingLength[i], c.soundSpeed[i], mag(c.velocity[i])
            )
        );
        hMin = min(hMin, c.smoothingLength[i]);
    }
    dt = min(dt, barrier_.timeScale(c, contacts_, maxCo));
    reduce(dt, minOp<scalar>());
    reduce(hMin, minOp<scalar>());

    // eq. (62), the barrier and the explicit viscous limit
    return min(maxCo*dt, dissipation_->maxDeltaT(hMin));
}


Foam::scalar Foam::sphModel::referenceDeltaT(const scalar maxCo) const
{
    scalar hMin = GREAT;
    for (label i = 0; i < cloud_.nLocal(); ++i)
    {
        hMin = min(hMin, cloud_.smoothingLength[i]);
    }
    reduce(hMin, minOp<scalar>());
    const scalar cRef = eos_->c(eos_->referenceDensity());
    return hMin < GREAT ? maxCo*particleRelations::cflTimeScale(hMin, cRef, 0) : GREAT;
}


Foam::sphModel::totals Foam::sphModel::computeTotals() const
{
    totals t;
    const sphCloud& c = cloud_;
    const bool bed = !bed_->flat();
    for (label i = 0; i < c.nLocal(); ++i)
    {
        const scalar m = c.mass[i];
        const vector& v = c.velocity[i];
        t.mass += m;
        t.momentum += m*v;
        t.angularMomentum += m*(c.position[i] ^ v);
        t.kinetic += 0.5*m*magSqr(v);
        t.potential -= m*(bodyForce_ & c.position[i]);
        if (bed)
        {
            t.potential += m*gBed_*bedElevation_[i];
        }
    }
    t.internal = eos_->internalEnergy(c.mass, c.density, c.nLocal());
    t.wallContact = barrier_.energy(c, contacts_);
    reduce(t.mass, sumOp<scalar>());
    reduce(t.momentum, sumOp<vector>());
    reduce(t.angularMomentum, sumOp<vector>());
    reduce(t.kinetic, sumOp<scalar>());
    reduce(t.internal, sumOp<scalar>());
    reduce(t.potential, sumOp<scalar>());
    reduce(t.wallContact, sumOp<scalar>());
    t.dissipated = dissipated_;
    t.friction = friction_->active();
    t.frictionWork = frictionWork_;
    return t;
}


Foam::scalar Foam::sphModel::internalEnergy() const
{
    const scalar sum =
        eos_->internalEnergy(cloud_.mass, cloud_.density, cloud_.nLocal());
    return returnReduce(sum + barrier_.energy(cloud_, contacts_), sumOp<scalar>());
}


Foam::scalar Foam::sphModel::bytesPerParticle() const
{
    const label n = max(cloud_.size(), label(1));
    const size_t bytes =
        sphCloud::bytesPerParticle()*cloud_.size()
      + search_.byteSize()
      + listReuse_.byteSize()
      + searchRadius_.size()*sizeof(scalar)
      + contacts_.offsets.size()*sizeof(label)
      + contacts_.distance.capacity()*(sizeof(scalar) + sizeof(vector) + sizeof(label));
    return scalar(bytes)/n;
}


void Foam::sphModel::info(Ostream& os) const
{
    const stepStatistics& st = stats_;
    os  << "Density: iterations mean " << st.meanIterations
        << " max " << st.density.maxIterations
        << ", neighbours min " << st.minNeighbours
        << " mean " << st.meanNeighbours
        << " max " << st.maxNeighbours;
    if (st.nRebuilds)
    {
        os  << ", list rebuilds " << st.nRebuilds;
    }
    if (st.density.nCapped)
    {
        os  << ", at an h bound " << st.density.nCapped;
    }
    if (st.nMirrorSwaps)
    {
        os  << ", put back behind mirrors " << st.nMirrorSwaps;
    }
    if (st.nReflected)
    {
        os  << ", put back behind gamma walls " << st.nReflected;
    }
    os  << endl;
}


void Foam::sphModel::writeTotals(Ostream& os, const totals& t, const scalar E0)
{
    os  << "    mass                " << t.mass << nl
        << "    momentum            " << t.momentum << nl
        << "    angular momentum    " << t.angularMomentum << nl
        << "    kinetic energy      " << t.kinetic << nl
        << "    internal energy     " << t.internal << nl
        << "    potential energy    " << t.potential << nl
        << "    wall contact energy " << t.wallContact << nl
        << "    dissipated energy   " << t.dissipated << nl;
    if (t.friction)
    {
        os  << "    of it bed friction  " << t.frictionWork << nl;
    }
    os
        << "    energy + dissipated " << t.energy() + t.dissipated;
    if (mag(E0) > 0)
    {
        os  << " (relative change " << (t.energy() + t.dissipated - E0)/mag(E0)
            << ")";
    }
    os  << nl;
}


void Foam::sphModel::writeTimes(Ostream& os, const scalar output) const
{
    const phaseTimes& pt = times_;
    if (!pt.steps)
    {
        return;
    }
    const scalar total =
        pt.search + pt.density + pt.forces + pt.integration + output;
    os  << "Timing of " << pt.steps << " steps since the last write"
        << " (wall-clock s per step): search " << pt.search/pt.steps
        << ", density " << pt.density/pt.steps
        << ", forces " << pt.forces/pt.steps
        << ", integration " << pt.integration/pt.steps
        << ", output " << output/pt.steps
        << "; total " << total/pt.steps
        << "; particle-steps/s " << pt.particleSteps/max(total, VSMALL)
        << "; Newton-Raphson corrections per particle-step "
        << scalar(pt.iterations)/max(pt.particleSteps, label(1))
        << nl
        << "Neighbour lists built " << pt.listBuilds << " times in "
        << pt.listUpdates << " updates (the others filtered from kept"
        << " lists, neighbourSkin " << neighbourSkin_ << ")";
    if (pt.listTrims)
    {
        os  << "; kept lists cut " << pt.listTrims << " times to the"
            << " particles left after an outflow";
    }
    if (pt.bed > 0 || pt.friction > 0 || pt.openBoundaries > 0)
    {
        os  << nl << "Of which (wall-clock s per step): bed "
            << pt.bed/pt.steps << ", friction " << pt.friction/pt.steps
            << ", open boundaries " << pt.openBoundaries/pt.steps
            << "; together " << 100*(pt.bed + pt.friction + pt.openBoundaries)/max(total, VSMALL)
            << "% of the step";
    }
    os  << nl << endl;
}


void Foam::sphModel::writeProcessors(Ostream& os)
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    const phaseTimes& pt = times_;
    labelList particles(nProcs, Zero), halo(nProcs, Zero);
    scalarList seconds(nProcs, Zero);
    particles[me] = cloud_.nLocal();
    halo[me] = halo_.size();
    seconds[me] =
        pt.steps
      ? (pt.search + pt.density + pt.forces + pt.integration)/pt.steps
      : 0;
    Pstream::gatherList(particles);
    Pstream::gatherList(halo);
    Pstream::gatherList(seconds);
    const label steps = max(pt.steps, label(1));
    const scalar sent = returnReduce(halo_.nSent(), sumOp<label>());
    const scalar bytes = returnReduce(halo_.bytesSent(), sumOp<scalar>());
    halo_.resetCounters();

    os  << "Processors: particles " << particles
        << ", halo " << halo << ", s per step " << seconds << nl
        << "    largest share over the mean " << stats_.imbalance
        << ", rebalanced " << stats_.nRebalanced << " times"
        << ", particles migrated " << pt.migrated
        << ", halo particles sent per step " << sent/steps
        << " (" << bytes/steps << " bytes of fields)" << nl << endl;
}


// ************************************************************************* //
