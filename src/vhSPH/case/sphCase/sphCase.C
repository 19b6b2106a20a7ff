/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphCase.H"
#include "finiteValues.H"
#include "sphDictionaryChecks.H"
#include "uniformDimensionedFields.H"
#include "OSspecific.H"
#include "IFstream.H"
#include "sigFpe.H"
#include "Random.H"
#include "mathematicalConstants.H"
#include <sys/resource.h>
#include <unistd.h>
#include <cstdio>
#include <chrono>
#include <cstdlib>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphCase, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::sphCase::checkAction readAction
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::word& deflt
)
{
    return
        Foam::sphDict::getChoiceOrDefault(dict, key, deflt, {"fatal", "warn"})
     == "fatal"
      ? Foam::sphCase::checkAction::fatal
      : Foam::sphCase::checkAction::warn;
}

Foam::IOobject propertiesIO(const Foam::fvMesh& mesh, const Foam::word& name,
    const Foam::IOobject::readOption r)
{
    return Foam::IOobject
    (
        name,
        mesh.time().constant(),
        mesh,
        r,
        Foam::IOobject::NO_WRITE
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphCase::sphCase(Time& runTime, const fvMesh& mesh)
:
    runTime_(runTime),
    mesh_(mesh),
    properties_(propertiesIO(mesh, "sphProperties", IOobject::MUST_READ_IF_MODIFIED)),
    wallsDict_(propertiesIO(mesh, "sphWalls", IOobject::READ_IF_PRESENT)),
    g_(readGravity()),
    cloudName_(properties_.getOrDefault<word>("cloudName", "sphCloud")),
    model_(),
    registration_(),
    io_(mesh, cloudName_),
    meshFields_(),
    adjustTimeStep_(false),
    maxCo_(0.3),
    maxDeltaT_(GREAT),
    lastDeltaT_(0),
    firstDeltaT_(0),
    nonFinite_(checkAction::fatal),
    densityNotConverged_(checkAction::warn),
    wallCrossing_(checkAction::fatal),
    outsideMesh_(checkAction::fatal),
    minDeltaTRatio_(1e-4),
    cellTree_(),
    written_(),
    wallCrossings_(0),
    maxBehindWall_(0),
    initialTotals_(),
    backup_()
{
    // Dimensions against the mesh
    const label dim = sphDict::getLabelInRange(properties_, "nDimensions", 1, 3);
    if (dim != mesh.nSolutionD())
    {
        FatalIOErrorInFunction(properties_)
            << "nDimensions " << dim << " in " << properties_.name()
            << " does not match the mesh, which solves in "
            << mesh.nSolutionD() << " direction(s) (its empty patches)" << nl
            << exit(FatalIOError);
    }

    model_.reset
    (
        new sphModel(properties_, g_, wallsDict_, mesh.bounds(), &mesh)
    );
    registration_.reset(new sphModelObject(mesh, cloudName_, *model_));
    meshFields_.reset
    (
        new sphMeshFields(mesh, properties_, model_->eos().isShallowWater())
    );

    // Checks
    if (properties_.found("checks", keyType::LITERAL))
    {
        const dictionary& cd = sphDict::subDict(properties_, "checks");
        sphDict::checkKeywords
        (
            cd,
            {"nonFinite", "densityNotConverged", "wallCrossing",
             "outsideMesh", "minDeltaTRatio"}
        );
        nonFinite_ = readAction(cd, "nonFinite", "fatal");
        densityNotConverged_ = readAction(cd, "densityNotConverged", "warn");
        wallCrossing_ = readAction(cd, "wallCrossing", "fatal");
        outsideMesh_ = readAction(cd, "outsideMesh", "fatal");
        minDeltaTRatio_ =
            sphDict::getInRangeOrDefault(cd, "minDeltaTRatio", 1e-4, 0, 1);
    }

    // The nonFinite check reports NaN and Inf with the particle and writes
    // the state before them; a floating-point trap (FOAM_SIGFPE) would end
    // the run at the first overflow with a stack trace and no write
    if (sigFpe::active())
    {
        sigFpe::unset();
        Info<< "Floating-point traps off: NaN and Inf are caught by the"
            << " nonFinite check of constant/sphProperties" << nl << endl;
    }

    // Crossings only reported: particles behind a gamma wall are put back
    model_->setReflectCrossings(wallCrossing_ == checkAction::warn);
    model_->setDomain(mesh.bounds());

    // Time-step controls of controlDict
    const dictionary& cd = runTime.controlDict();
    adjustTimeStep_ = cd.getOrDefault<Switch>("adjustTimeStep", false);
    maxCo_ = sphDict::getInRangeOrDefault(cd, "maxCo", 0.3, 1e-6, 1);
    maxDeltaT_ = sphDict::getPositiveOrDefault(cd, "maxDeltaT", GREAT);
    if (!(runTime.deltaTValue() > 0))
    {
        sphDict::badValue(cd, "deltaT", "a positive number", Foam::name(runTime.deltaTValue()));
    }

    Info<< "SPH model" << nl
        << "    cloud               " << cloudName_ << nl
        << "    dimensions          " << dim << nl
        << "    kernel              " << properties_.get<word>("kernel") << nl
        << "    smoothing length    "
        << (model_->variableH() ? "variable (h = hRatio (m/rho)^(1/d))" : "constant")
        << ", hRatio " << model_->hRatio() << nl
        << "    equation of state   " << model_->eos().type() << nl
        << "    dissipation         " << model_->dissipation().description().c_str() << nl
        << "    walls               " << model_->walls().size() << nl;
    if (model_->periodic().any())
    {
        Info<< "    periodic lengths    " << model_->periodic().length
            << " from " << model_->periodic().origin << nl;
    }
    Info<< endl;

    start();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::sphCase::readGravity() const
{
    IOobject io(propertiesIO(mesh_, "g", IOobject::MUST_READ));
    if (!isFile(io.objectPath()))
    {
        return Zero;
    }
    uniformDimensionedVectorField g(io);
    return g.value();
}


void Foam::sphCase::start()
{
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

    const sphCloudIO::contents in = io_.read(timeName, cloud, depthToDensity);

    Info<< "Reading cloud " << cloudName_ << " at time " << timeName << ": "
        << in.size << " particles" << nl;

    checkInitialCloud();
    checkMemory(in.size);

    dictionary state;
    const bool haveState = io_.readState(timeName, state);

    if (in.restartable && haveState)
    {
        // Continue exactly: the written state, nothing re-solved
        const scalar t = state.get<scalar>("time");
        const label index = state.get<label>("timeIndex");
        lastDeltaT_ = state.get<scalar>("deltaT");
        firstDeltaT_ = state.getOrDefault<scalar>("firstDeltaT", lastDeltaT_);
        wallCrossings_ = state.getOrDefault<label>("wallCrossings", 0);
        runTime_.setTime(t, index);
        model.restart();
        model.setLastDeltaT(lastDeltaT_);
        model.setStepIndex(index);
        model.setDissipated
        (
            state.getOrDefault<scalar>("dissipatedEnergy", 0),
            state.getOrDefault<scalar>("dissipationRate", 0)
        );
        if (state.found("initialEnergy"))
        {
            initialTotals_ = model.computeTotals();
            initialTotals_.kinetic = state.get<scalar>("initialEnergy");
            initialTotals_.internal = 0;
            initialTotals_.potential = 0;
            initialTotals_.wallContact = 0;
        }
        // (timeName() would round the time to timePrecision digits)
        char exact[32];
        std::snprintf(exact, sizeof(exact), "%.17g", t);
        Info<< "Restart from the written state at time " << timeName
            << " (t = " << exact << ", time index " << index
            << ", last deltaT " << lastDeltaT_ << ")" << nl << endl;
    }
    else
    {
        Info<< "Initial density solution" << endl;
        model.initialise();
        initialTotals_ = model.computeTotals();

        const sphModel::stepStatistics& st = model.statistics();
        Info<< "    iterations mean " << st.meanIterations
            << " max " << st.density.maxIterations
            << ", neighbours min " << st.minNeighbours
            << " mean " << st.meanNeighbours
            << " max " << st.maxNeighbours << nl << endl;
        checkStep();
    }

    Info<< "Memory: " << model.bytesPerParticle() << " bytes per particle, "
        << model.bytesPerParticle()*cloud.size()/1048576.0 << " MiB for "
        << cloud.size() << " particles" << nl << endl;

    printTotals(model.computeTotals());
}


void Foam::sphCase::checkInitialCloud() const
{
    const sphModel& model = *model_;
    const sphCloud& cloud = model.cloud();
    const fileName dir(io_.cloudDir(runTime_.timeName()));
    const label n = cloud.size();

    if (n == 0)
    {
        FatalErrorInFunction
            << "The cloud " << dir << " has no particles" << nl
            << exit(FatalError);
    }

    for (label i = 0; i < n; ++i)
    {
        if (!(cloud.mass[i] > 0))
        {
            FatalErrorInFunction
                << "Particle " << cloud.id[i] << " has mass " << cloud.mass[i]
                << " in " << dir/"mass" << ": masses must be positive" << nl
                << exit(FatalError);
        }
        if (!(cloud.density[i] > 0))
        {
            FatalErrorInFunction
                << "Particle " << cloud.id[i] << " has density "
                << cloud.density[i] << " in " << dir
                << "/rho (or depth): densities must be positive" << nl
                << exit(FatalError);
        }
    }

    // Inside the background mesh
    const labelList cells(findCells());
    forAll(cells, i)
    {
        if (cells[i] < 0)
        {
            FatalErrorInFunction
                << "Particle " << cloud.id[i] << " at " << cloud.position[i]
                << " (" << dir/"positions" << ") is outside the background"
                << " mesh (bounds " << mesh_.bounds() << ")" << nl
                << "    Every particle must lie inside the mesh: enlarge the"
                << " blockMesh domain" << nl << exit(FatalError);
        }
    }

    // No particle behind a wall
    if (model.walls().size())
    {
        scalarField reach(n, GREAT);
        wallContacts contacts;
        model.walls().build(cloud.position, reach, contacts);
        const sphWalls::crossing c = model.walls().behind(contacts, cloud.position);
        if (c.count)
        {
            FatalErrorInFunction
                << "Wall '" << model.walls()[c.wall].name()
                << "' (constant/sphWalls) cuts the initial cloud: "
                << c.count << " particle(s) are behind it, e.g. particle "
                << cloud.id[c.particle] << " at "
                << cloud.position[c.particle] << ", " << -c.distance
                << " behind the wall" << nl
                << "    Check the wall's point/normal (the normal points into"
                << " the fluid) or the particle regions" << nl
                << exit(FatalError);
        }
    }
}


void Foam::sphCase::checkMemory(const label n) const
{
    // What a particle needs: its fields, its neighbour list (4 bytes an
    // entry, up to twice the entries for growth) and the step's temporaries
    const label dim = model_->dim();
    const scalar eta = model_->hRatio()*2*1.02;
    const scalar nbrs =
        dim == 1 ? 2*eta
      : dim == 2 ? constant::mathematical::pi*eta*eta
      : 4.0/3.0*constant::mathematical::pi*eta*eta*eta;
    const scalar perParticle =
        sphCloud::bytesPerParticle() + 2*4*nbrs + 200;
    const scalar need = perParticle*n;

    // What there is: the memory available, and any limit on the address
    // space
    scalar available = GREAT;
    {
        IFstream is("/proc/meminfo");
        if (is.good())
        {
            string line;
            while (is.getLine(line))
            {
                if (line.find("MemAvailable:") == 0)
                {
                    available = 1024*std::atof(line.substr(13).c_str());
                    break;
                }
            }
        }
        struct rlimit lim;
        if (getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY)
        {
            // less what the process holds already (the mesh, the libraries)
            scalar used = 0;
            IFstream st("/proc/self/statm");
            if (st.good())
            {
                scalar pages = 0;
                st >> pages;
                used = pages*sysconf(_SC_PAGESIZE);
            }
            available = min(available, scalar(lim.rlim_cur) - used);
        }
    }

    Info<< "Memory: the cloud of " << n << " particles needs about "
        << need/1048576.0 << " MiB (" << perParticle << " bytes a particle); ";
    if (available < GREAT)
    {
        Info<< available/1048576.0 << " MiB available" << nl << endl;
    }
    else
    {
        Info<< "no limit found" << nl << endl;
    }

    if (need > available)
    {
        FatalErrorInFunction
            << "Not enough memory for the cloud of " << n << " particles: it"
            << " needs about " << need/1048576.0 << " MiB and "
            << available/1048576.0 << " MiB are available (MemAvailable, or"
            << " the limit on the address space less what is in use)" << nl
            << "    Use fewer particles (a larger dx in"
            << " system/sphSetParticlesDict) or a machine with more memory"
            << nl << exit(FatalError);
    }
}


Foam::labelList Foam::sphCase::findCells() const
{
    const vectorField& x = model_->cloud().position;
    const label n = x.size();
    labelList cells(n, -1);
    const boundBox& bb = mesh_.bounds();

    // A tree of the cells once, then the look-ups in parallel; face planes
    // are exact for the convex cells of a background mesh and much cheaper
    // than the tet decomposition
    if (!cellTree_.valid())
    {
        treeBoundBox overallBb(mesh_.points());
        Random rndGen(261782);
        overallBb = overallBb.extend(rndGen, 1e-4);
        overallBb.min() -= point::uniform(ROOTVSMALL);
        overallBb.max() += point::uniform(ROOTVSMALL);
        cellTree_.reset
        (
            new indexedOctree<treeDataCell>
            (
                treeDataCell(false, mesh_, polyMesh::FACE_PLANES),
                overallBb, 8, 10, 5.0
            )
        );
    }
    const indexedOctree<treeDataCell>& tree = *cellTree_;
    // the demand-driven addressing of findCellOnFace, made before the threads
    mesh_.cells();
    mesh_.cellCells();
    mesh_.cellCentres();
    mesh_.faceAreas();
    mesh_.faceCentres();

    #pragma omp parallel for schedule(dynamic, 1024)
    for (label i = 0; i < n; ++i)
    {
        if (bb.contains(x[i]))
        {
            cells[i] = tree.findInside(x[i]);
            if (cells[i] < 0)
            {
                cells[i] = findCellOnFace(x[i]);
            }
        }
    }
    return cells;
}


Foam::label Foam::sphCase::findCellOnFace(const point& p) const
{
    // A point on a face (to round-off) is inside neither of the cells the
    // face-plane test asks about: take the cell with the nearest centre or
    // one of its neighbours if p is inside it to a tolerance
    const scalar tolerance = 1e-9*mag(mesh_.bounds().span());
    const pointIndexHit nearest = cellTree_->findNearest(p, GREAT);
    if (!nearest.hit())
    {
        return -1;
    }
    auto insideTo = [&](const label celli)
    {
        for (const label facei : mesh_.cells()[celli])
        {
            vector normal = mesh_.faceAreas()[facei];
            normal /= mag(normal) + VSMALL;
            if (mesh_.faceOwner()[facei] != celli)
            {
                normal = -normal;
            }
            if (((p - mesh_.faceCentres()[facei]) & normal) > tolerance)
            {
                return false;
            }
        }
        return true;
    };
    const label celli = nearest.index();
    if (insideTo(celli))
    {
        return celli;
    }
    for (const label cellj : mesh_.cellCells()[celli])
    {
        if (insideTo(cellj))
        {
            return cellj;
        }
    }
    return -1;
}


void Foam::sphCase::checkStep()
{
    const sphModel& model = *model_;
    const sphCloud& cloud = model.cloud();
    const sphModel::stepStatistics& st = model.statistics();
    const label n = cloud.size();

    // Non-finite values: the first particle with one (a parallel scan),
    // then what is wrong with it
    label firstBad = n;
    #pragma omp parallel for schedule(static) reduction(min:firstBad)
    for (label i = 0; i < n; ++i)
    {
        if
        (
            !isFiniteValue(cloud.position[i])
         || !isFiniteValue(cloud.velocity[i])
         || !isFiniteValue(cloud.acceleration[i])
         || !isFiniteValue(cloud.density[i]) || !(cloud.density[i] > 0)
         || !isFiniteValue(cloud.pressure[i])
        )
        {
            firstBad = min(firstBad, i);
        }
    }
    for (label i = firstBad; i < n; ++i)
    {
        wordList bad;
        if (!isFiniteValue(cloud.position[i])) bad.append("position");
        if (!isFiniteValue(cloud.velocity[i])) bad.append("U");
        if (!isFiniteValue(cloud.acceleration[i])) bad.append("acceleration");
        if (!isFiniteValue(cloud.density[i]) || !(cloud.density[i] > 0))
        {
            bad.append("rho");
        }
        if (!isFiniteValue(cloud.pressure[i])) bad.append("p");
        if (bad.size())
        {
            std::string fields;
            forAll(bad, k)
            {
                fields += (k ? ", " : "") + bad[k];
            }
            OStringStream os;
            os  << "Particle " << cloud.id[i] << " has a non-finite or"
                << " non-positive value of " << fields.c_str() << " at time "
                << runTime_.timeName() << ": position " << cloud.position[i]
                << ", U " << cloud.velocity[i]
                << ", acceleration " << cloud.acceleration[i]
                << ", rho " << cloud.density[i]
                << ", p " << cloud.pressure[i];
            fault(nonFinite_, os.str());
            break;
        }
    }

    // Density solution
    if (st.density.nUnconverged)
    {
        const label i = st.density.firstUnconverged;
        OStringStream os;
        os  << st.density.nUnconverged << " particle(s) did not reach the"
            << " density tolerance in " << st.density.maxIterations
            << " iterations; worst particle " << cloud.id[i] << " at "
            << cloud.position[i] << " with relative residual "
            << st.density.worstResidual;
        fault(densityNotConverged_, os.str());
    }

    // Walls
    if (st.behindWall.count)
    {
        wallCrossings_ += st.behindWall.count;
        maxBehindWall_ = max(maxBehindWall_, st.behindWall.count);
        const label i = st.behindWall.particle;
        OStringStream os;
        os  << st.behindWall.count << " particle(s) behind wall '"
            << model.walls()[st.behindWall.wall].name() << "' at time "
            << runTime_.timeName() << ", e.g. particle " << cloud.id[i]
            << " at " << cloud.position[i] << ", "
            << -st.behindWall.distance << " behind it";
        fault(wallCrossing_, os.str());
    }

    // The mesh: a bounding-box test each step (cheap)
    const boundBox& bb = mesh_.bounds();
    label firstOut = n;
    #pragma omp parallel for schedule(static) reduction(min:firstOut)
    for (label i = 0; i < n; ++i)
    {
        if (!bb.contains(cloud.position[i]))
        {
            firstOut = min(firstOut, i);
        }
    }
    for (label i = firstOut; i < n; ++i)
    {
        if (!bb.contains(cloud.position[i]))
        {
            OStringStream os;
            os  << "Particle " << cloud.id[i] << " at " << cloud.position[i]
                << " left the background mesh (bounds " << bb << ") at time "
                << runTime_.timeName()
                << "; enlarge the mesh or add a wall";
            fault(outsideMesh_, os.str());
            break;
        }
    }
}


void Foam::sphCase::fault(const checkAction action, const string& message)
{
    if (action == checkAction::warn)
    {
        WarningInFunction << message.c_str() << endl;
        return;
    }

    if (!backup_.valid || backup_.timeIndex == runTime_.startTimeIndex())
    {
        Info<< "The state before the fault is the start, time "
            << runTime_.timeName(runTime_.startTime().value())
            << ", already written" << endl;
    }
    else if (backup_.valid)
    {
        // Write the state of the step before the fault: its positions and
        // velocities, with the densities and forces solved for them
        sphCloud& cloud = model_->cloud();
        cloud.position = backup_.position;
        cloud.velocity = backup_.velocity;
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
            model_->setDissipated(backup_.dissipated, 0);
            runTime_.setTime(backup_.time, backup_.timeIndex);
            lastDeltaT_ = backup_.deltaT;
            writeCloud();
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

    FatalErrorInFunction
        << message.c_str() << nl
        << "    (the check can be made a warning in the 'checks' dictionary"
        << " of constant/sphProperties)" << nl
        << exit(FatalError);
}


void Foam::sphCase::saveBackup()
{
    const sphCloud& cloud = model_->cloud();
    backup_.position = cloud.position;
    backup_.velocity = cloud.velocity;
    backup_.time = runTime_.value();
    backup_.timeIndex = runTime_.timeIndex();
    backup_.deltaT = lastDeltaT_;
    backup_.dissipated = model_->dissipated();
    backup_.valid = true;
}


void Foam::sphCase::writeCloud()
{
    const sphModel& model = *model_;
    const sphCloud& cloud = model.cloud();
    const word timeName(runTime_.timeName());

    const labelList cells(findCells());
    forAll(cells, i)
    {
        if (cells[i] < 0)
        {
            WarningInFunction
                << "Particle " << cloud.id[i] << " at " << cloud.position[i]
                << " is outside the background mesh; readers of the case"
                << " will not find it" << endl;
            break;
        }
    }

    io_.beginWrite(timeName, runTime_.writeFormat());

    io_.writeCloud
    (
        cloud, cells, sphCloud::written,
        model.eos().isShallowWater() ? model.eos().referenceDensity() : 0
    );

    // What Time::writeTimeDict writes
    dictionary timeDict;
    timeDict.add("value", Time::timeName(runTime_.value(), 17));
    timeDict.add("name", string(timeName));
    timeDict.add("index", runTime_.timeIndex());
    timeDict.add("deltaT", runTime_.deltaTValue());
    timeDict.add("deltaT0", runTime_.deltaT0Value());
    io_.writeDictionary("uniform", "time", timeDict);

    // What an exact restart needs
    const sphModel::totals t0 = initialTotals_;
    dictionary state;
    state.add("time", runTime_.value());
    state.add("timeIndex", runTime_.timeIndex());
    state.add("deltaT", lastDeltaT_);
    state.add("firstDeltaT", firstDeltaT_);
    state.add("dissipatedEnergy", model.dissipated());
    state.add("dissipationRate", model.dissipationRate());
    state.add("initialEnergy", t0.energy());
    state.add("wallCrossings", wallCrossings_);
    state.add("nParticles", cloud.size());
    io_.writeDictionary("uniform", "vhSPHState", state);

    meshFields_->write(model, io_);

    io_.endWrite();

    // purgeWrite: keep the last N time directories this run wrote
    const label purge = runTime_.controlDict().getOrDefault<label>("purgeWrite", 0);
    if (written_.empty() || written_.last() != timeName)
    {
        written_.append(timeName);
    }
    if (purge > 0)
    {
        while (written_.size() > purge)
        {
            sphCloudIO::removeTimeDirectory(runTime_.path(), written_[0]);
            written_.remove(0);
        }
    }
}


void Foam::sphCase::printTotals(const sphModel::totals& t) const
{
    Info<< "Totals at time " << runTime_.timeName() << nl;
    sphModel::writeTotals(Info, t, initialTotals_.energy());
    Info<< "    wall crossings      " << wallCrossings_ << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphCase::setDeltaT()
{
    scalar dt = runTime_.deltaTValue();

    if (adjustTimeStep_)
    {
        dt = min(model_->stableDeltaT(maxCo_), maxDeltaT_);
        if (lastDeltaT_ > 0)
        {
            dt = min(dt, 1.2*lastDeltaT_);
        }
    }

    // Hit write times (absolute multiples of writeInterval) and the end
    const scalar t = runTime_.value();
    const dictionary& cd = runTime_.controlDict();
    if (cd.get<word>("writeControl") == "adjustableRunTime")
    {
        const scalar interval = cd.get<scalar>("writeInterval");
        const scalar k = std::floor(t/interval + 1e-9);

        // The next write time as the double nearest its decimal value (so
        // that 3 x 0.05 is the 0.15 an endTime or startTime of 0.15 is, and
        // a run stopped there and restarted takes the same steps)
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%.15g", (k + 1)*interval);
        const scalar remaining = std::strtod(buf, nullptr) - t;
        if (dt >= remaining*(1 - 1e-9))
        {
            dt = remaining;
        }
        else if (dt > 0.5*remaining)
        {
            dt = 0.5*remaining;
        }
    }
    const scalar toEnd = runTime_.endTime().value() - t;
    if (toEnd > 0 && dt >= toEnd*(1 - 1e-9))
    {
        dt = toEnd;
    }

    if (firstDeltaT_ == 0)
    {
        // The reference: the CFL step at the reference wave speed
        const scalar reference = model_->referenceDeltaT(maxCo_);
        firstDeltaT_ = reference < GREAT ? reference : dt;
    }
    if (adjustTimeStep_ && dt < minDeltaTRatio_*firstDeltaT_)
    {
        OStringStream os;
        os  << "The time step collapsed to " << dt << " at time "
            << runTime_.timeName() << " (reference step maxCo h/c "
            << firstDeltaT_
            << ", limit minDeltaTRatio " << minDeltaTRatio_ << ")";
        fault(checkAction::fatal, os.str());
    }

    runTime_.setDeltaT(dt, false);
    lastDeltaT_ = dt;

    const scalar Co = dt*maxCo_/max(model_->stableDeltaT(maxCo_), VSMALL);
    Info<< "Courant Number max: " << Co << nl
        << "deltaT = " << dt << endl;
}


void Foam::sphCase::evolve()
{
    if
    (
        nonFinite_ == checkAction::fatal
     || wallCrossing_ == checkAction::fatal
     || outsideMesh_ == checkAction::fatal
    )
    {
        // The state before the step, as a fault would write it
        saveBackup();
        backup_.time = runTime_.value() - runTime_.deltaTValue();
        backup_.timeIndex = runTime_.timeIndex() - 1;
    }

    if (!model_->step(runTime_.deltaTValue()))
    {
        const sphCloud& cloud = model_->cloud();
        const label i = model_->statistics().outside;
        const bool finite = isFiniteValue(cloud.position[i]);
        OStringStream os;
        if (finite)
        {
            os  << "Particle " << cloud.id[i] << " at " << cloud.position[i]
                << " left the background mesh (bounds " << mesh_.bounds()
                << ") at time " << runTime_.timeName()
                << "; enlarge the mesh or add a wall";
        }
        else
        {
            os  << "Particle " << cloud.id[i] << " has a non-finite position "
                << cloud.position[i] << " at time " << runTime_.timeName()
                << " (U " << cloud.velocity[i] << "): the forces of the last"
                << " step were not finite; reduce maxCo or deltaT, or look at"
                << " the initial velocities and the dissipation";
        }
        const checkAction action = finite ? outsideMesh_ : nonFinite_;
        fault(action, os.str());
        if (action == checkAction::warn)
        {
            FatalErrorInFunction
                << os.str().c_str() << nl << "    A particle outside the"
                << " mesh or not finite cannot be written; the run cannot"
                << " go on"
                << nl << exit(FatalError);
        }
    }

    model_->info(Info);
    const sphModel::stepStatistics& st = model_->statistics();
    if (st.nReflected)
    {
        wallCrossings_ += st.nReflected;
        WarningInFunction
            << st.nReflected << " particle(s) were behind a gamma wall at time "
            << runTime_.timeName() << " and were put back (wallCrossing warn)"
            << endl;
    }

    checkStep();
}


void Foam::sphCase::write()
{
    const bool atEnd =
        runTime_.value()
     >= runTime_.endTime().value() - 0.5*runTime_.deltaTValue();
    if (runTime_.writeTime() || atEnd)
    {
        const auto t0 = std::chrono::steady_clock::now();
        writeCloud();
        const scalar output =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        printTotals(model_->computeTotals());

        // Where the time went since the last write
        model_->writeTimes(Info, output);
        sphModel::phaseTimes& pt = model_->times();
        pt.reset();
    }
}


// ************************************************************************* //
