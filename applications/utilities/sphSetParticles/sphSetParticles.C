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
        massIterations 0;           // corrections of the masses so that the
                                    // run's density solution reproduces the
                                    // regions' density at every particle [0]
        equalMass   false;          // true: every particle of the same mass,
                                    // the spacing dx where the density is
                                    // largest and dx (rhoMax/rho)^(1/d)
                                    // elsewhere (below)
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

    equalMass: one mass m for every particle, so that regions of different
    densities (depths) are not regions of different masses (a light
    particle that a bore drives into deep water gets h = hRatio (m/rho)^(1/d)
    far below its neighbours', and the CFL step with it: damBreakWet1D at
    h1/h0 = 0.01 takes 26 times the steps, or collapses with Monaghan's
    1992 viscosity).  The wall clearance is then in units of each site's
    own spacing.  In 1-D the
    sites follow the mass along the line, M(x) = int rho dx, at
        M(x_k) = (k + 1/2) m_x,    i.e.  x_{k+1} = x_k + m_x/rho(x),
    with m_x = rhoMax dx (adjusted so that each wet stretch holds a whole
    number of particles): a region of depth d1 beside one of depth d0 has
    d0/d1 times its spacing, and the spacing follows the bed under eta.  In
    2-D and 3-D each region has its own lattice (square or hexagonal) of
    spacing dx (rhoMax/rho)^(1/d), rho the region's density (depth or rho:
    uniform in the region).  massFrom applies as for one lattice: the
    kernel sum of the lattice is the same at every spacing in units of it,
    so one mass gives each region's density.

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
    bool equalMass = false;
    scalar clearance = 0.5;
    label massIterations = 0;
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
    s.massIterations =
        sphDict::getLabelInRangeOrDefault(setDict, "massIterations", 0, 0, 1000);
    if (s.clearance < sphWalls::minClearance())
    {
        // the solver stops for a particle closer than this to a wall
        WarningInFunction
            << "wallClearance " << s.clearance << " in " << setDict.name()
            << " is below " << sphWalls::minClearance() << ": sites closer"
            << " than " << sphWalls::minClearance() << " dx to a wall are"
            << " left empty all the same" << endl;
        s.clearance = sphWalls::minClearance();
    }
    s.equalMass =
        Switch
        (
            sphDict::getChoiceOrDefault
            (
                setDict, "equalMass", "false",
                {"true", "false", "yes", "no", "on", "off"}
            )
        );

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
    if (s.equalMass && s.type == particleLattice::type::polar)
    {
        sphDict::badValue
        (
            setDict, "lattice",
            "square or hexagonal with equalMass (the polar lattice's ring"
            " cells differ in area)",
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


//- The lattice sites over a box that holds the regions; in the directions
//- without motion at the mesh's mid-plane
pointField latticeSites
(
    const particleLattice& lattice,
    boundBox all,
    const boundBox& meshBounds,
    const label dim
)
{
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


//- Whether each site lies nearer than its clearance to a wall, or behind it;
//- a site at the clearance exactly is kept (a round-off margin: a polar ring
//- at dx/2 from a circle wall kept only in part left a pond with holes at
//- its edge, which did not stay at rest; a stretch that ends at a wall keeps
//- its end sites)
boolList nearWalls
(
    const sphWalls& walls,
    const pointField& sites,
    const scalarField& clearance
)
{
    boolList near(sites.size(), false);
    if (walls.empty())
    {
        return near;
    }
    const scalarField reach((1 - 1e-9)*clearance);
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
                if (sphWalls::mirrorDistance(walls[w], sites[s]) < reach[s])
                {
                    near[s] = true;
                }
            }
        }
    }
    return near;
}


//- The particles' sites, regions and densities, and counts per region
struct filledSites
{
    DynamicList<point> x;
    DynamicList<label> owner;
    DynamicList<scalar> rho;
    labelList count;
    labelList nDry;
    scalarField rhoMin;
    scalarField rhoMax;
    label nRemoved = 0;

    explicit filledSites(const label nRegions)
    :
        count(nRegions, Zero),
        nDry(nRegions, Zero),
        rhoMin(nRegions, GREAT),
        rhoMax(nRegions, Zero)
    {}

    void append(const point& p, const label region, const scalar r)
    {
        x.append(p);
        owner.append(region);
        rho.append(r);
        ++count[region];
        rhoMin[region] = min(rhoMin[region], r);
        rhoMax[region] = max(rhoMax[region], r);
    }
};


//- The last region holding p, or -1
label lastRegionHolding(const PtrList<sphRegion>& regions, const point& p)
{
    label which = -1;
    forAll(regions, ri)
    {
        if (regions[ri].contains(p)) which = ri;
    }
    return which;
}


//- The bed's elevation at the sites (zero for a flat bed)
scalarField bedAt(const sphBed& bed, const UList<point>& sites)
{
    scalarField b(sites.size(), Zero);
    if (!bed.flat())
    {
        bed.values(sites, sites.size(), b);
    }
    return b;
}


//- Fills the sites of a lattice over the box all: each site to the last
//- region holding it (and only those of region onlyRegion if >= 0: its own
//- lattice with equalMass), none nearer than clearance to a wall or behind
//- it, nor (for a free-surface elevation eta) where the bed is at or above
//- eta
void fillLattice
(
    const particleLattice& lattice,
    const boundBox& all,
    const PtrList<sphRegion>& regions,
    const label onlyRegion,
    const sphModel& model,
    const boundBox& meshBounds,
    const scalar clearance,
    filledSites& filled
)
{
    const pointField sites(latticeSites(lattice, all, meshBounds, model.dim()));
    const boolList nearWall
    (
        nearWalls(model.walls(), sites, scalarField(sites.size(), clearance))
    );
    const scalarField bed(bedAt(model.bed(), sites));
    forAll(sites, s)
    {
        const label which = lastRegionHolding(regions, sites[s]);
        if (which < 0 || (onlyRegion >= 0 && which != onlyRegion))
        {
            continue;
        }
        if (nearWall[s])
        {
            ++filled.nRemoved;
            continue;
        }
        const scalar r = regions[which].rho(bed[s]);
        if (!(r > 0))
        {
            ++filled.nDry[which];
            continue;
        }
        filled.append(sites[s], which, r);
    }
}


//- A stretch of the line of one region and one density
struct linePiece
{
    scalar begin;
    scalar end;
    label region;
    scalar rho;
};


//- The stretches of the line that the regions fill, in order, each of one
//- density: between the regions' ends, and of at most dx/8 under eta over
//- a bed (a midpoint rule for the mass); none where the bed is at or above
//- eta
DynamicList<linePiece> linePieces
(
    const PtrList<sphRegion>& regions,
    const sphBed& bed,
    const point& midPlane,
    const scalar dx
)
{
    DynamicList<scalar> ends;
    for (const sphRegion& r : regions)
    {
        ends.append(r.bounds().min().x());
        ends.append(r.bounds().max().x());
    }
    Foam::sort(ends);

    auto at = [&midPlane](const scalar x)
    {
        return point(x, midPlane.y(), midPlane.z());
    };
    DynamicList<linePiece> pieces;
    DynamicList<point> centres;
    for (label e = 0; e + 1 < ends.size(); ++e)
    {
        const scalar a = ends[e], b = ends[e + 1];
        if (!(b > a)) continue;
        const label which = lastRegionHolding(regions, at(0.5*(a + b)));
        if (which < 0) continue;
        const label nSub =
            regions[which].fromEta() && !bed.flat()
          ? max(label(1), label(std::ceil(8*(b - a)/dx)))
          : 1;
        for (label k = 0; k < nSub; ++k)
        {
            const scalar pa = k == 0 ? a : a + (b - a)*k/nSub;
            const scalar pb = k + 1 == nSub ? b : a + (b - a)*(k + 1)/nSub;
            pieces.append(linePiece{pa, pb, which, 0});
            centres.append(at(0.5*(pa + pb)));
        }
    }
    const scalarField b(bedAt(bed, centres));
    DynamicList<linePiece> wet;
    forAll(pieces, p)
    {
        pieces[p].rho = regions[pieces[p].region].rho(b[p]);
        if (pieces[p].rho > 0) wet.append(pieces[p]);
    }
    return wet;
}


//- Fills a 1-D line with particles of equal mass: in each wet stretch
//- (pieces end to end), the sites where the mass from the stretch's start
//- M(x) = int rho dx is M_k = M_0 + (k + 1/2) mx, k = 0 .. N-1, so that
//- x_{k+1} = x_k + mx/rho(x) (mx/rho: the spacing; dx where rho is largest).
//- N is the stretch's mass in units of rhoMax dx, rounded; mx the total
//- mass over the total N, and M_0 centres the N particles in the stretch.
//- Sites nearer to a wall than clearance times their spacing are left out
//- (a stretch's first site, half a spacing from a wall at its start, is
//- kept).  Returns mx: mass (times the site length) per particle
scalar fillEqualMassLine
(
    const PtrList<sphRegion>& regions,
    const sphModel& model,
    const boundBox& meshBounds,
    const scalar dx,
    const scalar clearance,
    const dictionary& regionsDict,
    filledSites& filled
)
{
    const point midPlane(meshBounds.centre());
    const DynamicList<linePiece> pieces
    (
        linePieces(regions, model.bed(), midPlane, dx)
    );
    if (pieces.empty())
    {
        return 0;
    }
    scalar rhoMax = 0;
    for (const linePiece& p : pieces) rhoMax = max(rhoMax, p.rho);

    // The wet stretches: [first, last) of pieces end to end; their mass
    // and number of particles
    DynamicList<label> first({0});
    for (label p = 1; p < pieces.size(); ++p)
    {
        if (pieces[p].begin != pieces[p - 1].end) first.append(p);
    }
    first.append(pieces.size());
    const label nStretches = first.size() - 1;
    scalarField stretchMass(nStretches, Zero);
    labelList nParticles(nStretches, Zero);
    scalar totalMass = 0;
    label total = 0;
    for (label s = 0; s < nStretches; ++s)
    {
        for (label p = first[s]; p < first[s + 1]; ++p)
        {
            stretchMass[s] += pieces[p].rho*(pieces[p].end - pieces[p].begin);
        }
        nParticles[s] = label(std::round(stretchMass[s]/(rhoMax*dx)));
        if (nParticles[s] == 0)
        {
            const word& name = regions[pieces[first[s]].region].name();
            WarningInFunction
                << "Region " << name << " of " << regionsDict.name()
                << ": the wet stretch " << pieces[first[s]].begin << " < x < "
                << pieces[first[s + 1] - 1].end << " holds "
                << stretchMass[s]/(rhoMax*dx) << " of a particle's mass"
                << " (equalMass): left empty" << nl;
            continue;
        }
        totalMass += stretchMass[s];
        total += nParticles[s];
    }
    if (total == 0)
    {
        return 0;
    }
    const scalar mx = totalMass/total;

    DynamicList<point> lineSites;
    DynamicList<label> pieceOf;
    DynamicList<scalar> spacing;    // to the nearer neighbour (or end)
    for (label s = 0; s < nStretches; ++s)
    {
        const label firstSite = lineSites.size();
        label p = first[s];
        scalar massBefore = 0;      // of the stretch's pieces before p
        const scalar offset = 0.5*(stretchMass[s] - nParticles[s]*mx);
        for (label k = 0; k < nParticles[s]; ++k)
        {
            const scalar target = offset + (k + 0.5)*mx;
            for (;;)
            {
                const linePiece& pc = pieces[p];
                const scalar pieceMass = pc.rho*(pc.end - pc.begin);
                if (target <= massBefore + pieceMass || p + 1 == first[s + 1])
                {
                    break;
                }
                massBefore += pieceMass;
                ++p;
            }
            const linePiece& pc = pieces[p];
            const scalar x =
                min(pc.begin + (target - massBefore)/pc.rho, pc.end);
            lineSites.append(point(x, midPlane.y(), midPlane.z()));
            pieceOf.append(p);
        }
        // The spacing of a site: to its nearer neighbour, or twice the
        // gap to the stretch's end (half a particle's mass from it)
        const scalar begin = pieces[first[s]].begin;
        const scalar end = pieces[first[s + 1] - 1].end;
        for (label i = firstSite; i < lineSites.size(); ++i)
        {
            const scalar x = lineSites[i].x();
            spacing.append
            (
                min
                (
                    i > firstSite ? x - lineSites[i - 1].x() : 2*(x - begin),
                    i + 1 < lineSites.size()
                  ? lineSites[i + 1].x() - x : 2*(end - x)
                )
            );
        }
    }

    // Walls: the clearance in units of each site's own spacing
    const pointField sites(std::move(lineSites));
    const scalarField reach(clearance*scalarField(std::move(spacing)));
    const boolList nearWall(nearWalls(model.walls(), sites, reach));
    forAll(sites, i)
    {
        if (nearWall[i])
        {
            ++filled.nRemoved;
            continue;
        }
        const linePiece& pc = pieces[pieceOf[i]];
        filled.append(sites[i], pc.region, pc.rho);
    }
    return mx;
}


//- A warning when a region's lattice of the given spacing does not fit a
//- periodic length (a whole number of rows, even for hexagonal rows in y):
//- its rows would meet across the period at another spacing
void warnSeam
(
    const latticeSettings& ls,
    const sphRegion& region,
    const scalar spacing,
    const periodicBox& periodic,
    const dictionary& regionsDict
)
{
    const bool hexagonal = ls.type == particleLattice::type::hexagonal;
    for (direction k = 0; k < 3; ++k)
    {
        const scalar L = periodic.length[k];
        if (!(L > 0)) continue;
        const scalar rowSpacing =
            hexagonal && k == 1 ? 0.5*std::sqrt(3.0)*spacing : spacing;
        const scalar rows = L/rowSpacing;
        const label whole = label(std::round(rows));
        if
        (
            mag(rows - whole) > 1e-6*rows
         || whole == 0
         || (hexagonal && k == 1 && whole % 2)
        )
        {
            WarningInFunction
                << "Region " << region.name() << " of " << regionsDict.name()
                << ": its equalMass spacing " << spacing << " makes "
                << rows << " rows over the periodic length " << L
                << " in direction " << label(k)
                << ", not a whole"
                << (hexagonal && k == 1 ? " and even" : "") << " number"
                << ": a seam across the period (choose dx or the depths so"
                << " that dx (rhoMax/rho)^(1/d) divides it)" << nl;
        }
    }
}


//- Fills each region with its own lattice of spacing dx (rhoMax/rho)^(1/d)
//- (equalMass in 2-D and 3-D: the regions' densities must be uniform, from
//- depth or rho).  Returns rhoMax times the site volume at spacing dx: the
//- mass (for massFrom spacing) of every particle
scalar fillEqualMassLattices
(
    const latticeSettings& ls,
    const PtrList<sphRegion>& regions,
    const sphModel& model,
    const boundBox& meshBounds,
    const dictionary& regionsDict,
    filledSites& filled
)
{
    const label dim = model.dim();
    scalar rhoMax = 0;
    for (const sphRegion& r : regions)
    {
        if (r.fromEta())
        {
            FatalIOErrorInFunction(regionsDict.subDict(r.name()))
                << "Region " << r.name() << " of " << regionsDict.name()
                << ": equalMass in " << dim << "-D needs a uniform density"
                << " per region ('depth' or 'rho', not 'eta')" << nl
                << exit(FatalIOError);
        }
        rhoMax = max(rhoMax, r.rho(0));
    }
    forAll(regions, ri)
    {
        const scalar spacing =
            ls.dx*std::pow(rhoMax/regions[ri].rho(0), 1.0/dim);
        const particleLattice lattice(dim, ls.type, spacing, ls.origin);
        warnSeam(ls, regions[ri], spacing, model.periodic(), regionsDict);
        fillLattice
        (
            lattice, regions[ri].bounds(), regions, ri, model, meshBounds,
            ls.clearance*spacing, filled
        );
    }
    return rhoMax*particleLattice(dim, ls.type, ls.dx, ls.origin).siteVolume();
}

//- The largest |rho_I - rho0_I|/max rho0 of the model's density solution
//- against the prescribed densities rho0 (by the cloud's ids: site order)
scalar densityMismatch(const sphCloud& cloud, const UList<scalar>& rho0)
{
    scalar worst = 0, top = 0;
    for (label i = 0; i < cloud.nLocal(); ++i)
    {
        const scalar r0 = rho0[cloud.id[i]];
        worst = max(worst, mag(cloud.density[i] - r0));
        top = max(top, r0);
    }
    return worst/max(top, VSMALL);
}


//- Masses corrected so that the density solution of the run's model (its
//- kernel, h, walls and mirrors) reproduces the prescribed density at every
//- particle: where the density varies (a free surface over a bed) the
//- lattice sum with one mass per region's density is not the prescribed
//- profile, and the water would move.  A fixed point of
//-     m_I <- m_I rho0_I/rho_I(m)                                    (S1)
//- (rho = sum_J m_J W_IJ(h): smooth errors decay at once, the highest
//- frequencies of the lattice slowly)
void correctMasses
(
    sphModel& model,
    sphCloud& cloud,
    const UList<scalar>& rho0,
    const label nIter
)
{
    model.cloud() = cloud;
    model.initialise();
    Info<< "Mass correction (massIterations " << nIter << "): largest"
        << " |rho - rho0|/max rho0 of the density solution " << nl
        << "    lattice masses " << densityMismatch(model.cloud(), rho0)
        << nl;
    for (label k = 1; k <= nIter; ++k)
    {
        sphCloud& c = model.cloud();
        for (label i = 0; i < c.nLocal(); ++i)
        {
            c.mass[i] *= rho0[c.id[i]]/c.density[i];                  // (S1)
        }
        model.initialise();
        if (k == nIter || k < 4 || k % 10 == 0)
        {
            Info<< "    iteration " << k << ": "
                << densityMismatch(model.cloud(), rho0) << nl;
        }
    }
    cloud = model.cloud();
    cloud.velocity = Zero;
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
        {
            "lattice", "dx", "origin", "massFrom", "equalMass",
            "massIterations", "wallClearance", "regions", "relaxation"
        }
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
    // near a wall or behind it, nor (for a free-surface elevation eta) where
    // the bed is at or above eta: on one lattice, or with equal masses
    filledSites filled(regions.size());
    scalar equalMassPerSite = 0;    // rho times the site volume
    if (ls.equalMass && dim == 1)
    {
        equalMassPerSite =
            fillEqualMassLine
            (
                regions, model, mesh.bounds(), ls.dx, ls.clearance,
                regionsDict, filled
            );
    }
    else if (ls.equalMass)
    {
        equalMassPerSite =
            fillEqualMassLattices
            (
                ls, regions, model, mesh.bounds(), regionsDict, filled
            );
    }
    else
    {
        boundBox all(regions[0].bounds());
        for (const sphRegion& r : regions) all.add(r.bounds());
        fillLattice
        (
            lattice, all, regions, -1, model, mesh.bounds(),
            ls.clearance*ls.dx, filled
        );
    }
    const label n = filled.x.size();
    if (n == 0)
    {
        FatalIOErrorInFunction(setDict)
            << "The regions hold no lattice site of spacing " << ls.dx << nl
            << exit(FatalIOError);
    }

    // Masses: from the kernel sum of the lattice (of the square lattice of
    // the same spacing for polar), so that the interior density is exact,
    // or from the site volume.  With equalMass one for all: the kernel sum
    // of a lattice in units of its spacing is the same at any spacing, so
    // the lattice of spacing dx gives it
    const particleLattice sumLattice
    (
        dim,
        ls.type == particleLattice::type::polar
      ? particleLattice::type::square : ls.type,
        ls.dx, ls.origin
    );
    const scalar h = sumLattice.smoothingLength(model.kernel(), model.hRatio());
    const scalar sum = sumLattice.kernelSum(model.kernel(), h);
    const scalar equalMass =
        ls.latticeSum
      ? equalMassPerSite/(sum*sumLattice.siteVolume())
      : equalMassPerSite;
    sphCloud cloud;
    cloud.setSize(n);
    cloud.position = pointField(std::move(filled.x));
    const List<label> owner(std::move(filled.owner));
    const scalarField rho(std::move(filled.rho));
    forAll(cloud.position, i)
    {
        const sphRegion& r = regions[owner[i]];
        // polar: the ring cell's area, scaled as the square lattice's sum
        cloud.mass[i] =
            ls.equalMass ? equalMass
          : ls.type == particleLattice::type::polar
          ? rho[i]*lattice.siteVolume(cloud.position[i])
           *(ls.latticeSum ? 1/(sum*sqr(ls.dx)) : 1)
          : ls.latticeSum ? rho[i]/sum : rho[i]*lattice.siteVolume();
        cloud.density[i] = rho[i];
        cloud.velocity[i] = r.U();
        cloud.id[i] = i;
    }

    // Masses matching the regions' densities in the run's density solution
    if (ls.massIterations > 0)
    {
        correctMasses(modelPtr.ref(), cloud, rho, ls.massIterations);
        forAll(cloud.position, i)
        {
            cloud.velocity[i] = regions[owner[cloud.id[i]]].U();
        }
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
    if (ls.equalMass)
    {
        Info<< "    equal masses " << equalMass << ": spacing dx where the"
            << " density is largest, dx (rhoMax/rho)^(1/" << dim
            << ") elsewhere" << nl;
    }
    if (filled.nRemoved)
    {
        Info<< "    " << filled.nRemoved << " site(s) within " << ls.clearance
            << " spacing of a wall (or behind it) left empty" << nl;
    }
    const labelList& count = filled.count;
    const scalarField& rhoMin = filled.rhoMin;
    const scalarField& rhoMax = filled.rhoMax;
    forAll(regions, ri)
    {
        const sphRegion& r = regions[ri];
        const scalar massPerRho = ls.latticeSum ? 1/sum : lattice.siteVolume();
        Info<< "    " << r.name() << ": " << count[ri] << " particles";
        if (!count[ri])
        {
            Info<< nl;
        }
        else if (ls.equalMass)
        {
            // the spacing that holds the mass: (m_site/rho)^(1/d)
            Info<< ", rho " << rhoMin[ri];
            if (rhoMax[ri] > rhoMin[ri]) Info<< " to " << rhoMax[ri];
            Info<< ", spacing "
                << std::pow(equalMassPerSite/rhoMax[ri], 1.0/dim);
            if (rhoMax[ri] > rhoMin[ri])
            {
                Info<< " to " << std::pow(equalMassPerSite/rhoMin[ri], 1.0/dim);
            }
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
        if (filled.nDry[ri])
        {
            Info<< "        " << filled.nDry[ri] << " site(s) where the bed is at or"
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
