/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphRunChecks.H"
#include "finiteValues.H"
#include "sphDictionaryChecks.H"
#include "IFstream.H"
#include "OStringStream.H"
#include "mathematicalConstants.H"
#include "particleRelations.H"
#include "PstreamReduceOps.H"
#include "PstreamCombineReduceOps.H"
#include "OSspecific.H"
#include "Time.H"
#include "machineMemory.H"
#include <unistd.h>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::sphRunChecks::action>
Foam::sphRunChecks::actionNames
({
    { action::fatal, "fatal" },
    { action::warn, "warn" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphRunChecks::sphRunChecks(const dictionary& sphProperties)
:
    nonFinite_(action::fatal),
    densityNotConverged_(action::warn),
    wallCrossing_(action::fatal),
    outsideMesh_(action::fatal),
    unstableDeltaT_(action::fatal),
    minDeltaTRatio_(1e-4),
    aboveStableStep_(false),
    wallCrossings_(0),
    maxBehindWall_(0)
{
    if (sphProperties.found("checks", keyType::LITERAL))
    {
        const dictionary& cd = sphDict::subDict(sphProperties, "checks");
        sphDict::checkKeywords
        (
            cd,
            {"nonFinite", "densityNotConverged", "wallCrossing",
             "outsideMesh", "unstableDeltaT", "minDeltaTRatio"}
        );
        nonFinite_ =
            sphDict::getEnumOrDefault(cd, "nonFinite", actionNames, action::fatal);
        densityNotConverged_ =
            sphDict::getEnumOrDefault
            (
                cd, "densityNotConverged", actionNames, action::warn
            );
        wallCrossing_ =
            sphDict::getEnumOrDefault(cd, "wallCrossing", actionNames, action::fatal);
        outsideMesh_ =
            sphDict::getEnumOrDefault(cd, "outsideMesh", actionNames, action::fatal);
        unstableDeltaT_ =
            sphDict::getEnumOrDefault(cd, "unstableDeltaT", actionNames, action::fatal);
        minDeltaTRatio_ =
            sphDict::getInRangeOrDefault(cd, "minDeltaTRatio", 1e-4, 0, 1);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::sphRunChecks::needsLastGoodState() const
{
    return
        nonFinite_ == action::fatal
     || wallCrossing_ == action::fatal
     || outsideMesh_ == action::fatal;
}


void Foam::sphRunChecks::checkTimes(const Time& runTime)
{
    const dictionary& cd = runTime.controlDict();
    const scalar start = runTime.startTime().value();
    const scalar end = runTime.endTime().value();
    if (runTime.stopAt() != Time::stopAtControls::saEndTime)
    {
        return;
    }
    const word startFrom(cd.getOrDefault<word>("startFrom", "startTime"));
    const std::string from
    (
        startFrom == "latestTime"
      ? "the latest time directory (startFrom latestTime)"
      : startFrom == "firstTime"
      ? "the first time directory (startFrom firstTime)"
      : "startTime (startFrom startTime)"
    );
    if (end < start - 1e-12*max(mag(start), scalar(1)))
    {
        FatalIOErrorInFunction(cd)
            << "endTime " << end << " in " << cd.name() << " is before the"
            << " start time " << runTime.timeName(start) << ", "
            << from.c_str() << ": the run would end before its first step" << nl
            << "    Set endTime later than the start time" << nl
            << exit(FatalIOError);
    }
    if (end <= start)
    {
        Info<< "Nothing to run: endTime " << end << " (" << cd.name()
            << ") is the start time, " << from.c_str() << nl << endl;
    }
}


void Foam::sphRunChecks::checkExactPositionsPrecision(const Time& runTime)
{
    // (the solver writes exactPositions with 17 digits itself; OpenFOAM's
    // utilities write them as any vector field)
    const unsigned digits = IOstream::defaultPrecision();
    if
    (
        !Pstream::parRun() || runTime.writeFormat() != IOstream::ASCII
     || digits >= 17
    )
    {
        return;
    }
    WarningInFunction
        << runTime.controlDict().name() << ": writeFormat ascii with"
        << " writePrecision " << digits << nl
        << "    decomposePar and reconstructPar write the particles'"
        << " exactPositions with " << digits << " digits: a run started"
        << " from decomposePar's" << nl
        << "    processor directories starts from positions rounded to "
        << digits << " digits, and differs from the serial run in the"
        << " last digits" << nl
        << "    (and so does a serial restart from reconstructPar's)."
        << " writePrecision 17, or writeFormat binary, keeps them exact"
        << endl;
}


void Foam::sphRunChecks::checkInitialCloud
(
    const sphModel& model,
    const labelList& cells,
    const fileName& dir,
    const boundBox& meshBounds,
    const label nTotal,
    const bool setUp
)
{
    const sphCloud& cloud = model.cloud();
    const label n = cloud.size();

    if (nTotal == 0)
    {
        FatalErrorInFunction
            << "The cloud " << dir << " has no particles" << nl;
        if (Pstream::parRun())
        {
            // decomposePar reads a cloud's positions only where
            // uniform/lagrangian/<cloud>/cloudProperties says "geometry
            // positions"; without that file it looks for barycentric
            // coordinates and, finding none, writes no particles
            FatalError
                << "    (on every processor; if the undecomposed case has"
                << " particles, check that decomposePar found them: it"
                << " reads their positions only when <time>/uniform/lagrangian/"
                << dir.name() << "/cloudProperties, written by sphSetParticles"
                << " beside the cloud, says geometry positions)" << nl;
        }
        FatalError << exit(FatalError);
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

    // Boundary particles only of walls of boundary particles, and those
    // walls with theirs
    {
        const sphWalls& walls = model.walls();
        labelList count(walls.size(), Zero);
        for (label i = 0; i < n; ++i)
        {
            const label w = cloud.wallOf[i];
            if (w < 0)
            {
                continue;
            }
            if (w >= walls.size() || !walls[w].boundaryParticles())
            {
                FatalErrorInFunction
                    << "Particle " << cloud.id[i] << " is a boundary particle"
                    << " of wall " << w << " (" << dir/"wallOf" << "), but "
                    << (w < walls.size()
                      ? "wall '" + walls[w].name() + "' of constant/sphWalls"
                        " is not 'boundary particles'"
                      : "constant/sphWalls has " + Foam::name(walls.size())
                      + " walls")
                    << nl << "    Run sphSetParticles again after changing"
                    << " the walls" << nl << exit(FatalError);
            }
            ++count[w];
        }
        Pstream::listCombineGather(count, plusEqOp<label>());
        Pstream::listCombineScatter(count);
        forAll(walls, w)
        {
            if (walls[w].boundaryParticles() && count[w] == 0)
            {
                FatalErrorInFunction
                    << "Wall '" << walls[w].name() << "' (constant/sphWalls)"
                    << " is 'boundary particles', but the cloud " << dir
                    << " has none of its boundary particles (wallOf)" << nl
                    << "    Run sphSetParticles, which makes them, after"
                    << " setting the walls" << nl << exit(FatalError);
            }
        }
    }

    // Inside the background mesh
    forAll(cells, i)
    {
        if (cells[i] < 0)
        {
            FatalErrorInFunction
                << "Particle " << cloud.id[i] << " at " << cloud.position[i]
                << " (" << dir/"positions" << ") is outside the background"
                << " mesh (bounds " << meshBounds << ")" << nl
                << "    Every particle must lie inside the mesh: enlarge the"
                << " blockMesh domain" << nl << exit(FatalError);
        }
    }

    // No particle behind a wall
    if (model.walls().size())
    {
        scalarField reach(n, GREAT);
        wallContacts contacts;
        model.walls().build(cloud.position, reach, contacts, cloud.wallOf);
        const sphWalls::crossing c =
            model.walls().behind(contacts, cloud.position, cloud.wallOf);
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

        // None on a wall, in a set-up's cloud (a restart goes on from
        // particles that came near a wall in the run): closer than a tenth
        // of its spacing (m/rho)^(1/d) a particle meets its own mirror
        // image, or the contact barrier (and the gamma correction at a
        // distance of 0), and the first steps collapse
        if (setUp)
        {
            const sphWalls& walls = model.walls();
            const scalar ratio = sphWalls::minClearance();
            label worst = -1, worstWall = -1;
            scalar worstDistance = GREAT, worstSpacing = 1;
            auto consider = [&](const label i, const label w, const scalar y)
            {
                const scalar spacing = particleRelations::spacing
                (
                    cloud.mass[i], cloud.density[i], model.dim()
                );
                if
                (
                    y < ratio*spacing
                 && (worst < 0 || y/spacing < worstDistance/worstSpacing)
                )
                {
                    worst = i;
                    worstWall = w;
                    worstDistance = y;
                    worstSpacing = spacing;
                }
            };
            for (label i = 0; i < n; ++i)
            {
                for (label k = contacts.offsets[i]; k < contacts.offsets[i + 1]; ++k)
                {
                    consider(i, contacts.wall[k], contacts.distance[k]);
                }
            }
            forAll(walls, w)
            {
                if (walls[w].isMirror() || walls[w].ghostMirror())
                {
                    for (label i = 0; i < n; ++i)
                    {
                        if (cloud.wallOf[i] < 0)
                        {
                            consider(i, w, sphWalls::mirrorDistance(walls[w], cloud.position[i]));
                        }
                    }
                }
            }
            if (worst >= 0)
            {
                FatalErrorInFunction
                    << "Particle " << cloud.id[worst] << " at "
                    << cloud.position[worst] << " (" << dir/"positions" << ") is"
                    << " on wall '" << walls[worstWall].name()
                    << "' (constant/sphWalls): " << worstDistance << " from it,"
                    << " less than " << ratio << " of its spacing "
                    << worstSpacing << " ((m/rho)^(1/d)); it would meet its own"
                    << " mirror image or the wall's contact barrier, and the"
                    << " time step would collapse" << nl
                    << "    Leave a clearance between the particles and the walls:"
                    << " wallClearance in system/sphSetParticlesDict (sites closer"
                    << " than " << ratio << " dx are always left empty), or move"
                    << " the particle" << nl << exit(FatalError);
            }
        }
    }
}


Foam::scalar Foam::sphRunChecks::bytesPerParticle(const sphModel& model)
{
    // The neighbour list: one label an entry, the entries within the
    // search radius 2h(1 + margin) at the lattice's density, h = hRatio dx
    const label dim = model.dim();
    const scalar eta = model.hRatio()*2*1.02;
    const scalar nbrs =
        dim == 1 ? 2*eta
      : dim == 2 ? constant::mathematical::pi*eta*eta
      : 4.0/3.0*constant::mathematical::pi*eta*eta*eta;

    // The rest, measured (peak RSS less that of a small cloud, over clouds
    // of 5e5 to 5e6 particles in 1, 2 and 3 D: 401, 491, 595 and 693 bytes
    // a particle at 5.3, 22, 52 and 78 neighbours): the search's keys,
    // order, radii and tree, the contacts, the positions and velocities kept
    // for a fault's write, the reading's and the step's temporaries
    const scalar other = 180;

    // Lists kept over steps (neighbourSkin > 0): the pairs within (1 + skin)
    // of the radius, the neighbours among them (the lists above are
    // these), and the build's points, radii, ids and moves (96 bytes a
    // particle, measured with the 2-D wet dam of 1e6 particles at skin 0.2:
    // the peak 715 bytes a particle against 492 without this term, when
    // the neighbours were also held apart; 80 since the build's points and
    // radii are kept in single precision, listReuse)
    const scalar skin = model.keptListSkin();
    const scalar lists =
        skin > 0 ? sizeof(label)*nbrs*pow(1 + skin, dim) + 80 : sizeof(label)*nbrs;

    return sphCloud::bytesPerParticle() + lists + other;
}


void Foam::sphRunChecks::checkMemory
(
    const sphModel& model,
    const label n,
    const fileName& file
)
{
    const scalar perParticle = bytesPerParticle(model);
    const scalar need = perParticle*n;
    const scalar MiB = 1048576.0;

    // What the process holds already (the mesh, the libraries): resident
    // and in the address space
    scalar resident = 0, addressSpace = 0;
    {
        IFstream st("/proc/self/statm");
        if (st.good())
        {
            scalar size = 0, rss = 0;
            st >> size >> rss;
            addressSpace = size*sysconf(_SC_PAGESIZE);
            resident = rss*sysconf(_SC_PAGESIZE);
        }
    }

    // What there is: the memory available to this machine, and any limit on
    // the address space of this process
    const scalar available = machineMemory::available();
    const scalar addressSpaceLimit = machineMemory::addressSpaceLimit();
    const scalar limit =
        addressSpaceLimit < GREAT ? addressSpaceLimit - addressSpace : GREAT;

    // The processors on this machine share its memory: their needs add up
    // (every processor takes part)
    scalar needHere = need;
    if (Pstream::parRun())
    {
        List<string> hosts(Pstream::nProcs());
        List<scalar> needs(Pstream::nProcs());
        hosts[Pstream::myProcNo()] = hostName();
        needs[Pstream::myProcNo()] = need;
        Pstream::gatherList(hosts);
        Pstream::gatherList(needs);
        Pstream::scatterList(hosts);
        Pstream::scatterList(needs);
        needHere = 0;
        forAll(hosts, proci)
        {
            if (hosts[proci] == hosts[Pstream::myProcNo()])
            {
                needHere += needs[proci];
            }
        }
    }

    Info<< "Memory: the cloud of " << returnReduce(n, sumOp<label>())
        << " particles needs about " << returnReduce(need, sumOp<scalar>())/MiB
        << " MiB (" << perParticle << " bytes a particle) on top of the "
        << resident/MiB << " MiB in use"
        << (Pstream::parRun() ? " on the master" : "") << ": a peak of about "
        << (resident + need)/MiB << " MiB";
    if (available < GREAT)
    {
        Info<< "; " << available/MiB << " MiB available";
    }
    if (limit < GREAT)
    {
        Info<< ", " << limit/MiB << " MiB left in the address space";
    }
    Info<< nl << endl;

    if (needHere > available || need > limit)
    {
        const bool machine = needHere > available;
        FatalErrorInFunction
            << "Not enough memory for the cloud of " << n << " particles ("
            << file << "): it needs about "
            << (machine ? needHere : need)/MiB << " MiB and "
            << (machine ? available : limit)/MiB << " MiB are available ("
            << (machine ? "MemAvailable" : "the limit on the address space"
                " less what is in use")
            << (machine && needHere > need ? ", shared by the processors on"
                " this machine" : "")
            << "); nothing was read or written" << nl
            << "    Use fewer particles (a larger dx in"
            << " system/sphSetParticlesDict) or a machine with more memory"
            << nl << exit(FatalError);
    }
}


void Foam::sphRunChecks::checkNeighbours
(
    const sphModel& model,
    const fileName& dir
)
{
    // (nNeighbours counts the particle itself)
    const sphCloud& cloud = model.cloud();
    label nAlone = 0, first = -1;
    for (label i = 0; i < cloud.nLocal(); ++i)
    {
        if (cloud.nNeighbours[i] <= 1)
        {
            if (first < 0) first = i;
            ++nAlone;
        }
    }
    const label nTotal = returnReduce(cloud.nLocal(), sumOp<label>());
    const label nAloneTotal = returnReduce(nAlone, sumOp<label>());
    if (nAloneTotal == 0)
    {
        return;
    }
    if (nAloneTotal == nTotal)
    {
        FatalErrorInFunction
            << "No particle of the cloud " << dir << " (" << nTotal
            << " particle(s)) has a neighbour within its support 2h, h = "
            << "hRatio (m/rho)^(1/d): SPH sums over neighbours (about 20"
            << " a particle in 2-D at hRatio 1.3)" << nl
            << "    A cloud needs many particles, with masses (" << dir/"mass"
            << ") of rho dx^d for their spacing dx: make it with"
            << " sphSetParticles" << nl << exit(FatalError);
    }
    if (first >= 0)
    {
        WarningInFunction
            << nAlone << " particle(s) of the cloud " << dir
            << " have no neighbour within their support 2h at the start,"
            << " e.g. particle " << cloud.id[first] << " at "
            << cloud.position[first] << " (a stray particle in the"
            << " positions?)" << endl;
    }
}



Foam::wordList Foam::sphRunChecks::nonFiniteFields
(
    const sphCloud& cloud,
    const label i
)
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
    if (!isFiniteValue(cloud.smoothingLength[i])) bad.append("h");
    return bad;
}


Foam::label Foam::sphRunChecks::firstNonFinite
(
    const sphCloud& cloud,
    const label n,
    label& nBad
)
{
    label firstBad = n;
    label firstBadDensity = n;
    label count = 0;
    #pragma omp parallel for schedule(static) reduction(min:firstBad, firstBadDensity) reduction(+:count)
    for (label i = 0; i < n; ++i)
    {
        const bool badDensity =
            !isFiniteValue(cloud.density[i]) || !(cloud.density[i] > 0)
         || !isFiniteValue(cloud.smoothingLength[i]);
        if
        (
            badDensity
         || !isFiniteValue(cloud.position[i])
         || !isFiniteValue(cloud.velocity[i])
         || !isFiniteValue(cloud.acceleration[i])
         || !isFiniteValue(cloud.pressure[i])
        )
        {
            firstBad = min(firstBad, i);
            ++count;
        }
        if (badDensity)
        {
            firstBadDensity = min(firstBadDensity, i);
        }
    }
    nBad = count;
    return firstBadDensity < n ? firstBadDensity : firstBad;
}


void Foam::sphRunChecks::checkStep
(
    const sphModel& model,
    const boundBox& meshBounds,
    const word& timeName,
    DynamicList<fault>& faults
)
{
    const sphCloud& cloud = model.cloud();
    const sphModel::stepStatistics& st = model.statistics();
    const label n = cloud.size();

    // Non-finite values: the first particle with one, and what is wrong
    // with it
    label nBad = 0;
    const label i = firstNonFinite(cloud, n, nBad);
    if (i < n)
    {
        const wordList bad(nonFiniteFields(cloud, i));
        std::string fields;
        forAll(bad, k)
        {
            fields += (k ? ", " : "") + bad[k];
        }
        OStringStream os;
        os  << "Particle " << cloud.id[i] << " has a non-finite or"
            << " non-positive value of " << fields.c_str() << " at time "
            << timeName << ": position " << cloud.position[i]
            << ", U " << cloud.velocity[i]
            << ", acceleration " << cloud.acceleration[i]
            << ", rho " << cloud.density[i]
            << ", p " << cloud.pressure[i]
            << ", h " << cloud.smoothingLength[i]
            << ", wall correction Gamma " << cloud.wallGamma[i];
        if (nBad > 1)
        {
            os  << nl << "    (" << nBad << " particles have such values";
            if
            (
                !isFiniteValue(cloud.density[i]) || !(cloud.density[i] > 0)
             || !isFiniteValue(cloud.smoothingLength[i])
            )
            {
                os  << "; this is the first whose density is, where it"
                    << " began: the forces carry it to the neighbours";
            }
            os  << ")";
        }
        faults.append({nonFinite_, os.str()});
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
        faults.append({densityNotConverged_, os.str()});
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
            << timeName << ", e.g. particle " << cloud.id[i]
            << " at " << cloud.position[i] << ", "
            << -st.behindWall.distance << " behind it";
        faults.append({wallCrossing_, os.str()});
    }

    // The mesh: a bounding-box test each step (cheap)
    const boundBox& bb = meshBounds;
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
                << timeName
                << "; enlarge the mesh or add a wall";
            faults.append({outsideMesh_, os.str()});
            break;
        }
    }
}


Foam::sphRunChecks::fault Foam::sphRunChecks::leftDomain
(
    const sphModel& model,
    const boundBox& meshBounds,
    const word& timeName
) const
{
    const sphCloud& cloud = model.cloud();
    const label i = model.statistics().outside;
    const bool finite = isFiniteValue(cloud.position[i]);
    OStringStream os;
    if (finite)
    {
        os  << "Particle " << cloud.id[i] << " at " << cloud.position[i]
            << " left the background mesh (bounds " << meshBounds
            << ") at time " << timeName
            << "; enlarge the mesh or add a wall";
    }
    else
    {
        os  << "Particle " << cloud.id[i] << " has a non-finite position "
            << cloud.position[i] << " at time " << timeName
            << " (U " << cloud.velocity[i] << "): the forces of the last"
            << " step were not finite; reduce maxCo or deltaT, or look at"
            << " the initial velocities and the dissipation";
    }
    return {finite ? outsideMesh_ : nonFinite_, os.str()};
}


void Foam::sphRunChecks::countReflected
(
    const sphModel& model,
    const word& timeName,
    DynamicList<fault>& faults
)
{
    // (on every rank: the count is the total over the ranks)
    const sphWalls::crossing& r = model.statistics().reflected;
    const label n = returnReduce(model.statistics().nReflected, sumOp<label>());
    if (n)
    {
        wallCrossings_ += n;
        OStringStream os;
        os  << n << " particle(s) were behind a gamma wall at time "
            << timeName << " and were put back (wallCrossing warn in the"
            << " checks of constant/sphProperties)";
        if (r.particle >= 0)
        {
            const sphCloud& cloud = model.cloud();
            os  << ", e.g. particle " << cloud.id[r.particle] << ", "
                << -r.distance << " behind wall '"
                << model.walls()[r.wall].name() << "' (constant/sphWalls),"
                << " put back at " << cloud.position[r.particle];
        }
        faults.append({action::warn, os.str()});
    }
}


bool Foam::sphRunChecks::unstableDeltaT
(
    const sphModel& model,
    const scalar dt,
    const scalar stableDeltaT,
    const scalar maxCo,
    const word& timeName,
    DynamicList<fault>& faults
)
{
    if (!(dt > stableDeltaT*(1 + 1e-9)))
    {
        aboveStableStep_ = false;
        return false;
    }
    if (aboveStableStep_ && unstableDeltaT_ == action::warn)
    {
        return false;
    }
    aboveStableStep_ = true;

    // The particle of the smallest h/(c + |v|) (eq. 62), on the rank that
    // has it
    const sphCloud& cloud = model.cloud();
    label worst = -1;
    scalar worstScale = GREAT;
    for (label i = 0; i < cloud.nLocal(); ++i)
    {
        const scalar s =
            particleRelations::cflTimeScale
            (
                cloud.smoothingLength[i], cloud.soundSpeed[i], mag(cloud.velocity[i])
            );
        if (s < worstScale)
        {
            worst = i;
            worstScale = s;
        }
    }
    const scalar cflScale = returnReduce(worstScale, minOp<scalar>());
    if (worst < 0 || worstScale > cflScale)
    {
        return true;
    }

    const label i = worst;
    OStringStream os;
    os  << "The fixed time step deltaT " << dt << " (entry deltaT of"
        << " system/controlDict, adjustTimeStep no) is above the stable step "
        << stableDeltaT << " at time " << timeName << ": Courant number "
        << dt/stableDeltaT*maxCo << " for maxCo " << maxCo << "; the CFL"
        << " limit maxCo h/(c + |v|) (eq. 62) is " << maxCo << " x "
        << cloud.smoothingLength[i] << "/(" << cloud.soundSpeed[i] << " + "
        << mag(cloud.velocity[i]) << ") = " << maxCo*worstScale
        << " for particle " << cloud.id[i] << " at " << cloud.position[i];
    if (stableDeltaT < maxCo*worstScale*(1 - 1e-9))
    {
        os  << ", and the contact barrier of the walls or the viscous limit"
            << " gives " << stableDeltaT;
    }
    os  << nl << "    Reduce deltaT, or set adjustTimeStep yes (the step then"
        << " follows the CFL limit)";
    faults.append({unstableDeltaT_, os.str()});
    return true;
}


bool Foam::sphRunChecks::collapsed
(
    const scalar dt,
    const scalar reference,
    const word& timeName,
    DynamicList<fault>& faults
) const
{
    if (dt < minDeltaTRatio_*reference)
    {
        OStringStream os;
        os  << "The time step collapsed to " << dt << " at time "
            << timeName << " (reference step maxCo h/c " << reference
            << ", limit minDeltaTRatio " << minDeltaTRatio_ << ")";
        faults.append({action::fatal, os.str()});
        return true;
    }
    return false;
}


// ************************************************************************* //
