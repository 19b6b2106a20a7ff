/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphCase.H"
#include "OSspecific.H"
#include "floatingPointTraps.H"
#include "PstreamBuffers.H"
#include "PstreamReduceOps.H"
#include "Map.H"
#include "Pair.H"
#include "scopedTimer.H"
#include <chrono>
#include <cstdio>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphCase, 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphCase::sphCase(Time& runTime, const fvMesh& mesh)
:
    runTime_(runTime),
    mesh_(mesh),
    input_(mesh),
    model_(input_.newModel()),
    registration_(mesh, input_.cloudName(), *model_),
    openBoundaries_
    (
        input_.properties(), *model_, mesh.bounds(),
        runTime.startTime().value(), runTime.endTime().value()
    ),
    io_(mesh, input_.cloudName()),
    meshFields_(mesh, input_.properties(), model_->eos().isShallowWater()),
    writer_(runTime, io_, meshFields_),
    cells_(mesh),
    timeControls_(runTime),
    checks_(input_.properties()),
    initialEnergy_(0),
    lastGood_()
{
    // The nonFinite check reports NaN and Inf with the particle and writes
    // the state before them; a floating-point trap (FOAM_SIGFPE) would end
    // the run at the first overflow, or at a harmless exception of a SIMD
    // lane, with a stack trace and no write
    floatingPointTrapsOff("the nonFinite check of constant/sphProperties");

    // Crossings only reported: particles behind a gamma wall are put back
    model_->setReflectCrossings
    (
        checks_.wallCrossing() == sphRunChecks::action::warn
    );
    model_->setDomain(mesh.bounds());

    const sphModel& model = *model_;
    Info<< "SPH model" << nl
        << "    cloud               " << input_.cloudName() << nl
        << "    dimensions          " << model.dim() << nl
        << "    kernel              " << model.kernel().type() << nl
        << "    smoothing length    "
        << (model.variableH() ? "variable (h = hRatio (m/rho)^(1/d))" : "constant")
        << ", hRatio " << model.hRatio() << nl
        << "    equation of state   " << model.eos().type() << nl
        << "    dissipation         " << model.dissipation().description().c_str() << nl
        << "    bed                 " << model.bed().description().c_str() << nl;
    if (!model.bed().flat())
    {
        Info<< "    bed seen            " << model.bedSampler().description().c_str() << nl;
    }
    if (model.friction().active())
    {
        Info<< "    bed friction        " << model.friction().description().c_str() << nl;
    }
    Info
        << "    walls               " << model.walls().size() << nl;
    openBoundaries_.writeDescription(Info);
    if (model.periodic().any())
    {
        Info<< "    periodic lengths    " << model.periodic().length
            << " from " << model.periodic().origin << nl;
    }
    Info<< endl;

    start();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sphCase::start()
{
    sphRunChecks::checkTimes(runTime_);
    sphRunChecks::checkExactPositionsPrecision(runTime_);
    sphCloudIO::removeIncomplete(runTime_.path());

    // The start time's directory: OpenFOAM may have written its name with
    // more digits than its timePrecision finds again (when it raised the
    // precision to tell close times apart); then take the written name
    word timeName(runTime_.timeName());
    if (!isDir(runTime_.path()/timeName))
    {
        const instantList times(runTime_.times());
        const label closest = Time::findClosestTimeIndex(times, runTime_.value());
        if (closest >= 0 && isDir(runTime_.path()/times[closest].name()))
        {
            timeName = times[closest].name();
        }
    }
    sphModel& model = *model_;
    sphCloud& cloud = model.cloud();

    const scalar depthToDensity =
        model.eos().isShallowWater() ? model.eos().referenceDensity() : 0;

    // The memory the cloud needs, from the count its positions file starts
    // with, before it is read (a cloud too large for the machine ended
    // while being read)
    {
        const label n = io_.size(timeName);
        if (returnReduce(n >= 0, orOp<bool>()))
        {
            sphRunChecks::checkMemory
            (
                model, max(n, label(0)), io_.cloudDir(timeName)/"positions"
            );
        }
    }

    const sphCloudIO::contents in = io_.read(timeName, cloud, depthToDensity);
    const label nTotal = returnReduce(in.size, sumOp<label>());

    Info<< "Reading cloud " << input_.cloudName() << " at time " << timeName
        << ": " << nTotal << " particles";
    if (Pstream::parRun())
    {
        Info<< " on " << Pstream::nProcs() << " processors";
    }
    Info<< nl;

    dictionary stateDict;
    const bool haveState =
        returnReduce(io_.readState(timeName, stateDict), andOp<bool>());

    // (a restart goes on from particles that came near a wall in the run:
    // only a set-up's particles must keep clear of the walls)
    sphRunChecks::checkInitialCloud
    (
        model, cells_.findCells(cloud.position),
        io_.cloudDir(runTime_.timeName()), mesh_.bounds(), nTotal,
        !haveState
    );
    if (returnReduce(in.restartable, andOp<bool>()) && haveState)
    {
        // Continue exactly: the written state, nothing re-solved, the
        // particles on the ranks that computed them
        const sphRunState state(sphRunState::read(stateDict));
        model.distribute
        (
            !model.partition().setCuts(state.cutDirections, state.cutValues)
        );
        timeControls_.restart(state.deltaT, state.referenceDeltaT);
        checks_.setWallCrossings(state.wallCrossings);
        runTime_.setTime(state.time, state.timeIndex);
        openBoundaries_.restart(model, state.time, stateDict);
        model.restart();
        model.setLastDeltaT(state.deltaT);
        model.setStepIndex(state.timeIndex);
        model.setDissipated(state.dissipatedEnergy, state.dissipationRate);
        model.setFrictionWork(state.frictionWork);
        initialEnergy_ =
            stateDict.found("initialEnergy")
          ? state.initialEnergy
          : model.computeTotals().energy();

        // (timeName() would round the time to timePrecision digits)
        char exact[32];
        std::snprintf(exact, sizeof(exact), "%.17g", state.time);
        Info<< "Restart from the written state at time " << timeName
            << " (t = " << exact << ", time index " << state.timeIndex
            << ", last deltaT " << state.deltaT << ")" << nl << endl;
    }
    else
    {
        model.distribute(true);
        openBoundaries_.begin(model, runTime_.value());

        Info<< "Initial density solution" << endl;
        model.initialise();
        initialEnergy_ = model.computeTotals().energy();

        const sphModel::stepStatistics& st = model.statistics();
        Info<< "    iterations mean " << st.meanIterations
            << " max " << returnReduce(st.density.maxIterations, maxOp<label>())
            << ", neighbours min " << st.minNeighbours
            << " mean " << st.meanNeighbours
            << " max " << st.maxNeighbours << nl << endl;
        sphRunChecks::checkNeighbours(model, io_.cloudDir(timeName));

        DynamicList<sphRunChecks::fault> faults;
        checks_.checkStep(model, mesh_.bounds(), runTime_.timeName(), faults);
        act(faults);
    }

    // A fixed step above the stable one, before the first step (the start
    // is on disk: nothing is written)
    timeControls_.read();
    if (!timeControls_.adjustTimeStep())
    {
        const scalar maxCo = timeControls_.maxCo();
        DynamicList<sphRunChecks::fault> faults;
        if
        (
            checks_.unstableDeltaT
            (
                model, runTime_.deltaTValue(), model.stableDeltaT(maxCo),
                maxCo, runTime_.timeName(), faults
            )
        )
        {
            act(faults);
        }
    }

    Info<< "Memory: " << model.bytesPerParticle() << " bytes per particle, "
        << model.bytesPerParticle()*cloud.size()/1048576.0 << " MiB for "
        << cloud.size() << " particles"
        << (Pstream::parRun() ? " (on the master)" : "") << nl << endl;

    printTotals();
}


Foam::sphRunState Foam::sphCase::runState() const
{
    sphRunState state;
    state.time = runTime_.value();
    state.timeIndex = runTime_.timeIndex();
    state.deltaT = timeControls_.lastDeltaT();
    state.referenceDeltaT = timeControls_.referenceDeltaT();
    state.dissipatedEnergy = model_->dissipated();
    state.dissipationRate = model_->dissipationRate();
    state.friction = model_->friction().active();
    state.frictionWork = model_->frictionWork();
    state.initialEnergy = initialEnergy_;
    state.wallCrossings = checks_.wallCrossings();
    state.nParticles = returnReduce(model_->cloud().nLocal(), sumOp<label>());
    state.openBoundaries = openBoundaries_.state();
    if (Pstream::parRun())
    {
        state.cutDirections = model_->partition().cutDirections();
        state.cutValues = model_->partition().cutValues();
    }
    return state;
}


void Foam::sphCase::writeTime()
{
    const sphCloud& cloud = model_->cloud();
    if (!Pstream::parRun())
    {
        writer_.write(*model_, cloud, cells_.findCells(cloud.position), runState());
        return;
    }

    // A processor directory holds the particles in its part of the mesh:
    // each particle to the processor whose cells hold it (one that none
    // holds stays, and is written with a warning)
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    const labelList procs(cells_.findProcessors(cloud.position));
    List<DynamicList<label>> send(nProcs);
    DynamicList<label> keep;
    forAll(procs, i)
    {
        const label r = procs[i] < 0 ? me : procs[i];
        if (r == me)
        {
            keep.append(i);
        }
        else
        {
            send[r].append(i);
        }
    }
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    forAll(send, r)
    {
        if (send[r].size())
        {
            UOPstream os(r, pBufs);
            cloud.pack(os, send[r], sphCloud::written);
        }
    }
    labelList recvSizes;
    pBufs.finishedSends(recvSizes);
    sphCloud out(cloud);
    out.subset(keep);
    forAll(recvSizes, r)
    {
        if (recvSizes[r])
        {
            UIPstream is(r, pBufs);
            out.append(is, sphCloud::written);
        }
    }
    writer_.write(*model_, out, cells_.findCells(out.position), runState());
}


Foam::string Foam::sphCase::firstMessage(const string& local, const bool has)
{
    if (!Pstream::parRun())
    {
        return local;
    }
    List<string> messages(Pstream::nProcs());
    messages[Pstream::myProcNo()] = has ? local : string();
    Pstream::gatherList(messages);
    Pstream::scatterList(messages);
    for (const string& m : messages)
    {
        if (m.size())
        {
            return m;
        }
    }
    return string();
}


void Foam::sphCase::act(const UList<sphRunChecks::fault>& faults)
{
    // Warnings where they are found; the first fatal fault (of the lowest
    // rank that has one) stops every rank, after the last good state is
    // written
    const sphRunChecks::fault* fatal = nullptr;
    for (const sphRunChecks::fault& f : faults)
    {
        if (f.what == sphRunChecks::action::warn)
        {
            WarningInFunction << f.message.c_str() << endl;
        }
        else if (!fatal)
        {
            fatal = &f;
        }
    }
    if (!returnReduce(fatal != nullptr, orOp<bool>()))
    {
        return;
    }
    const string message(firstMessage(fatal ? fatal->message : string(), fatal));

    writeLastGoodState();

    FatalErrorInFunction
        << message.c_str() << nl
        << "    (the check can be made a warning in the 'checks' dictionary"
        << " of constant/sphProperties)" << nl
        << exit(FatalError);
}


void Foam::sphCase::writeLastGoodState()
{
    if (!lastGood_.valid || lastGood_.timeIndex == runTime_.startTimeIndex())
    {
        Info<< "The state before the fault is the start, time "
            << runTime_.timeName(runTime_.startTime().value())
            << ", already written" << endl;
        return;
    }

    // The positions and velocities before the step, with the densities and
    // forces solved for them
    sphCloud& cloud = model_->cloud();
    cloud.clearHalo();
    const bool sameOrder =
        returnReduce(cloud.id == lastGood_.id, andOp<bool>());
    if (sameOrder)
    {
        lastGood_.position.unpack(cloud.position);
        lastGood_.velocity.unpack(cloud.velocity);
    }
    else
    {
        // The step stored the particles in another order or moved them
        // between the ranks: each takes its own state, by id
        List<labelList> ids(Pstream::nProcs());
        List<vectorField> xs(Pstream::nProcs()), vs(Pstream::nProcs());
        ids[Pstream::myProcNo()] = lastGood_.id;
        xs[Pstream::myProcNo()] = lastGood_.position.unpacked();
        vs[Pstream::myProcNo()] = lastGood_.velocity.unpacked();
        Pstream::gatherList(ids);
        Pstream::gatherList(xs);
        Pstream::gatherList(vs);
        Pstream::scatterList(ids);
        Pstream::scatterList(xs);
        Pstream::scatterList(vs);
        Map<Pair<label>> where(2*cloud.size() + 1);
        forAll(ids, r)
        {
            forAll(ids[r], k)
            {
                where.set(ids[r][k], Pair<label>(r, k));
            }
        }
        forAll(cloud.id, i)
        {
            const auto iter = where.cfind(cloud.id[i]);
            if (iter.found())
            {
                const Pair<label>& rk = *iter;
                cloud.position[i] = xs[rk.first()][rk.second()];
                cloud.velocity[i] = vs[rk.first()][rk.second()];
            }
        }
    }
    forAll(cloud.density, i)
    {
        if (!(cloud.density[i] > 0) || !std::isfinite(cloud.density[i]))
        {
            cloud.density[i] = model_->eos().referenceDensity();
        }
    }
    const bool prevFatal = FatalError.throwExceptions(true);
    try
    {
        model_->initialise();
        model_->setDissipated(lastGood_.dissipated, 0);
        model_->setFrictionWork(lastGood_.frictionWork);
        runTime_.setTime(lastGood_.time, lastGood_.timeIndex);
        timeControls_.restart(lastGood_.deltaT, timeControls_.referenceDeltaT());
        writeTime();
        Info<< "Wrote the state before the fault at time "
            << runTime_.timeName() << endl;
    }
    catch (const Foam::error& err)
    {
        Info<< "Could not write the state before the fault: "
            << err.message().c_str() << endl;
    }
    FatalError.throwExceptions(prevFatal);
}


void Foam::sphCase::printTotals() const
{
    Info<< "Totals at time " << runTime_.timeName() << nl;
    sphModel::writeTotals(Info, model_->computeTotals(), initialEnergy_);
    openBoundaries_.writeTotals(Info, *model_);
    Info<< "    wall crossings      " << checks_.wallCrossings() << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphCase::setDeltaT()
{
    const scalar dt = timeControls_.nextDeltaT(*model_);

    DynamicList<sphRunChecks::fault> faults;
    if
    (
        timeControls_.adjustTimeStep()
     && checks_.collapsed
        (
            dt, timeControls_.referenceDeltaT(), runTime_.timeName(), faults
        )
    )
    {
        act(faults);
    }

    if
    (
        !timeControls_.adjustTimeStep()
     && checks_.unstableDeltaT
        (
            *model_, dt, timeControls_.stableDeltaT(), timeControls_.maxCo(),
            runTime_.timeName(), faults
        )
    )
    {
        act(faults);
    }

    runTime_.setDeltaT(dt, false);

    Info<< "Courant Number max: " << timeControls_.courantNumber(dt) << nl
        << "deltaT = " << dt << endl;
}


void Foam::sphCase::evolve()
{
    // A parallel run: every rank about as many particles, each on the rank
    // that computes it (nothing in serial)
    model_->distribute(false);

    // Inflow and outflow: particles made, joined to the fluid, removed
    // (timed as a part of the step's integration)
    {
        sphModel::phaseTimes& times = model_->times();
        scopedTimer stepTimer(times.integration);
        scopedTimer timer(times.openBoundaries);
        openBoundaries_.apply
        (
            *model_, runTime_.value() - runTime_.deltaTValue(),
            runTime_.deltaTValue()
        );
    }

    if (checks_.needsLastGoodState())
    {
        // The state before the step, as a fault would write it
        const sphCloud& cloud = model_->cloud();
        lastGood_.position.pack(cloud.position, model_->dim());
        lastGood_.velocity.pack(cloud.velocity, model_->dim());
        lastGood_.id = cloud.id;
        lastGood_.time = runTime_.value() - runTime_.deltaTValue();
        lastGood_.timeIndex = runTime_.timeIndex() - 1;
        lastGood_.deltaT = timeControls_.lastDeltaT();
        lastGood_.dissipated = model_->dissipated();
        lastGood_.frictionWork = model_->frictionWork();
        lastGood_.valid = true;
    }

    if (!model_->step(runTime_.deltaTValue()))
    {
        // A particle left the domain (on some rank)
        DynamicList<sphRunChecks::fault> faults;
        if (model_->statistics().outside >= 0)
        {
            faults.append
            (
                checks_.leftDomain(*model_, mesh_.bounds(), runTime_.timeName())
            );
        }
        act(faults);
        const string message
        (
            firstMessage(faults.size() ? faults[0].message : string(), faults.size())
        );
        FatalErrorInFunction
            << message.c_str() << nl << "    A particle outside the"
            << " mesh or not finite cannot be written; the run cannot"
            << " go on" << nl << exit(FatalError);
    }

    model_->info(Info);

    DynamicList<sphRunChecks::fault> faults;
    checks_.countReflected(*model_, runTime_.timeName(), faults);
    checks_.checkStep(*model_, mesh_.bounds(), runTime_.timeName(), faults);
    act(faults);
}


void Foam::sphCase::write()
{
    const bool atEnd =
        runTime_.value()
     >= runTime_.endTime().value() - 0.5*runTime_.deltaTValue();
    // Every rank writes if any does: a writeNowSignal (SIGUSR1) that comes
    // between Time's reduction of the signal flags and its check of them
    // makes that rank alone take the step as a write time (OpenFOAM v1912,
    // Time::operator++), and the ranks' writes (collective) then wait for
    // each other forever (tests/40-parallel hung so on 2026-12-24)
    if (returnReduce(runTime_.writeTime() || atEnd, orOp<bool>()))
    {
        const auto t0 = std::chrono::steady_clock::now();
        writeTime();
        const scalar output =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        printTotals();

        // Where the time went since the last write, and on which rank
        model_->writeTimes(Info, output);
        if (Pstream::parRun())
        {
            model_->writeProcessors(Info);
        }
        model_->times().reset();
    }
}


// ************************************************************************* //
