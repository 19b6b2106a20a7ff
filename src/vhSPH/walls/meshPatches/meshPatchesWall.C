/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "meshPatchesWall.H"
#include "processorPolyPatch.H"
#include "PstreamReduceOps.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "polyMesh.H"
#include "wallPolyPatch.H"
#include "wordRes.H"
#include "SubField.H"
#include "unitConversion.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(meshPatchesWall, 0);
    addToRunTimeSelectionTable(sphWall, meshPatchesWall, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::meshPatchesWall::meshPatchesWall
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const polyMesh* meshPtr
)
:
    sphWall(name, dim),
    planes_()
{
    sphDict::checkKeywords(dict, {"type", "patches", "boundary"});
    readBoundary(dict, false);

    if (!meshPtr)
    {
        FatalIOErrorInFunction(dict)
            << "Wall " << name << ": meshPatches needs the background mesh"
            << nl << exit(FatalIOError);
    }
    const polyBoundaryMesh& patches = meshPtr->boundaryMesh();

    labelList selected;
    if (dict.found("patches"))
    {
        const wordRes names(dict.get<wordRes>("patches"));
        selected = patches.patchSet(names, false, true).sortedToc();
        if (selected.empty())
        {
            FatalIOErrorInFunction(dict)
                << "Wall " << name << ": no patch of the mesh matches "
                << names << " (entry 'patches' in " << dict.name() << ")" << nl
                << "    Patches: " << patches.names() << nl
                << exit(FatalIOError);
        }
    }
    else
    {
        DynamicList<label> walls;
        forAll(patches, patchi)
        {
            if (isA<wallPolyPatch>(patches[patchi]))
            {
                walls.append(patchi);
            }
        }
        selected.transfer(walls);
        if (selected.empty())
        {
            FatalIOErrorInFunction(dict)
                << "Wall " << name << ": the mesh has no patch of type wall;"
                << " name the patches with 'patches (...)'" << nl
                << exit(FatalIOError);
        }
    }

    const scalar span = max(meshPtr->bounds().mag(), SMALL);

    for (const label patchi : selected)
    {
        const polyPatch& pp = patches[patchi];
        if (isA<processorPolyPatch>(pp))
        {
            continue;       // between the processors of a parallel run
        }

        // A patch without faces on any rank is left out (in parallel a
        // rank may have none of a patch's faces: every rank has every wall)
        label first = pp.size() ? Pstream::myProcNo() : labelMax;
        reduce(first, minOp<label>());
        if (first == labelMax)
        {
            continue;
        }
        if (pp.type() == "empty" || pp.type() == "wedge" || pp.type() == "symmetry")
        {
            FatalIOErrorInFunction(dict)
                << "Wall " << name << ": patch " << pp.name() << " is of type "
                << pp.type() << " (a direction without motion, or a"
                << " constraint), not a wall; name the wall patches in"
                << " 'patches'" << nl << exit(FatalIOError);
        }
        const vectorField nf(pp.faceNormals());
        const pointField cf(pp.faceCentres());

        // The patch's planes: its faces grouped by normal and offset (a
        // box's one wall patch holds four), those of every rank in rank
        // order, so that every rank has every plane in the same order
        auto addPlane = [&]
        (
            DynamicList<vector>& normals,
            DynamicList<point>& origins,
            const vector& n,
            const point& c
        )
        {
            forAll(normals, k)
            {
                if
                (
                    mag(normals[k] - n) <= 1e-6
                 && mag((c - origins[k]) & normals[k]) <= 1e-8*span
                )
                {
                    return;
                }
            }
            normals.append(n);
            origins.append(c);
        };
        List<DynamicList<vector>> normals(Pstream::nProcs());
        List<DynamicList<point>> origins(Pstream::nProcs());
        forAll(nf, facei)
        {
            addPlane
            (
                normals[Pstream::myProcNo()], origins[Pstream::myProcNo()],
                nf[facei], cf[facei]
            );
        }
        Pstream::gatherList(normals);
        Pstream::scatterList(normals);
        Pstream::gatherList(origins);
        Pstream::scatterList(origins);
        DynamicList<vector> planeN;
        DynamicList<point> planeC;
        forAll(normals, proci)
        {
            forAll(normals[proci], k)
            {
                addPlane(planeN, planeC, normals[proci][k], origins[proci][k]);
            }
        }

        // Each plane is a whole plane wall: exact only where the domain lies
        // on the fluid's side of every one of them (a box; an L-shaped
        // domain's planes would cut its other arm)
        if (planeN.size() > 1)
        {
            const pointField& meshPoints = meshPtr->points();
            label cut = -1;
            point where(Zero);
            forAll(planeN, j)
            {
                forAll(meshPoints, pointi)
                {
                    if (((meshPoints[pointi] - planeC[j]) & planeN[j]) > 1e-8*span)
                    {
                        cut = j;
                        where = meshPoints[pointi];
                        break;
                    }
                }
                if (cut >= 0) break;
            }
            if (returnReduce(cut >= 0, orOp<bool>()))
            {
                // (the lowest rank that found one says which)
                label rank = cut >= 0 ? Pstream::myProcNo() : labelMax;
                reduce(rank, minOp<label>());
                if (rank != Pstream::myProcNo())
                {
                    cut = -1;
                    where = Zero;
                }
                reduce(cut, maxOp<label>());
                reduce(where, sumOp<vector>());
                FatalIOErrorInFunction(dict)
                    << "Wall " << name << ": patch " << pp.name()
                    << " is not planar, and the plane of its faces with normal "
                    << planeN[cut] << " through " << planeC[cut] << " cuts the"
                    << " mesh (its point " << where << " lies behind it): the"
                    << " domain is not convex, and a meshPatches wall takes each"
                    << " plane of a patch as a whole plane; describe the walls"
                    << " with polygon or polyline walls" << nl
                    << exit(FatalIOError);
            }
        }

        // Planes at less than 60 degrees to each other (the facets of a
        // curved patch) would overlap: their corrections superpose, and a
        // particle near two nearly parallel ones would count the wall twice
        forAll(planeN, j)
        {
            for (label k = 0; k < j; ++k)
            {
                if ((planeN[j] & planeN[k]) > 0.5)
                {
                    FatalIOErrorInFunction(dict)
                        << "Wall " << name << ": patch " << pp.name()
                        << " is not planar, and two of its planes, normals "
                        << planeN[k] << " and " << planeN[j] << ", meet at "
                        << radToDeg(std::acos(min(planeN[j] & planeN[k], scalar(1))))
                        << " degrees, less than 60 (a curved patch?): their"
                        << " corrections would overlap; describe it with"
                        << " circle, polygon or polyline walls" << nl
                        << exit(FatalIOError);
                }
            }
        }

        forAll(planeN, j)
        {
            // Face normals point out of the domain: the fluid is on the
            // other side
            const vector inward(project(-planeN[j]));
            if (mag(inward) < 1e-6)
            {
                FatalIOErrorInFunction(dict)
                    << "Wall " << name << ": patch " << pp.name()
                    << " is normal to a direction without motion (an empty or"
                    << " front/back patch?)" << nl << exit(FatalIOError);
            }
            planes_.append
            (
                new planeWall
                (
                    planeN.size() > 1 ? word(pp.name() + "_" + Foam::name(j)) : pp.name(),
                    planeC[j], inward/mag(inward), dim
                )
            );
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::meshPatchesWall::contacts
(
    const vectorField& x,
    const scalarField& reach,
    DynamicList<contact>& result
) const
{
    // Each plane in particle order; sphWalls sorts by particle (stably)
    forAll(planes_, i)
    {
        planes_[i].contacts(x, reach, result);
    }
}


// ************************************************************************* //
