/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphPointInterpolation.H"
#include "sphModel.H"
#include "neighbourSearch.H"
#include "sphHalo.H"
#include "SubField.H"

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::wordList Foam::sphPointInterpolation::names
({
    "depth", "eta", "rho", "p", "U", "smoothingLength", "volumeFraction"
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphPointInterpolation::sphPointInterpolation
(
    const sphModel& model,
    const pointField& points
)
:
    bed_(points.size(), Zero)
{
    // The bed at the points (eta = b + depth there)
    if (!model.bed().flat())
    {
        model.bed().values(points, points.size(), bed_);
    }

    // In parallel, the particles of other ranks within reach of the points
    // join this rank's (a copy of the cloud with them as its halo)
    autoPtr<sphCloud> withHalo;
    if (Pstream::parRun())
    {
        const sphCloud& local = model.cloud();
        withHalo.reset(new sphCloud(local));
        sphCloud& c = *withHalo;
        const scalarField radius
        (
            kernelShapes::supportRadius*SubField<scalar>(c.smoothingLength, c.nLocal())
        );
        const SubField<vector> x(c.position, c.nLocal());
        sphGhosts ghosts;
        DynamicList<label> ghostIds;
        model.walls().buildGhosts
        (
            x, radius, SubList<label>(c.id, c.nLocal()), ghosts, ghostIds
        );
        sphHalo halo;
        halo.build
        (
            x, radius, model.search().images(), ghosts.position,
            ghosts.parent, model.dim(), boundBox(points, false), 0
        );
        halo.exchange(c, sphCloud::haloSearch | sphCloud::haloForces, true);
        model.eos().correct(c.density, c.pressure, c.soundSpeed);
    }
    const sphCloud& cloud = withHalo.valid() ? *withHalo : model.cloud();
    const label nP = cloud.size();
    const label nX = points.size();

    // One search over the particles, their mirror ghosts and the points
    // (radius 0: each point lists the particles whose support holds it)
    const scalarField reach(kernelShapes::supportRadius*cloud.smoothingLength);
    sphGhosts ghosts;
    DynamicList<label> ghostIds;
    model.walls().buildGhosts(cloud.position, reach, cloud.id, ghosts, ghostIds);
    const label nG = ghosts.size();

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
    neighbourSearch search(model.dim(), model.periodic(), model.walls().mirrors());
    search.setKeyBox(model.domain());
    search.build(x, radius, ids, nP + nG);     // lists for the points only

    model.interactions().interpolate
    (
        cloud, search, ghosts, points, model.walls().outside(points), *this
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
    if (name == "eta")
    {
        // the bed at the point and the depth of the water over it
        return bed_ + density/model.eos().referenceDensity();
    }
    if (name == "rho") return tmp<scalarField>::New(density);
    if (name == "p") return tmp<scalarField>::New(pressure);
    if (name == "smoothingLength") return tmp<scalarField>::New(smoothingLength);
    if (name == "volumeFraction") return tmp<scalarField>::New(volumeFraction);

    FatalErrorInFunction
        << "No interpolated field '" << name << "'; expected depth, eta, rho, p,"
        << " smoothingLength or volumeFraction" << nl << exit(FatalError);
    return nullptr;
}


// ************************************************************************* //
