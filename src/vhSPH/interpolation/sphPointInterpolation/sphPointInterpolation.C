/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphPointInterpolation.H"
#include "sphModel.H"
#include "neighbourSearch.H"

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::wordList Foam::sphPointInterpolation::names
({
    "depth", "rho", "p", "U", "smoothingLength", "volumeFraction"
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphPointInterpolation::sphPointInterpolation
(
    const sphModel& model,
    const pointField& points
)
:
    volumeFraction(points.size(), Zero),
    density(points.size(), Zero),
    pressure(points.size(), Zero),
    smoothingLength(points.size(), Zero),
    velocity(points.size(), Zero)
{
    const sphCloud& cloud = model.cloud();
    const sphKernel& kernel = model.kernel();
    const label dim = model.dim();
    const label nP = cloud.size();
    const label nX = points.size();
    const scalar support = kernel.supportRadius();

    // The mirror ghosts of the particles where they are now
    const scalarField reach(support*cloud.smoothingLength);
    sphGhosts ghosts;
    DynamicList<label> ghostIds;
    model.walls().buildGhosts(cloud.position, reach, cloud.id, ghosts, ghostIds);
    const label nG = ghosts.size();

    // Particles, ghosts and the points (radius 0)
    const label nAll = nP + nG + nX;
    vectorField x(nAll);
    scalarField radius(nAll, Zero);
    labelList ids(nAll);
    label idBase = 0;
    for (label i = 0; i < nP; ++i)
    {
        x[i] = cloud.position[i];
        radius[i] = reach[i];
        ids[i] = cloud.id[i];
        idBase = max(idBase, ids[i] + 1);
    }
    for (label g = 0; g < nG; ++g)
    {
        x[nP + g] = ghosts.position[g];
        radius[nP + g] = reach[ghosts.parent[g]];
        ids[nP + g] = ghostIds[g];
        idBase = max(idBase, ids[nP + g] + 1);
    }
    for (label k = 0; k < nX; ++k)
    {
        x[nP + nG + k] = points[k];
        ids[nP + nG + k] = idBase + k;
    }
    neighbourSearch search(dim, model.periodic(), model.walls().mirrors());
    search.build(x, radius, ids, nP + nG);     // lists for the points only
    const List<imageTransform>& images = search.images();

    // Points behind a wall hold no fluid (and would show its images)
    const boolList behindWall(model.walls().outside(points));

    search.forAllParticles
    (
        [&](const label i, const label* nbrs, const label nNbrs)
        {
            if (i < nP + nG || behindWall[i - nP - nG])
            {
                return;
            }
            const label pt = i - nP - nG;
            const point& xp = points[pt];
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
                    g < 0
                  ? cloud.velocity[p]
                  : (ghosts.jacobian[g] & cloud.velocity[p]);
                const label img = neighbourSearch::image(nbrs[k]);
                if (img)
                {
                    xj = images[img].apply(xj);
                    vj = images[img].applyVector(vj);
                }
                vector d = xj - xp;
                for (label cmpt = dim; cmpt < 3; ++cmpt) d[cmpt] = 0;
                const scalar h = cloud.smoothingLength[p];
                const scalar r = mag(d);
                if (r >= support*h)
                {
                    continue;
                }
                const scalar wj =
                    cloud.mass[p]/cloud.density[p]*kernel.W(r, h);
                w += wj;
                rhoW += wj*cloud.density[p];
                pW += wj*cloud.pressure[p];
                hW += wj*h;
                UW += wj*vj;
            }
            volumeFraction[pt] = w;
            if (w > 0)
            {
                density[pt] = rhoW/w;
                pressure[pt] = pW/w;
                smoothingLength[pt] = hW/w;
                velocity[pt] = UW/w;
            }
        }
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::scalarField> Foam::sphPointInterpolation::scalarValues
(
    const word& name,
    const sphModel& model
) const
{
    if (name == "depth")
    {
        return density/model.eos().referenceDensity();
    }
    if (name == "rho") return tmp<scalarField>::New(density);
    if (name == "p") return tmp<scalarField>::New(pressure);
    if (name == "smoothingLength") return tmp<scalarField>::New(smoothingLength);
    if (name == "volumeFraction") return tmp<scalarField>::New(volumeFraction);

    FatalErrorInFunction
        << "No interpolated field '" << name << "'; expected depth, rho, p,"
        << " smoothingLength or volumeFraction" << nl << exit(FatalError);
    return nullptr;
}


// ************************************************************************* //
