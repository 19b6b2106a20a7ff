/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphMeshFields.H"
#include "sphModel.H"
#include "sphCloudIO.H"
#include "neighbourSearch.H"
#include "volFields.H"
#include "calculatedFvPatchFields.H"
#include "emptyFvPatch.H"

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::wordList Foam::sphMeshFields::names
({
    "depth", "rho", "p", "U", "smoothingLength", "volumeFraction"
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Boundary values from the cells next to them
template<class Type>
void setBoundaryFromCells
(
    Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>& fld
)
{
    auto& bf = fld.boundaryFieldRef();
    forAll(bf, patchi)
    {
        if (!Foam::isA<Foam::emptyFvPatch>(bf[patchi].patch()))
        {
            bf[patchi] == bf[patchi].patchInternalField();
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphMeshFields::sphMeshFields
(
    const fvMesh& mesh,
    const dictionary& dict,
    const bool shallowWater
)
:
    mesh_(mesh),
    fields_(dict.getOrDefault<wordList>("meshFields", wordList()))
{
    wordList allowed;
    std::string allowedNames;
    for (const word& f : names)
    {
        if (f != "depth" || shallowWater)
        {
            allowedNames += (allowed.empty() ? "" : " ") + f;
            allowed.append(f);
        }
    }
    forAll(fields_, i)
    {
        const word& f = fields_[i];
        if (!allowed.found(f))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown field '" << f << "' in entry 'meshFields' of "
                << dict.name()
                << (f == "depth" ? " (depth needs the shallowWater equation"
                    " of state)" : "")
                << "; expected some of (" << allowedNames.c_str() << ")" << nl
                << exit(FatalIOError);
        }
        if (fields_.find(f) != i)
        {
            FatalIOErrorInFunction(dict)
                << "Field '" << f << "' is listed twice in entry 'meshFields'"
                << " of " << dict.name() << nl << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphMeshFields::write(const sphModel& model, sphCloudIO& io) const
{
    if (!active())
    {
        return;
    }

    const sphCloud& cloud = model.cloud();
    const sphKernel& kernel = model.kernel();
    const label dim = model.dim();
    const label nP = cloud.size();
    const scalar support = kernel.supportRadius();

    // The mirror ghosts of the particles where they are now
    const scalarField reach(support*cloud.smoothingLength);
    sphGhosts ghosts;
    DynamicList<label> ghostIds;
    model.walls().buildGhosts(cloud.position, reach, cloud.id, ghosts, ghostIds);
    const label nG = ghosts.size();

    // One search over particles, ghosts and cell centres: a centre, of
    // radius 0, lists the particles within their own kernel radius of it
    const vectorField& centres = mesh_.C().primitiveField();
    const label nC = centres.size();
    const label nPoints = nP + nG + nC;
    vectorField points(nPoints);
    scalarField radius(nPoints, Zero);
    labelList ids(nPoints);
    label idBase = 0;
    for (label i = 0; i < nP; ++i)
    {
        points[i] = cloud.position[i];
        radius[i] = reach[i];
        ids[i] = cloud.id[i];
        idBase = max(idBase, ids[i] + 1);
    }
    for (label g = 0; g < nG; ++g)
    {
        points[nP + g] = ghosts.position[g];
        radius[nP + g] = reach[ghosts.parent[g]];
        ids[nP + g] = ghostIds[g];
        idBase = max(idBase, ids[nP + g] + 1);
    }
    for (label c = 0; c < nC; ++c)
    {
        points[nP + nG + c] = centres[c];
        ids[nP + nG + c] = idBase + c;
    }
    neighbourSearch search(dim, model.periodic(), model.walls().mirrors());
    search.build(points, radius, ids);
    const List<imageTransform>& images = search.images();

    // Shepard sums (rho, p, h, U) and the volume fraction sum_J V_J W
    scalarField fraction(nC, Zero);
    scalarField rhoSum(nC, Zero);
    scalarField pSum(nC, Zero);
    scalarField hSum(nC, Zero);
    vectorField USum(nC, Zero);

    // Cells whose centre is behind a wall hold no fluid (and would show the
    // images of the fluid)
    const boolList behindWall(model.walls().outside(centres));

    search.forAllParticles
    (
        [&](const label i, const label* nbrs, const label nNbrs)
        {
            if (i < nP + nG || behindWall[i - nP - nG])
            {
                return;
            }
            const label c = i - nP - nG;
            const point& xc = centres[c];
            scalar w = 0, rhoW = 0, pW = 0, hW = 0;
            vector UW(Zero);
            for (label k = 0; k < nNbrs; ++k)
            {
                const label j = neighbourSearch::index(nbrs[k]);
                if (j >= nP + nG)
                {
                    continue;
                }
                const label g = j - nP;
                const label p = g < 0 ? j : ghosts.parent[g];
                point xj = g < 0 ? cloud.position[j] : ghosts.position[g];
                vector vj =
                    g < 0 ? cloud.velocity[p] : (ghosts.jacobian[g] & cloud.velocity[p]);
                const label img = neighbourSearch::image(nbrs[k]);
                if (img)
                {
                    xj = images[img].apply(xj);
                    vj = images[img].applyVector(vj);
                }
                vector d = xj - xc;
                for (label cmpt = dim; cmpt < 3; ++cmpt) d[cmpt] = 0;
                const scalar h = cloud.smoothingLength[p];
                const scalar r = mag(d);
                if (r >= support*h)
                {
                    continue;
                }
                const scalar wj = cloud.mass[p]/cloud.density[p]*kernel.W(r, h);
                w += wj;
                rhoW += wj*cloud.density[p];
                pW += wj*cloud.pressure[p];
                hW += wj*h;
                UW += wj*vj;
            }
            fraction[c] = w;
            if (w > 0)
            {
                rhoSum[c] = rhoW/w;
                pSum[c] = pW/w;
                hSum[c] = hW/w;
                USum[c] = UW/w;
            }
        }
    );

    const dimensionSet dimRho(dimMass/pow(dimLength, scalar(dim)));
    const dimensionSet dimP(dimRho*sqr(dimVelocity));

    for (const word& f : fields_)
    {
        const IOobject fio
        (
            f, mesh_.time().timeName(), mesh_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
        if (f == "U")
        {
            volVectorField fld
            (
                fio, mesh_, dimensionedVector(dimVelocity, Zero),
                calculatedFvPatchField<vector>::typeName
            );
            fld.primitiveFieldRef() = USum;
            setBoundaryFromCells(fld);
            io.writeObject(fld);
            continue;
        }
        dimensionSet dims(dimless);
        scalarField values(fraction);
        if (f == "depth")
        {
            dims.reset(dimLength);
            values = rhoSum/model.eos().referenceDensity();
        }
        else if (f == "rho")
        {
            dims.reset(dimRho);
            values = rhoSum;
        }
        else if (f == "p")
        {
            dims.reset(dimP);
            values = pSum;
        }
        else if (f == "smoothingLength")
        {
            dims.reset(dimLength);
            values = hSum;
        }
        volScalarField fld
        (
            fio, mesh_, dimensionedScalar(dims, Zero),
            calculatedFvPatchField<scalar>::typeName
        );
        fld.primitiveFieldRef() = values;
        setBoundaryFromCells(fld);
        io.writeObject(fld);
    }
}


// ************************************************************************* //
