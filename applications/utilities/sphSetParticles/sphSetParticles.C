/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Application
    sphSetParticles

Group
    grpPreProcessingUtilities

Description
    Fills regions with SPH particles on a lattice, in the spirit of
    setFields, and writes the initial cloud <startTime>/lagrangian/<cloud>/
    (the initial fields of the registry: positions, U, mass, rho, origId,
    origProcId, and depth for shallow water).

    system/sphSetParticlesDict:
    \verbatim
        lattice     square;         // square | hexagonal (2-D) | polar (2-D rings
                                    // about origin, for circular domains)
        dx          0.01;           // spacing
        origin      (0 0 0);        // lattice anchor: sites at origin + (k + 1/2) dx
        massFrom    latticeSum;     // latticeSum (exact interior density) | spacing
        wallClearance 0.5;          // no site nearer than this x dx to a
                                    // wall of constant/sphWalls (nor behind it)
        relaxation { time 10; }     // optional: relax to rest first (sphRelaxation)
        regions                     // a site belongs to the last region holding it
        {
            dam
            {
                type    box;        // box | circle | annulus | polygon (sphRegion)
                min     (0 0 0);
                max     (2 1 0);
                depth   1;          // shallow water (or rho, or eta: the
                                    // free surface over the bed of
                                    // sphProperties, depth = eta - b(x))
                U       (0 0 0);    // default (0 0 0)
            }
            column { type circle; centre (0 0 0); radius 0.5; rho 1000; }
            pond   { type annulus; centre (0 0 0); innerRadius 0.5; outerRadius 5; depth 0.5; }
            tank   { type polygon; points ((0 0 0) (1 0 0) (0 1 0)); rho 1000; }
        }
    \endverbatim
    The model (kernel, nDimensions, hRatio, the equation of state) and the
    walls come from constant/sphProperties and constant/sphWalls, read as
    the solver reads them (sphCaseInput).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IFstream.H"
#include "columnFvMesh.H"
#include "Time.H"
#include "fvMesh.H"
#include "IOdictionary.H"
#include "sphDictionaryChecks.H"
#include "sphCaseInput.H"
#include "sphCellLocator.H"
#include "sphRegion.H"
#include "particleLattice.H"
#include "sphCloudIO.H"
#include "sphRelaxation.H"
#include "IFstream.H"
#include <sys/resource.h>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The lattice entries of sphSetParticlesDict
struct latticeSettings
{
    word name;
    particleLattice::type type = particleLattice::type::square;
    scalar dx = 0;
    point origin = Zero;
    bool latticeSum = true;
    scalar clearance = 0.5;
};


latticeSettings readLattice(const dictionary& setDict, const label dim)
{
    latticeSettings s;
    s.name = sphDict::getChoiceOrDefault
    (
        setDict, "lattice", "square", {"square", "hexagonal", "polar"}
    );
    s.type =
        s.name == "square" ? particleLattice::type::square
      : s.name == "hexagonal" ? particleLattice::type::hexagonal
      : particleLattice::type::polar;
    s.dx = sphDict::getPositive(setDict, "dx");
    s.origin = setDict.getOrDefault<point>("origin", Zero);
    s.latticeSum =
        sphDict::getChoiceOrDefault
        (
            setDict, "massFrom", "latticeSum", {"latticeSum", "spacing"}
        ) == "latticeSum";
    s.clearance =
        sphDict::getInRangeOrDefault(setDict, "wallClearance", 0.5, 0, 10);

    if (s.type != particleLattice::type::square && dim != 2)
    {
        sphDict::badValue
        (
            setDict, "lattice",
            "square in a " + Foam::name(dim) + "-D case (hexagonal and polar"
            " are 2-D)",
            s.name
        );
    }
    return s;
}


PtrList<sphRegion> readRegions
(
    const dictionary& regionsDict,
    const label dim,
    const scalar rhoW
)
{
    PtrList<sphRegion> regions;
    for (const entry& e : regionsDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(regionsDict)
                << "Entry '" << e.keyword() << "' of " << regionsDict.name()
                << " is not a region dictionary" << nl << exit(FatalIOError);
        }
        regions.append(sphRegion::New(e.keyword(), e.dict(), dim, rhoW));
    }
    if (regions.empty())
    {
        FatalIOErrorInFunction(regionsDict)
            << "No regions in " << regionsDict.name() << nl << exit(FatalIOError);
    }
    return regions;
}


//- The lattice sites over the regions; in the directions without motion at
//- the mesh's mid-plane
pointField latticeSites
(
    const particleLattice& lattice,
    const PtrList<sphRegion>& regions,
    const boundBox& meshBounds,
    const label dim
)
{
    boundBox all(regions[0].bounds());
    for (const sphRegion& r : regions) all.add(r.bounds());
    if (dim < 3)
    {
        point lo(all.min()), hi(all.max());
        for (label k = dim; k < 3; ++k)
        {
            lo[k] = meshBounds.min()[k];
            hi[k] = meshBounds.max()[k];
        }
        all = boundBox(lo, hi);
    }
    return lattice.sites(all);
}


//- The lattice sites in the regions' box, about (as a real: a count that
//- would overflow a label is what this is for), and whether the machine
//- can hold them: FatalIOError on dx of setDict if not
void checkSites
(
    const dictionary& setDict,
    const latticeSettings& ls,
    const boundBox& box,
    const label dim
)
{
    scalar volume = 1;
    for (label k = 0; k < dim; ++k)
    {
        volume *= box.span()[k] + ls.dx;
    }
    const scalar siteVolume =
        ls.type == particleLattice::type::hexagonal
      ? 0.5*std::sqrt(3.0)*sqr(ls.dx) : std::pow(ls.dx, dim);
    const scalar nSites = volume/siteVolume;

    // About 300 bytes a site at the peak (measured: 283 bytes a particle
    // over 1e6 to 5e6 particles, with the sites and the cloud)
    const scalar need = 300*nSites;
    scalar available = GREAT;
    {
        IFstream is("/proc/meminfo");
        string line;
        while (is.good() && is.getLine(line))
        {
            if (line.find("MemAvailable:") == 0)
            {
                available = 1024*std::atof(line.substr(13).c_str());
                break;
            }
        }
        struct rlimit lim;
        if (getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY)
        {
            available = min(available, scalar(lim.rlim_cur));
        }
    }
    if (nSites > 0.5*labelMax || need > available)
    {
        FatalIOErrorInFunction(setDict)
            << "dx " << ls.dx << " in " << setDict.name() << " gives about "
            << nSites << " lattice sites in the regions' box " << box
            << ", which need about " << need/1048576.0 << " MiB; "
            << (nSites > 0.5*labelMax
              ? "more than a cloud can count (labels of 32 bits)"
              : (Foam::name(available/1048576.0) + " MiB are available").c_str())
            << nl << "    Use a larger dx, or smaller regions" << nl
            << exit(FatalIOError);
    }
}


//- Time directories of an earlier run besides the start time, which a rerun
//- of sphSetParticles would leave beside the new cloud (or, with startFrom
//- latestTime, write the new cloud over): vhSPHFoam would mix them with the
//- new results.  FatalIOError naming them
void checkOtherTimes(const Time& runTime)
{
    // Any time but the one written to: with startFrom latestTime the start
    // is the last result, and with startTime 0 the results come after it
    const word start(runTime.timeName());
    wordList others;
    for (const instant& t : runTime.times())
    {
        if (t.name() != start && t.name() != runTime.constant())
        {
            others.append(t.name());
        }
    }
    if (others.size())
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "The case holds " << others.size() << " time director"
            << (others.size() == 1 ? "y" : "ies") << " besides the start time "
            << start << " (startFrom/startTime of "
            << runTime.controlDict().name() << "), from an earlier run: "
            << flatOutput(SubList<word>(others, min(others.size(), label(8))))
            << (others.size() > 8 ? " ..." : "") << nl
            << "    A new initial cloud in " << start << " would be mixed"
            << " with old results (or written over one): remove them first"
            << " (foamListTimes -rm), or copy the case" << nl
            << exit(FatalIOError);
    }
}


//- Whether each site lies nearer than clearance to a wall, or behind it
boolList nearWalls
(
    const sphWalls& walls,
    const pointField& sites,
    const scalar clearance
)
{
    boolList near(sites.size(), false);
    if (walls.empty())
    {
        return near;
    }
    const scalarField reach(sites.size(), clearance);
    wallContacts contacts;
    walls.build(sites, reach, contacts);
    forAll(sites, s)
    {
        near[s] = contacts.offsets[s + 1] > contacts.offsets[s];
    }
    for (label w = 0; w < walls.size(); ++w)
    {
        if (walls[w].isMirror())
        {
            forAll(sites, s)
            {
                if (sphWalls::mirrorDistance(walls[w], sites[s]) < clearance)
                {
                    near[s] = true;
                }
            }
        }
    }
    return near;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Fill regions with SPH particles (system/sphSetParticlesDict) and"
        " write the initial cloud"
    );
    argList::noParallel();

    #include "setRootCase.H"
    #include "checkControlDict.H"
    #include "createTime.H"
    #include "createMesh.H"

    const sphCaseInput input(mesh);
    autoPtr<sphModel> modelPtr(input.newModel());
    const sphModel& model = *modelPtr;
    const label dim = model.dim();
    const scalar rhoW =
        model.eos().isShallowWater() ? model.eos().referenceDensity() : 0;

    IOdictionary setDict
    (
        IOobject
        (
            "sphSetParticlesDict", runTime.system(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );
    sphDict::checkKeywords
    (
        setDict,
        {"lattice", "dx", "origin", "massFrom", "wallClearance", "regions", "relaxation"}
    );
    const latticeSettings ls(readLattice(setDict, dim));
    const particleLattice lattice(dim, ls.type, ls.dx, ls.origin);

    const dictionary& regionsDict = sphDict::subDict(setDict, "regions");
    const PtrList<sphRegion> regions(readRegions(regionsDict, dim, rhoW));
    checkOtherTimes(runTime);
    {
        boundBox all(regions[0].bounds());
        for (const sphRegion& r : regions) all.add(r.bounds());
        checkSites(setDict, ls, all, dim);
    }

    // The sites of the regions, each to the last region holding it, none
    // near a wall or behind it (and none on a wall whatever wallClearance
    // says: the solver stops for a particle closer than
    // sphWalls::minClearance() dx), nor (for a free-surface elevation eta)
    // where the bed is at or above eta
    const pointField sites(latticeSites(lattice, regions, mesh.bounds(), dim));
    const scalar clearance = max(ls.clearance, sphWalls::minClearance());
    const boolList nearWall(nearWalls(model.walls(), sites, clearance*ls.dx));
    if (ls.clearance < sphWalls::minClearance())
    {
        const boolList nearAsSet
        (
            nearWalls(model.walls(), sites, ls.clearance*ls.dx)
        );
        label nOnWalls = 0;
        forAll(sites, s)
        {
            if (nearWall[s] && !nearAsSet[s])
            {
                bool inRegion = false;
                for (const sphRegion& r : regions)
                {
                    inRegion = inRegion || r.contains(sites[s]);
                }
                nOnWalls += inRegion;
            }
        }
        if (nOnWalls)
        {
            WarningInFunction
                << "wallClearance " << ls.clearance << " in "
                << setDict.objectPath() << " would leave " << nOnWalls
                << " site(s) on walls, closer than "
                << sphWalls::minClearance() << " dx: those are left empty"
                << endl;
        }
    }
    scalarField bed(sites.size(), Zero);
    if (!model.bed().flat())
    {
        model.bed().values(sites, sites.size(), bed);
    }
    DynamicList<point> x;
    DynamicList<label> owner;
    DynamicList<scalar> rho;
    labelList count(regions.size(), Zero), nDry(regions.size(), Zero);
    scalarField rhoMin(regions.size(), GREAT), rhoMax(regions.size(), Zero);
    label nRemoved = 0;
    forAll(sites, s)
    {
        label which = -1;
        forAll(regions, ri)
        {
            if (regions[ri].contains(sites[s])) which = ri;
        }
        if (which >= 0 && nearWall[s])
        {
            ++nRemoved;
        }
        else if (which >= 0)
        {
            const scalar r = regions[which].rho(bed[s]);
            if (!(r > 0))
            {
                ++nDry[which];
                continue;
            }
            x.append(sites[s]);
            owner.append(which);
            rho.append(r);
            ++count[which];
            rhoMin[which] = min(rhoMin[which], r);
            rhoMax[which] = max(rhoMax[which], r);
        }
    }
    const label n = x.size();
    if (n == 0)
    {
        FatalIOErrorInFunction(setDict)
            << "The regions hold no lattice site of spacing " << ls.dx << nl
            << exit(FatalIOError);
    }

    // Masses: from the kernel sum of the lattice (of the square lattice of
    // the same spacing for polar), so that the interior density is exact,
    // or from the site volume
    const particleLattice sumLattice
    (
        dim,
        ls.type == particleLattice::type::polar
      ? particleLattice::type::square : ls.type,
        ls.dx, ls.origin
    );
    const scalar h = sumLattice.smoothingLength(model.kernel(), model.hRatio());
    const scalar sum = sumLattice.kernelSum(model.kernel(), h);
    sphCloud cloud;
    cloud.setSize(n);
    cloud.position = pointField(std::move(x));
    forAll(cloud.position, i)
    {
        const sphRegion& r = regions[owner[i]];
        // polar: the ring cell's area, scaled as the square lattice's sum
        cloud.mass[i] =
            ls.type == particleLattice::type::polar
          ? rho[i]*lattice.siteVolume(cloud.position[i])
           *(ls.latticeSum ? 1/(sum*sqr(ls.dx)) : 1)
          : ls.latticeSum ? rho[i]/sum : rho[i]*lattice.siteVolume();
        cloud.density[i] = rho[i];
        cloud.velocity[i] = r.U();
        cloud.id[i] = i;
    }

    // Relaxed to an equilibrium of the run's model, then the regions'
    // velocities
    if (setDict.found("relaxation", keyType::LITERAL))
    {
        const sphRelaxation relaxation(sphDict::subDict(setDict, "relaxation"));
        sphModel& m = modelPtr.ref();
        m.cloud() = cloud;
        Info<< "Relaxation of the cloud to rest" << nl;
        const sphRelaxation::result r = relaxation.relax(m);
        Info<< "    after " << r.time << " s (" << r.steps << " steps, "
            << r.peaks << " stops): largest |a| h/c "
            << r.maxSpeed << ", " << r.maxSpeed/max(r.waveSpeed, VSMALL)
            << " of the largest wave speed "
            << (r.converged ? "(converged)" : "(not converged: more time?)")
            << nl;
        // (stored in another order: the ids are the site indices)
        cloud = m.cloud();
        forAll(cloud.position, i)
        {
            cloud.velocity[i] = regions[owner[cloud.id[i]]].U();
        }
    }


    // Inside the mesh
    const labelList cells(sphCellLocator(mesh).findCells(cloud.position));
    forAll(cells, i)
    {
        if (cells[i] < 0)
        {
            const word& name = regions[owner[cloud.id[i]]].name();
            FatalIOErrorInFunction(regionsDict.subDict(name))
                << "Region " << name << " of " << regionsDict.name()
                << " puts particle " << i << " at " << cloud.position[i]
                << ", outside the background mesh (bounds " << mesh.bounds()
                << "): make the region smaller or the mesh (blockMeshDict)"
                << " larger" << nl << exit(FatalIOError);
        }
    }

    Info<< "Lattice " << ls.name
        << ", dx " << ls.dx << ", hRatio " << model.hRatio() << ": h0 " << h
        << " (" << h/ls.dx << " dx), kernel sum x site volume "
        << sum*sumLattice.siteVolume() << nl;
    if (nRemoved)
    {
        Info<< "    " << nRemoved << " site(s) within " << clearance
            << " dx of a wall (or behind it) left empty" << nl;
    }
    forAll(regions, ri)
    {
        const sphRegion& r = regions[ri];
        const scalar massPerRho = ls.latticeSum ? 1/sum : lattice.siteVolume();
        Info<< "    " << r.name() << ": " << count[ri] << " particles";
        if (!count[ri])
        {
            Info<< nl;
        }
        else if (r.fromEta())
        {
            Info<< " under eta " << r.eta() << ", rho " << rhoMin[ri]
                << " to " << rhoMax[ri] << " (depth " << rhoMin[ri]/rhoW
                << " to " << rhoMax[ri]/rhoW << "), mass " << rhoMin[ri]*massPerRho
                << " to " << rhoMax[ri]*massPerRho << nl;
        }
        else
        {
            Info<< ", rho " << rhoMin[ri] << ", mass " << rhoMin[ri]*massPerRho
                << nl;
        }
        if (nDry[ri])
        {
            Info<< "        " << nDry[ri] << " site(s) where the bed is at or"
                << " above eta left dry" << nl;
        }
    }

    sphCloudIO io(mesh, input.cloudName());
    io.beginWrite(runTime.timeName(), IOstream::ASCII);
    io.writeCloud(cloud, cells, sphCloud::initial, rhoW);
    io.endWrite();

    Info<< "Wrote " << n << " particles to " << io.cloudDir(runTime.timeName())
        << nl << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
