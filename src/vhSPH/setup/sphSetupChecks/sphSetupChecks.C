/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphSetupChecks.H"
#include "finiteValues.H"
#include "sphRunChecks.H"
#include "sphDictionaryChecks.H"
#include "sphCellLocator.H"
#include "machineMemory.H"
#include "SubList.H"

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

void Foam::sphSetupChecks::checkOtherTimes(const Time& runTime)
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


void Foam::sphSetupChecks::checkSites
(
    const dictionary& setDict,
    const latticeSettings& settings,
    const boundBox& box,
    const label dim
)
{
    const scalar dx = settings.dx();
    scalar volume = 1;
    for (label k = 0; k < dim; ++k)
    {
        volume *= box.span()[k] + dx;
    }
    const scalar siteVolume =
        settings.hexagonal()
      ? 0.5*std::sqrt(3.0)*sqr(dx) : std::pow(dx, dim);
    const scalar nSites = volume/siteVolume;

    // About 300 bytes a site at the peak (measured: 283 bytes a particle
    // over 1e6 to 5e6 particles, with the sites and the cloud)
    const scalar need = 300*nSites;
    const scalar available =
        min(machineMemory::available(), machineMemory::addressSpaceLimit());
    if (nSites > 0.5*labelMax || need > available)
    {
        FatalIOErrorInFunction(setDict)
            << "dx " << dx << " in " << setDict.name() << " gives about "
            << nSites << " lattice sites in the regions' box " << box
            << ", which need about " << need/1048576.0 << " MiB; "
            << (nSites > 0.5*labelMax
              ? "more than a cloud can count (labels of 32 bits)"
              : (Foam::name(available/1048576.0) + " MiB are available").c_str())
            << nl << "    Use a larger dx, or smaller regions" << nl
            << exit(FatalIOError);
    }
}


Foam::boolList Foam::sphSetupChecks::nearWalls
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
        // (a mirror wall, symmetry plane or 'boundary mirror', has no
        // contacts: its distance decides)
        if (walls[w].isMirror() || walls[w].ghostMirror())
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


void Foam::sphSetupChecks::checkNotEmpty
(
    const dictionary& setDict,
    const latticeSettings& settings,
    const filledSites& filled
)
{
    if (filled.x.empty())
    {
        FatalIOErrorInFunction(setDict)
            << "The regions hold no lattice site of spacing " << settings.dx()
            << nl << exit(FatalIOError);
    }
}


void Foam::sphSetupChecks::checkFinite(const sphCloud& cloud)
{
    // The solver's test after a step, and the masses (which the solver
    // checks as it reads them)
    forAll(cloud.position, i)
    {
        wordList bad(sphRunChecks::nonFiniteFields(cloud, i));
        if (!isFiniteValue(cloud.mass[i]))
        {
            bad.append("mass");
        }
        if (bad.size())
        {
            FatalErrorInFunction
                << "Particle " << i << " (origId " << cloud.id[i] << "): "
                << sphDict::joinWords(bad).c_str() << " not finite (or rho"
                << " not positive): position " << cloud.position[i]
                << ", mass " << cloud.mass[i] << ", density "
                << cloud.density[i] << "; nothing is written: look at the"
                << " regions, massIterations and the bed of the set-up" << nl
                << exit(FatalError);
        }
    }
}


Foam::labelList Foam::sphSetupChecks::cellsInMesh
(
    const fvMesh& mesh,
    const sphCloud& cloud,
    const filledSites& filled,
    const PtrList<sphRegion>& regions,
    const dictionary& regionsDict,
    const dictionary* relaxationDict,
    const pointField& sites,
    const wordList& openBoundaries,
    const fileName& propertiesName
)
{
    const sphCellLocator locator(mesh);
    labelList cells(locator.findCells(cloud.position));
    forAll(cells, i)
    {
        if (cells[i] < 0 && cloud.wallOf[i] >= 0)
        {
            FatalErrorInFunction
                << "A boundary particle of a wall ('boundary particles;' in"
                << " constant/sphWalls), particle " << i << " at "
                << cloud.position[i] << ", is outside the background mesh"
                << " (bounds " << mesh.bounds() << ")" << nl
                << exit(FatalError);
        }
        if
        (
            cells[i] < 0 && relaxationDict
         && cloud.id[i] < sites.size()
         && locator.findCells(pointField(1, sites[cloud.id[i]]))[0] >= 0
        )
        {
            // The water ran out of the mesh while it was relaxed (the
            // set-up's model has no domain: the relaxation does not stop it)
            FatalIOErrorInFunction(*relaxationDict)
                << "The relaxation moved particle " << cloud.id[i]
                << " (origId) to " << cloud.position[i] << ", outside the"
                << " background mesh (bounds " << mesh.bounds() << "): the"
                << " water ran out of the domain while it was relaxed.";
            if (openBoundaries.size())
            {
                FatalIOError
                    << " The relaxation has no open boundaries ("
                    << sphDict::joinWords(openBoundaries).c_str()
                    << " of " << propertiesName << "): across them the water"
                    << " runs out as onto a dry bed. For the set-up, stand"
                    << " a mirror plane in for each (a plane wall with"
                    << " 'boundary mirror;' along it in constant/sphWalls,"
                    << " as tutorials/shallowWater/okushiri/Allrun does in"
                    << " its relax/ copy), or relax without them";
            }
            else
            {
                FatalIOError
                    << " Close the domain with walls where the water"
                    << " reaches its edge, or enlarge the mesh";
            }
            FatalIOError << nl << exit(FatalIOError);
        }
        if (cells[i] < 0)
        {
            const word& name = regions[filled.owner[cloud.id[i]]].name();
            FatalIOErrorInFunction(regionsDict.subDict(name))
                << "Region " << name << " of " << regionsDict.name()
                << " puts particle " << i << " at " << cloud.position[i]
                << ", outside the background mesh (bounds " << mesh.bounds()
                << "): make the region smaller or the mesh (blockMeshDict)"
                << " larger" << nl << exit(FatalIOError);
        }
    }
    return cells;
}


// ************************************************************************* //
