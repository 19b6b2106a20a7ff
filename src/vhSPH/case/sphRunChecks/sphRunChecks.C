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
#include <sys/resource.h>
#include <unistd.h>
#include <cstdlib>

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
    minDeltaTRatio_(1e-4),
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
             "outsideMesh", "minDeltaTRatio"}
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


void Foam::sphRunChecks::checkInitialCloud
(
    const sphModel& model,
    const labelList& cells,
    const fileName& dir,
    const boundBox& meshBounds,
    const label nTotal
)
{
    const sphCloud& cloud = model.cloud();
    const label n = cloud.size();

    if (nTotal == 0)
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


void Foam::sphRunChecks::checkMemory(const sphModel& model, const label n)
{
    // What a particle needs: its fields, its neighbour list (4 bytes an
    // entry, up to twice the entries for growth) and the step's temporaries
    const label dim = model.dim();
    const scalar eta = model.hRatio()*2*1.02;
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
                << timeName << ": position " << cloud.position[i]
                << ", U " << cloud.velocity[i]
                << ", acceleration " << cloud.acceleration[i]
                << ", rho " << cloud.density[i]
                << ", p " << cloud.pressure[i];
            faults.append({nonFinite_, os.str()});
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
    const label n = model.statistics().nReflected;
    if (n)
    {
        wallCrossings_ += n;
        OStringStream os;
        os  << n << " particle(s) were behind a gamma wall at time "
            << timeName << " and were put back (wallCrossing warn)";
        faults.append({action::warn, os.str()});
    }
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
