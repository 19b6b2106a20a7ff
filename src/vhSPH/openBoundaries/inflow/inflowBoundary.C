/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "inflowBoundary.H"
#include "sphModel.H"
#include "sphDictionaryChecks.H"
#include "particleRelations.H"
#include "TableBase.H"
#include "PstreamReduceOps.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace openBoundaries
{
    defineTypeNameAndDebug(inflow, 0);
    addToRunTimeSelectionTable(sphOpenBoundary, inflow, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::openBoundaries::inflow::inflow
(
    const word& name,
    const dictionary& dict,
    const label index,
    const label dim
)
:
    inflow(name, dict, index, dim, true)
{}


Foam::openBoundaries::inflow::inflow
(
    const word& name,
    const dictionary& dict,
    const label index,
    const label dim,
    const bool readVelocity
)
:
    sphOpenBoundary(name, dict, index, dim),
    depth_(readSeries("depth")),
    velocity_
    (
        readVelocity ? readSeries("velocity") : autoPtr<Function1<scalar>>()
    ),
    mass_(sphDict::getPositiveOrDefault(dict_, "particleMass", 0)),
    layers_(sphDict::getLabelInRangeOrDefault(dict_, "layers", 4, 2, 100)),
    newestLayer_(0)
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::autoPtr<Foam::Function1<Foam::scalar>>
Foam::openBoundaries::inflow::readSeries(const word& entry) const
{
    // The file of a tableFile or csvFile, from its coefficients (the
    // entry's own dictionary, or entryCoeffs)
    fileName file;
    {
        const dictionary* coeffs =
            dict_.isDict(entry)
          ? &dict_.subDict(entry)
          : dict_.subDictPtr(entry + "Coeffs");
        if (coeffs && coeffs->found("file"))
        {
            file = coeffs->get<fileName>("file");
            file.expand();
        }
    }

    return sphDict::readWithContext
    (
        dict_, entry, "open boundary '" + name_ + "'", file,
        [&]() { return Function1<scalar>::New(entry, dict_); }
    );
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::openBoundaries::inflow::spacings
(
    const sphModel& model,
    const scalar t,
    scalar& ds,
    scalar& dn,
    label& nAlong,
    scalar& beta
) const
{
    const scalar rhoW = model.eos().referenceDensity();
    const scalar d = bufferDepth(t);
    if (!(d > 0))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'depth' of open boundary '" << name_ << "' in "
            << dict_.name() << ": the depth at t = " << t << " is " << d
            << "; a " << type() << " boundary needs a positive depth" << nl
            << exit(FatalIOError);
    }

    // The area (length in 1-D) of a particle, m/(rho_w d_b) (63), times the
    // kernel sum of the layer's lattice S = sum_k W(x_k, h) ds dn, so that
    // the SPH density of the buffer, m S/(ds dn), is rho_w d_b: the spacing
    // that the masses of sphSetParticles (massFrom latticeSum) have
    const sphKernel& kernel = model.kernel();
    const scalar hRatio = model.hRatio();
    const label reach = label(std::ceil(sphKernel::supportRadius()*hRatio)) + 2;
    scalar area = mass_/(rhoW*d);
    nAlong = 1;
    ds = 1;
    dn = area;
    if (dim_ == 2)
    {
        nAlong = max(label(1), label(std::round(length_/std::sqrt(area))));
        ds = length_/nAlong;
    }
    for (label iter = 0; iter < 4; ++iter)
    {
        dn = dim_ == 1 ? area : area/ds;
        const scalar h = hRatio*(dim_ == 1 ? dn : std::sqrt(ds*dn));
        const scalar a = dim_ == 1 ? 0 : ds;
        scalar S = 0, sumRdW = 0;
        for (label j = -reach; j <= reach; ++j)
        {
            for (label i = (dim_ == 1 ? 0 : -reach); i <= (dim_ == 1 ? 0 : reach); ++i)
            {
                const scalar r = std::sqrt(sqr(i*a) + sqr(j*dn));
                S += kernel.W(r, h);
                sumRdW += r*kernel.dWdr(r, h);
            }
        }
        // beta = d rho/alpha, alpha = -sum m r dW/dr (24): m cancels
        beta = -dim_*S/sumRdW;
        S *= dim_ == 1 ? dn : ds*dn;
        area = S*mass_/(rhoW*d);
    }
    dn = dim_ == 1 ? area : area/ds;
}


Foam::scalar Foam::openBoundaries::inflow::makeLayer
(
    sphModel& model,
    const scalar t,
    const scalar xi,
    label& nextId,
    label& nMade
) const
{
    const scalar rhoW = model.eos().referenceDensity();
    scalar ds, dn, beta;
    label nAlong;
    spacings(model, t, ds, dn, nAlong, beta);

    const scalar rho = rhoW*bufferDepth(t);
    // (a buffer without a prescribed velocity is given its speed by the
    // boundary before the step)
    const vector U = (velocity_.valid() ? velocity_->value(t) : 0)*normal_;
    const scalar C = pow(model.hRatio(), dim_)*mass_;     // rho h^d (8)
    const label me = Pstream::myProcNo();

    sphCloud& cloud = model.cloud();
    cloud.clearHalo();
    for (label j = 0; j < nAlong; ++j)
    {
        const point x =
            start_ + (dim_ == 1 ? 0 : (j + 0.5)*ds)*tangent_ + xi*normal_;
        const boundBox& domain = model.domain();
        if (domain.valid() && !domain.contains(x))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry '" << word(dim_ == 1 ? "point" : "start")
                << "' of open boundary '" << name_ << "' in " << dict_.name()
                << ": the buffer upstream of the " << (dim_ == 1 ? "point" : "segment")
                << " reaches " << x << " at t = " << t << ", outside the mesh"
                << " (bounds " << domain << "); the mesh must hold the buffer,"
                << " " << layers_ << " layers of " << dn << " upstream"
                << nl << exit(FatalIOError);
        }
        const label id = nextId++;
        if (Pstream::parRun() && model.partition().owner(x) != me)
        {
            continue;
        }
        const label k = cloud.size();
        cloud.setSize(k + 1);
        cloud.position[k] = x;
        cloud.velocity[k] = U;
        cloud.mass[k] = mass_;
        cloud.density[k] = rho;
        cloud.smoothingLength[k] =
            particleRelations::hFromDensity(C, rho, dim_);
        cloud.id[k] = id;
        cloud.origProcId[k] = me;
        cloud.bufferOf[k] = index_;
        ++nMade;
    }
    return dn;
}


void Foam::openBoundaries::inflow::checkCovers
(
    const Function1<scalar>& f,
    const word& key,
    const scalar startTime,
    const scalar endTime
) const
{
    const auto* table = dynamic_cast<const Function1Types::TableBase<scalar>*>(&f);
    if (!table)
    {
        return;
    }
    const scalarField x(table->x());
    if (x.empty())
    {
        return;
    }
    if (x.last() < endTime || x.first() > startTime)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry '" << key << "' of open boundary '" << name_ << "' in "
            << dict_.name() << ": the table (" << f.type() << ") covers t = "
            << x.first() << " to " << x.last() << ", not the run from "
            << startTime << " to endTime " << endTime
            << "; extend the table" << nl << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::openBoundaries::inflow::keywords() const
{
    wordList k(sphOpenBoundary::keywords());
    k.append(wordList({"depth", "velocity", "particleMass", "layers"}));
    // the sub-entries of Function1s given as 'depth table (...)' and
    // their coefficient dictionaries
    k.append(wordList({"depthCoeffs", "velocityCoeffs"}));
    return k;
}


void Foam::openBoundaries::inflow::check
(
    const boundBox& mesh,
    const scalar startTime,
    const scalar endTime
) const
{
    sphOpenBoundary::check(mesh, startTime, endTime);
    checkCovers(depth_(), "depth", startTime, endTime);
    if (velocity_.valid())
    {
        checkCovers(velocity_(), "velocity", startTime, endTime);
    }
}


void Foam::openBoundaries::inflow::begin
(
    sphModel& model,
    const scalar t,
    label& nextId
)
{
    beginBuffer(model, t, nextId);
}


void Foam::openBoundaries::inflow::beginBuffer
(
    sphModel& model,
    const scalar t,
    label& nextId
)
{
    if (!(mass_ > 0))
    {
        scalar m = 0;
        const sphCloud& cloud = model.cloud();
        for (label i = 0; i < cloud.nLocal(); ++i)
        {
            m = max(m, cloud.mass[i]);
        }
        mass_ = returnReduce(m, maxOp<scalar>());
        if (!(mass_ > 0))
        {
            FatalIOErrorInFunction(dict_)
                << "Open boundary '" << name_ << "' in " << dict_.name()
                << ": the cloud has no particles to take the mass of the"
                << " buffer's from; give particleMass" << nl
                << exit(FatalIOError);
        }
    }

    // The buffer must reach as far upstream as the kernel of the fluid
    // next to the segment: (layers - 0.5) dn >= 2 hRatio (ds dn)^(1/d)
    scalar ds, dn, beta;
    label nAlong;
    spacings(model, t, ds, dn, nAlong, beta);
    const scalar reach =
        sphKernel::supportRadius()*model.hRatio()
       *(dim_ == 1 ? dn : std::sqrt(ds*dn));
    if ((layers_ - 0.5)*dn < reach)
    {
        sphDict::badValue
        (
            dict_, "layers",
            "at least " + Foam::name(label(std::ceil(reach/dn + 0.5)))
          + " (the buffer reaching the kernel's support, 2 hRatio dx)",
            Foam::name(layers_)
        );
    }

    label nMade = 0;
    scalar xi = 0;
    for (label k = 0; k < layers_; ++k)
    {
        xi = -(k + 0.5)*dn;
        makeLayer(model, t, xi, nextId, nMade);
    }
    newestLayer_ = xi;
}


Foam::sphOpenBoundary::flows Foam::openBoundaries::inflow::apply
(
    sphModel& model,
    const scalar t,
    const scalar dt,
    label& nextId
)
{
    flows f;
    sphCloud& cloud = model.cloud();
    cloud.clearHalo();

    // Buffer particles past the segment join the fluid
    for (label i = 0; i < cloud.nLocal(); ++i)
    {
        if (cloud.bufferOf[i] == index_ && across(cloud.position[i]) >= 0)
        {
            cloud.bufferOf[i] = -1;
            f.massIn += cloud.mass[i];
        }
    }

    addLayers(model, t, nextId, f.created);

    // The buffer moves with the prescribed velocity over the step
    const scalar u = velocity_->value(t);
    if (u < 0)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'velocity' of open boundary '" << name_ << "' in "
            << dict_.name() << ": the velocity at t = " << t << " is " << u
            << "; an inflow's normal velocity cannot be negative" << nl
            << exit(FatalIOError);
    }
    moveBuffer(model, u, dt);

    return f;
}


void Foam::openBoundaries::inflow::addLayers
(
    sphModel& model,
    const scalar t,
    label& nextId,
    label& nMade
)
{
    for (;;)
    {
        scalar ds, dn, beta;
        label nAlong;
        spacings(model, t, ds, dn, nAlong, beta);
        if (newestLayer_ < -(layers_ - 1.5)*dn)
        {
            break;
        }
        newestLayer_ -= dn;
        makeLayer(model, t, newestLayer_, nextId, nMade);
    }
}


void Foam::openBoundaries::inflow::moveBuffer
(
    sphModel& model,
    const scalar u,
    const scalar dt
)
{
    sphCloud& cloud = model.cloud();
    const vector U = u*normal_;
    for (label i = 0; i < cloud.nLocal(); ++i)
    {
        if (cloud.bufferOf[i] == index_)
        {
            cloud.velocity[i] = U;
            cloud.acceleration[i] = Zero;
            cloud.densityRate[i] = 0;
            cloud.densityRateOld[i] = 0;
        }
    }
    newestLayer_ += dt*u;
}


void Foam::openBoundaries::inflow::bufferState
(
    const sphModel& model,
    const scalar t,
    scalar& rho,
    scalar& beta
) const
{
    scalar ds, dn;
    label nAlong;
    spacings(model, t, ds, dn, nAlong, beta);
    rho = model.eos().referenceDensity()*bufferDepth(t);
}


Foam::dictionary Foam::openBoundaries::inflow::state() const
{
    dictionary d;
    d.add("particleMass", mass_);
    d.add("newestLayer", newestLayer_);
    return d;
}


void Foam::openBoundaries::inflow::restart(const dictionary& state)
{
    mass_ = state.get<scalar>("particleMass");
    newestLayer_ = state.get<scalar>("newestLayer");
}


Foam::string Foam::openBoundaries::inflow::description() const
{
    return
        "inflow, depth " + depth_->type() + ", velocity " + velocity_->type()
      + ", " + Foam::name(layers_) + " buffer layers";
}


// ************************************************************************* //
