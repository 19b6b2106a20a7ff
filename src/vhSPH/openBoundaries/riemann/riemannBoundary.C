/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "riemannBoundary.H"
#include <omp.h>
#include "sphModel.H"
#include "shallowWater.H"
#include "sphDictionaryChecks.H"
#include "PstreamReduceOps.H"
#include "orderedSum.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace openBoundaries
{
    defineTypeNameAndDebug(riemann, 0);
    addToRunTimeSelectionTable(sphOpenBoundary, riemann, dictionary);
}
}


const Foam::Enum<Foam::openBoundaries::riemann::depthMeaning>
Foam::openBoundaries::riemann::depthMeaningNames
({
    { depthMeaning::incident, "incident" },
    { depthMeaning::total, "total" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::openBoundaries::riemann::riemann
(
    const word& name,
    const dictionary& dict,
    const label index,
    const label dim
)
:
    inflow(name, dict, index, dim, false),
    depthIs_
    (
        sphDict::getEnumOrDefault
        (
            dict_, "depthIs", depthMeaningNames, depthMeaning::incident
        )
    ),
    probe_(sphDict::getPositiveOrDefault(dict_, "probe", 0)),
    stillDepth_(sphDict::getPositiveOrDefault(dict_, "stillDepth", 0)),
    bufferDepth_(0)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::openBoundaries::riemann::bufferDepth(const scalar t) const
{
    return bufferDepth_;
}


void Foam::openBoundaries::riemann::fluidInside
(
    const sphModel& model,
    const scalar t,
    const scalar xiProbe,
    scalar& uIn,
    scalar& dIn
) const
{
    scalar ds, dn, beta;
    label nAlong;
    spacings(model, t, ds, dn, nAlong, beta);
    const scalar hProbe = model.hRatio()*dn;
    const scalar rhoW = model.eos().referenceDensity();
    const sphKernel& kernel = model.kernel();

    // (summed in the order of the particles' ids: the same on any number of
    // ranks and threads, and the same in parallel as in serial; so each
    // thread gathers its terms in a list of its own, in any order)
    const sphCloud& cloud = model.cloud();
    const label n = cloud.nLocal();
    List<orderedSum<3>> found(1);
    #pragma omp parallel
    {
        #pragma omp single
        found.setSize(omp_get_num_threads());
        orderedSum<3>& mine = found[omp_get_thread_num()];
        #pragma omp for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            const point& x = cloud.position[i];
            if (cloud.bufferOf[i] >= 0 || !beside(x))
            {
                continue;
            }
            const scalar w =
                kernel.W(mag(across(x) - xiProbe), hProbe)
               *cloud.mass[i]/cloud.density[i];
            if (w > 0)
            {
                mine.add
                (
                    cloud.id[i],
                    {w, w*(cloud.velocity[i] & normal_), w*cloud.density[i]/rhoW}
                );
            }
        }
    }
    orderedSum<3> sums;
    for (const orderedSum<3>& part : found)
    {
        sums.append(part);
    }
    const orderedSum<3>::terms total(sums.sums());
    const scalar sumW = total[0], sumWu = total[1], sumWd = total[2];
    if (!(sumW > 0))
    {
        FatalIOErrorInFunction(dict_)
            << "Open boundary '" << name_ << "' in " << dict_.name()
            << ": no fluid within the kernel's reach of the probe "
            << xiProbe << " past the segment at t = " << t
            << " (the fluid inside is needed for the outgoing Riemann"
            << " invariant)" << nl << exit(FatalIOError);
    }
    uIn = sumWu/sumW;
    dIn = sumWd/sumW;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::openBoundaries::riemann::keywords() const
{
    wordList k(sphOpenBoundary::keywords());
    k.append
    (
        wordList
        (
            {
                "depth", "depthCoeffs", "depthIs", "stillDepth",
                "particleMass", "layers", "probe"
            }
        )
    );
    return k;
}


Foam::sphOpenBoundary::flows Foam::openBoundaries::riemann::apply
(
    sphModel& model,
    const scalar t,
    const scalar dt,
    label& nextId
)
{
    const auto* sw =
        dynamic_cast<const equationsOfState::shallowWater*>(&model.eos());
    if (!sw)
    {
        FatalIOErrorInFunction(dict_)
            << "Open boundary '" << name_ << "' in " << dict_.name()
            << ": type riemann needs the shallowWater equation of state,"
            << " not " << model.eos().type() << nl << exit(FatalIOError);
    }
    const scalar g = sw->g();

    // The invariants at the segment: the incident wave's coming in, the
    // fluid's (as it is at t) going out
    // (R- at the segment extrapolated linearly from probes xi_p and 2 xi_p
    // inside: R- taken at one probe would be that of a time xi_p/c later,
    // which reflects a fraction of order omega xi_p/c)
    scalar ds, dn, beta;
    label nAlong;
    spacings(model, t, ds, dn, nAlong, beta);
    const scalar xiProbe = probe_ > 0 ? probe_ : model.hRatio()*dn;
    scalar u1, d1, u2, d2;
    fluidInside(model, t, xiProbe, u1, d1);
    fluidInside(model, t, 2*xiProbe, u2, d2);
    const scalar R1 = u1 - 2*std::sqrt(g*max(d1, scalar(0)));
    const scalar R2 = u2 - 2*std::sqrt(g*max(d2, scalar(0)));
    const scalar db = depth_->value(t);
    const scalar cb = std::sqrt(g*max(db, scalar(0)));
    const scalar Rout = 2*R1 - R2;
    scalar uB;
    if (depthIs_ == depthMeaning::total)
    {
        // The depth held at d_b; the outgoing invariant R- = u_B - 2 c_B
        // the fluid's
        uB = Rout + 2*cb;
        bufferDepth_ = db;
    }
    else
    {
        // R+ of the simple wave d_b running into still water d_0
        const scalar c0 = std::sqrt(g*stillDepth_);
        const scalar Rin = 2*(cb - c0) + 2*cb;
        uB = 0.5*(Rin + Rout);
        bufferDepth_ = sqr(0.25*(Rin - Rout))/g;
    }

    flows f;
    sphCloud& cloud = model.cloud();
    cloud.clearHalo();

    spacings(model, t, ds, dn, nAlong, beta);
    const scalar farthest = -(layers_ + 0.5)*dn;

    // Fluid that has left joins the buffer; buffer past the segment joins
    // the fluid; buffer too far upstream is removed
    const label n = cloud.nLocal();
    DynamicList<label> keep(n);
    for (label i = 0; i < n; ++i)
    {
        const point& x = cloud.position[i];
        const scalar xi = across(x);
        if (cloud.bufferOf[i] < 0)
        {
            if (xi < 0 && beside(x))
            {
                cloud.bufferOf[i] = index_;
                f.massOut += cloud.mass[i];
            }
        }
        else if (cloud.bufferOf[i] == index_)
        {
            if (xi >= 0)
            {
                cloud.bufferOf[i] = -1;
                f.massIn += cloud.mass[i];
            }
            else if (xi < farthest)
            {
                ++f.removed;
                continue;
            }
        }
        keep.append(i);
    }
    if (f.removed)
    {
        cloud.subset(keep);
    }
    while (newestLayer_ < farthest)
    {
        newestLayer_ += dn;
    }

    addLayers(model, t, nextId, f.created);
    moveBuffer(model, uB, dt);

    return f;
}


void Foam::openBoundaries::riemann::begin
(
    sphModel& model,
    const scalar t,
    label& nextId
)
{
    if (!(stillDepth_ > 0))
    {
        stillDepth_ = depth_->value(t);
    }
    bufferDepth_ = depth_->value(t);
    beginBuffer(model, t, nextId);
}


Foam::dictionary Foam::openBoundaries::riemann::state() const
{
    dictionary d(inflow::state());
    d.add("stillDepth", stillDepth_);
    d.add("bufferDepth", bufferDepth_);
    return d;
}


void Foam::openBoundaries::riemann::restart(const dictionary& state)
{
    inflow::restart(state);
    stillDepth_ = state.get<scalar>("stillDepth");
    bufferDepth_ = state.get<scalar>("bufferDepth");
}


Foam::string Foam::openBoundaries::riemann::description() const
{
    return
        (
            depthIs_ == depthMeaning::total
          ? "riemann (total depth d_b " + depth_->type()
          + " held, the velocity from the outgoing invariant u - 2 sqrt(g d)), "
          : "riemann (incident wave d_b " + depth_->type()
          + ", outgoing waves absorbed by the invariant u - 2 sqrt(g d)), "
        )
      + Foam::name(layers_) + " buffer layers";
}


// ************************************************************************* //
