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
#include "latticeSettings.H"
#include "sphRegion.H"
#include "sphSetupChecks.H"
#include "regionFilling.H"
#include "latticeMasses.H"
#include "massCorrection.H"
#include "sphRelaxation.H"
#include "floatingPointTraps.H"
#include "wallParticles.H"
#include "sphCloudIO.H"

using namespace Foam;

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

    // The model runs here too (the lattice's masses, massIterations, the
    // relaxation): a trap would stop it at a harmless exception of a SIMD
    // lane (floatingPointTraps.H)
    floatingPointTrapsOff
    (
        "the checks of the set-up (the relaxation checks each of its steps)"
    );
    const sphModel& model = *modelPtr;
    const label dim = model.dim();
    const scalar rhoW =
        model.eos().isShallowWater() ? model.eos().referenceDensity() : 0;

    // The dictionary: the lattice and the regions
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
            "massIterations", "wallClearance", "regions", "relaxation",
            "wallLayers"
        }
    );
    const latticeSettings settings(setDict, dim);

    // The relaxation, if any; correctMasses makes the masses differ: not
    // with equalMass
    autoPtr<sphRelaxation> relaxation;
    if (setDict.found("relaxation", keyType::LITERAL))
    {
        relaxation.reset
        (
            new sphRelaxation(sphDict::subDict(setDict, "relaxation"))
        );
    }
    if (settings.equalMass() && relaxation && relaxation->correctsMasses())
    {
        FatalIOErrorInFunction(sphDict::subDict(setDict, "relaxation"))
            << "correctMasses yes (relaxation) with equalMass true in "
            << setDict.name() << ": the corrected masses differ from one"
            << " particle to the next; keep one of the two" << nl
            << exit(FatalIOError);
    }
    const dictionary& regionsDict = sphDict::subDict(setDict, "regions");
    const PtrList<sphRegion> regions
    (
        sphRegion::NewList(regionsDict, dim, rhoW)
    );
    const regionFilling filling
    (
        settings, regions, model, mesh.bounds(), regionsDict
    );
    sphSetupChecks::checkOtherTimes(runTime);
    sphSetupChecks::checkSites(setDict, settings, filling.regionsBounds(), dim);

    // The sites of the regions, each to the last region holding it, none
    // near a wall or behind it, nor (for a free-surface elevation eta) where
    // the bed is at or above eta: on one lattice, or with equal masses
    filledSites filled(regions.size());
    const scalar equalMassPerSite = filling.fill(filled);
    sphSetupChecks::checkNotEmpty(setDict, settings, filled);

    // Their masses (massFrom, equalMass), densities and regions' velocities
    const latticeMasses masses(settings, model, rhoW, equalMassPerSite);
    sphCloud cloud(masses.cloud(filled, regions));

    // The boundary particles of the walls with 'boundary particles', after
    // the fluid's
    wallParticles boundary(setDict, settings, model);
    const labelList nWallParticles
    (
        boundary.append(model, mesh.bounds(), setDict, cloud)
    );

    // Masses matching the regions' densities in the run's density solution
    if (settings.massIterations() > 0)
    {
        massCorrection(settings.massIterations())
           .correct(modelPtr.ref(), cloud, filled.rho);
        filled.setVelocities(cloud, regions);
    }

    // Relaxed to an equilibrium of the run's model, then the regions'
    // velocities
    pointField sites;          // by id: where each particle was before
    if (relaxation)
    {
        sites.setSize(cloud.size());
        forAll(cloud.id, i)
        {
            sites[cloud.id[i]] = cloud.position[i];
        }
        sphModel& m = modelPtr.ref();
        m.cloud() = cloud;
        const scalar massBefore = gSum(cloud.mass);
        Info<< "Relaxation of the cloud to rest" << nl;
        // the regions' densities where the relaxed particles see the bed
        const sphRelaxation::result r = relaxation->relax
        (
            m,
            [&](const label id, const scalar b)
            {
                return id < filled.owner.size()
                  ? regions[filled.owner[id]].rho(b) : scalar(0);
            }
        );
        Info<< "    after " << r.time << " s (" << r.steps << " steps, "
            << r.peaks << " stops): largest |a| h/c "
            << r.maxSpeed << ", " << r.maxSpeed/max(r.waveSpeed, VSMALL)
            << " of the largest wave speed "
            << (r.converged ? "(converged)" : "(not converged: more time?)")
            << nl;
        if (r.densityMismatch >= 0)
        {
            const scalar massAfter = gSum(m.cloud().mass);
            Info<< "    largest |rho - rho0|/max rho0 of the regions' densities"
                << " where the particles see the bed: " << r.densityMismatch
                << nl << "    the masses corrected (correctMasses): total "
                << massBefore << " before, " << massAfter << " after ("
                << (massAfter - massBefore)/max(massBefore, VSMALL)
                << " of it)" << nl;
        }
        if (r.nMoved)
        {
            Info<< "    " << r.nMoved << " particle(s) closer to a mirror wall"
                << " than " << sphWalls::minClearance() << " of their spacing"
                << " moved out to " << 1.5*sphWalls::minClearance() << nl;
        }
        // (stored in another order: the ids are the site indices)
        cloud = m.cloud();
        filled.setVelocities(cloud, regions);
    }

    // Finite (the traps are off), and inside the mesh
    sphSetupChecks::checkFinite(cloud);
    // (a particle outside it after a relaxation: the relaxation's doing,
    // its site being inside; it has no open boundaries)
    wordList openBoundaries;
    if (input.properties().found("openBoundaries", keyType::LITERAL))
    {
        openBoundaries = input.properties().subDict("openBoundaries").toc();
    }
    const labelList cells
    (
        sphSetupChecks::cellsInMesh
        (
            mesh, cloud, filled, regions, regionsDict,
            relaxation ? &setDict.subDict("relaxation") : nullptr, sites,
            openBoundaries, input.properties().name()
        )
    );

    // The log: the lattice, the masses and each region's particles
    masses.info(Info, filled, regions);
    boundary.info(Info, model, nWallParticles);

    // The initial cloud, through the IO layer
    sphCloudIO io(mesh, input.cloudName());
    io.beginWrite(runTime.timeName(), IOstream::ASCII);
    io.writeCloud(cloud, cells, sphCloud::initial, rhoW);
    io.endWrite();

    Info<< "Wrote " << cloud.size() << " particles to " << io.cloudDir(runTime.timeName())
        << nl << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
