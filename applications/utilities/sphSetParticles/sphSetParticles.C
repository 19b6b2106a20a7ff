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
    (positions, U, mass, rho, and depth for shallow water).

    system/sphSetParticlesDict:
    \verbatim
        lattice     square;         // square | hexagonal (2-D) | polar (2-D rings
                                    // about origin, for circular domains)
        dx          0.01;           // spacing
        origin      (0 0 0);        // lattice anchor: sites at origin + (k + 1/2) dx
        massFrom    latticeSum;     // latticeSum (exact interior density) | spacing
        wallClearance 0.5;          // no site nearer than this x dx to a
                                    // wall of constant/sphWalls (nor behind it)
        regions                     // a site belongs to the last region holding it
        {
            dam
            {
                type    box;        // box | circle | annulus | polygon
                min     (0 0 0);
                max     (2 1 0);
                depth   1;          // shallow water (or rho)
                U       (0 0 0);    // default (0 0 0)
            }
            column { type circle; centre (0 0 0); radius 0.5; rho 1000; }
            pond   { type annulus; centre (0 0 0); innerRadius 0.5; outerRadius 5; depth 0.5; }
            tank   { type polygon; points ((0 0 0) (1 0 0) (0 1 0)); rho 1000; }
        }
    \endverbatim
    kernel, nDimensions, hRatio and the equation of state come from
    constant/sphProperties.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "sphDictionaryChecks.H"
#include "Time.H"
#include "fvMesh.H"
#include "columnFvMesh.H"
#include "IOdictionary.H"
#include "sphDictionaryChecks.H"
#include "sphKernel.H"
#include "particleLattice.H"
#include "sphCloudIO.H"
#include "equationOfState.H"
#include "uniformDimensionedFields.H"
#include "OSspecific.H"
#include "sphWalls.H"
#include "polygonWall.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- A region of the dictionary
struct region
{
    word name;
    word type;
    boundBox bounds;
    point centre = Zero;
    scalar radius = 0;
    scalar innerRadius = 0;
    pointField polygon;
    scalar rho = 0;
    vector U = Zero;
    label count = 0;

    bool contains(const point& p, const label dim) const
    {
        if (type == "box")
        {
            for (label k = 0; k < dim; ++k)
            {
                if (p[k] < bounds.min()[k] || p[k] >= bounds.max()[k]) return false;
            }
            return true;
        }
        const scalar r = std::hypot(p.x() - centre.x(), p.y() - centre.y());
        if (type == "circle")
        {
            return r < radius;
        }
        if (type == "annulus")
        {
            return r >= innerRadius && r < radius;
        }
        return walls::polygon::inside(polygon, p);
    }
};


region readRegion
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const scalar rhoW
)
{
    region r;
    r.name = name;
    r.type = sphDict::getChoice(dict, "type", {"box", "circle", "annulus", "polygon"});

    wordList keys({"type", "U", "rho"});
    if (rhoW > 0) keys.append("depth");

    if (r.type == "box")
    {
        keys.append(wordList({"min", "max"}));
        r.bounds = boundBox(dict.get<point>("min"), dict.get<point>("max"));
        for (label k = 0; k < dim; ++k)
        {
            if (!(r.bounds.max()[k] > r.bounds.min()[k]))
            {
                OStringStream os;
                os << r.bounds.max() << " with min " << r.bounds.min();
                sphDict::badValue
                (
                    dict, "max",
                    "greater than min in every direction of motion", os.str()
                );
            }
        }
    }
    else if (r.type == "circle" || r.type == "annulus")
    {
        if (dim != 2)
        {
            FatalIOErrorInFunction(dict)
                << "Region " << name << ": " << r.type << " is a 2-D region" << nl
                << exit(FatalIOError);
        }
        r.centre = dict.get<point>("centre");
        if (r.type == "circle")
        {
            keys.append(wordList({"centre", "radius"}));
            r.radius = sphDict::getPositive(dict, "radius");
        }
        else
        {
            keys.append(wordList({"centre", "innerRadius", "outerRadius"}));
            r.innerRadius = sphDict::getNonNegative(dict, "innerRadius");
            r.radius = sphDict::getPositive(dict, "outerRadius");
            if (!(r.radius > r.innerRadius))
            {
                sphDict::badValue(dict, "outerRadius", "greater than innerRadius", Foam::name(r.radius));
            }
        }
        r.bounds = boundBox
        (
            r.centre - vector(r.radius, r.radius, 0),
            r.centre + vector(r.radius, r.radius, 0)
        );
    }
    else
    {
        if (dim != 2)
        {
            FatalIOErrorInFunction(dict)
                << "Region " << name << ": polygon is a 2-D region" << nl
                << exit(FatalIOError);
        }
        keys.append("points");
        r.polygon = dict.get<pointField>("points");
        if (r.polygon.size() < 3)
        {
            sphDict::badValue(dict, "points", "at least 3 points", Foam::name(r.polygon.size()));
        }
        r.bounds = boundBox(r.polygon);
    }
    sphDict::checkKeywords(dict, keys);

    const bool hasRho = dict.found("rho", keyType::LITERAL);
    const bool hasDepth = rhoW > 0 && dict.found("depth", keyType::LITERAL);
    if (hasRho == hasDepth)
    {
        FatalIOErrorInFunction(dict)
            << "Region " << name << " in " << dict.name() << " needs "
            << (rhoW > 0 ? "one of 'depth' or 'rho'" : "'rho'")
            << (hasRho ? " (not both)" : "") << nl << exit(FatalIOError);
    }
    r.rho = hasRho ? sphDict::getPositive(dict, "rho") : rhoW*sphDict::getPositive(dict, "depth");
    r.U = dict.getOrDefault<vector>("U", Zero);
    return r;
}

} // End anonymous namespace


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

    IOdictionary properties
    (
        IOobject("sphProperties", runTime.constant(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
    IOdictionary setDict
    (
        IOobject("sphSetParticlesDict", runTime.system(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
    sphDict::checkKeywords
    (
        setDict, {"lattice", "dx", "origin", "massFrom", "wallClearance", "regions"}
    );

    const label dim = sphDict::getLabelInRange(properties, "nDimensions", 1, 3);
    if (dim != mesh.nSolutionD())
    {
        FatalIOErrorInFunction(properties)
            << "nDimensions " << dim << " in " << properties.name()
            << " does not match the mesh, which solves in "
            << mesh.nSolutionD() << " direction(s)" << nl << exit(FatalIOError);
    }
    const word cloudName(properties.getOrDefault<word>("cloudName", "sphCloud"));
    const scalar hRatio = sphDict::getPositiveOrDefault(properties, "hRatio", 1.3);
    autoPtr<sphKernel> kernel(sphKernel::New(properties, dim));

    vector g(Zero);
    {
        IOobject gIO("g", runTime.constant(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE);
        if (isFile(gIO.objectPath()))
        {
            g = uniformDimensionedVectorField(gIO).value();
        }
    }
    autoPtr<equationOfState> eos(equationOfState::New(properties, g));
    const scalar rhoW = eos->isShallowWater() ? eos->referenceDensity() : 0;

    const word latticeName
    (
        sphDict::getChoiceOrDefault
        (
            setDict, "lattice", "square", {"square", "hexagonal", "polar"}
        )
    );
    const particleLattice::type latticeType =
        latticeName == "square" ? particleLattice::type::square
      : latticeName == "hexagonal" ? particleLattice::type::hexagonal
      : particleLattice::type::polar;
    const scalar dx = sphDict::getPositive(setDict, "dx");
    const point origin = setDict.getOrDefault<point>("origin", Zero);
    const bool calibrate =
        sphDict::getChoiceOrDefault(setDict, "massFrom", "latticeSum", {"latticeSum", "spacing"})
     == "latticeSum";

    const scalar clearance =
        sphDict::getInRangeOrDefault(setDict, "wallClearance", 0.5, 0, 10);

    if (latticeType != particleLattice::type::square && dim != 2)
    {
        sphDict::badValue
        (
            setDict, "lattice",
            "square in a " + Foam::name(dim) + "-D case (hexagonal and polar"
            " are 2-D)",
            latticeName
        );
    }

    const particleLattice lattice(dim, latticeType, dx, origin);

    // The walls, to keep sites off them
    IOdictionary wallsDict
    (
        IOobject("sphWalls", runTime.constant(), mesh, IOobject::READ_IF_PRESENT, IOobject::NO_WRITE)
    );
    const sphWalls walls(wallsDict, dim, &mesh);

    // Regions
    const dictionary& regionsDict = sphDict::subDict(setDict, "regions");
    List<region> regions;
    for (const entry& e : regionsDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(regionsDict)
                << "Entry '" << e.keyword() << "' of " << regionsDict.name()
                << " is not a region dictionary" << nl << exit(FatalIOError);
        }
        regions.append(readRegion(e.keyword(), e.dict(), dim, rhoW));
    }
    if (regions.empty())
    {
        FatalIOErrorInFunction(regionsDict)
            << "No regions in " << regionsDict.name() << nl << exit(FatalIOError);
    }

    // Sites of the union of the regions; each to the last region holding it
    boundBox all(regions[0].bounds);
    for (const region& r : regions) all.add(r.bounds);
    if (dim < 3)
    {
        // Directions without motion: the particles at the mesh's mid-plane
        const boundBox& mb = mesh.bounds();
        point lo(all.min()), hi(all.max());
        for (label k = dim; k < 3; ++k)
        {
            lo[k] = mb.min()[k];
            hi[k] = mb.max()[k];
        }
        all = boundBox(lo, hi);
    }
    const pointField sites(lattice.sites(all));

    // Sites too near a wall or behind it
    boolList nearWall(sites.size(), false);
    label nRemoved = 0;
    if (walls.size())
    {
        const scalarField reach(sites.size(), clearance*dx);
        wallContacts contacts;
        walls.build(sites, reach, contacts);
        forAll(sites, s)
        {
            if (contacts.offsets[s + 1] > contacts.offsets[s])
            {
                nearWall[s] = true;
            }
        }
        for (label w = 0; w < walls.size(); ++w)
        {
            if (walls[w].isMirror())
            {
                const Pair<vector> plane(walls[w].mirrorPlane());
                forAll(sites, s)
                {
                    const scalar y = (sites[s] - plane.first()) & plane.second();
                    if (y < clearance*dx) nearWall[s] = true;
                }
            }
        }
    }

    DynamicList<point> x;
    DynamicList<label> owner;
    forAll(sites, s)
    {
        label which = -1;
        forAll(regions, ri)
        {
            if (regions[ri].contains(sites[s], dim)) which = ri;
        }
        if (which >= 0 && nearWall[s])
        {
            ++nRemoved;
        }
        else if (which >= 0)
        {
            x.append(sites[s]);
            owner.append(which);
            ++regions[which].count;
        }
    }
    const label n = x.size();
    if (n == 0)
    {
        FatalIOErrorInFunction(setDict)
            << "The regions hold no lattice site of spacing " << dx << nl
            << exit(FatalIOError);
    }

    // Masses
    // The lattice sum (of the square lattice of the same spacing for polar)
    const particleLattice sumLattice
    (
        dim,
        latticeType == particleLattice::type::polar
      ? particleLattice::type::square : latticeType,
        dx, origin
    );
    const scalar h = sumLattice.smoothingLength(*kernel, hRatio);
    const scalar sum = sumLattice.kernelSum(*kernel, h);
    sphCloud cloud;
    cloud.setSize(n);
    cloud.position = pointField(std::move(x));
    forAll(cloud.position, i)
    {
        const region& r = regions[owner[i]];
        // polar: the ring cell's area, scaled as the square lattice's sum
        cloud.mass[i] =
            latticeType == particleLattice::type::polar
          ? r.rho*lattice.siteVolume(cloud.position[i])
           *(calibrate ? 1/(sum*sqr(dx)) : 1)
          : calibrate ? r.rho/sum : r.rho*lattice.siteVolume();
        cloud.density[i] = r.rho;
        cloud.velocity[i] = r.U;
        cloud.id[i] = i;
    }

    // Inside the mesh
    labelList cells(n, -1);
    forAll(cells, i)
    {
        cells[i] = mesh.findCell(cloud.position[i]);
        if (cells[i] < 0)
        {
            FatalIOErrorInFunction(regionsDict.subDict(regions[owner[i]].name))
                << "Region " << regions[owner[i]].name << " of "
                << regionsDict.name() << " puts particle " << i
                << " at " << cloud.position[i] << ", outside the background"
                << " mesh (bounds " << mesh.bounds() << "): make the region"
                << " smaller or the mesh (blockMeshDict) larger" << nl
                << exit(FatalIOError);
        }
    }

    Info<< "Lattice " << latticeName
        << ", dx " << dx << ", hRatio " << hRatio << ": h0 " << h
        << " (" << h/dx << " dx), kernel sum x site volume "
        << sum*sumLattice.siteVolume() << nl;
    if (nRemoved)
    {
        Info<< "    " << nRemoved << " site(s) within " << clearance
            << " dx of a wall (or behind it) left empty" << nl;
    }
    for (const region& r : regions)
    {
        Info<< "    " << r.name << ": " << r.count << " particles, rho " << r.rho
            << ", mass " << (calibrate ? r.rho/sum : r.rho*lattice.siteVolume())
            << nl;
    }

    sphCloudIO io(mesh, cloudName);
    io.beginWrite(runTime.timeName(), IOstream::ASCII);
    io.writeCloud(cloud, cells, sphCloud::initial, rhoW);
    io.endWrite();

    Info<< "Wrote " << n << " particles to " << io.cloudDir(runTime.timeName())
        << nl << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
