/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "regionFilling.H"
#include "sphSetupChecks.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::regionFilling::lastRegionHolding(const point& p) const
{
    label which = -1;
    forAll(regions_, ri)
    {
        if (regions_[ri].contains(p)) which = ri;
    }
    return which;
}


Foam::scalarField Foam::regionFilling::bedAt
(
    const UList<point>& sites
) const
{
    scalarField b(sites.size(), Zero);
    if (!model_.bed().flat())
    {
        model_.bed().values(sites, sites.size(), b);
    }
    return b;
}


Foam::pointField Foam::regionFilling::latticeSites
(
    const particleLattice& lattice,
    boundBox all
) const
{
    if (model_.dim() < 3)
    {
        point lo(all.min()), hi(all.max());
        for (label k = model_.dim(); k < 3; ++k)
        {
            lo[k] = meshBounds_.min()[k];
            hi[k] = meshBounds_.max()[k];
        }
        all = boundBox(lo, hi);
    }
    return lattice.sites(all);
}


void Foam::regionFilling::fillLattice
(
    const particleLattice& lattice,
    const boundBox& all,
    const label onlyRegion,
    const scalar clearance,
    filledSites& filled
) const
{
    const pointField sites(latticeSites(lattice, all));
    const boolList nearWall
    (
        sphSetupChecks::nearWalls
        (
            model_.walls(), sites, scalarField(sites.size(), clearance)
        )
    );
    const scalarField bed(bedAt(sites));
    forAll(sites, s)
    {
        const label which = lastRegionHolding(sites[s]);
        if (which < 0 || (onlyRegion >= 0 && which != onlyRegion))
        {
            continue;
        }
        if (nearWall[s])
        {
            ++filled.nRemoved;
            continue;
        }
        const scalar r = regions_[which].rho(bed[s]);
        if (!(r > 0))
        {
            ++filled.nDry[which];
            continue;
        }
        filled.append(sites[s], which, r);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::regionFilling::regionFilling
(
    const latticeSettings& settings,
    const PtrList<sphRegion>& regions,
    const sphModel& model,
    const boundBox& meshBounds,
    const dictionary& regionsDict
)
:
    settings_(settings),
    regions_(regions),
    model_(model),
    meshBounds_(meshBounds),
    regionsDict_(regionsDict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::boundBox Foam::regionFilling::regionsBounds() const
{
    boundBox all(regions_[0].bounds());
    for (const sphRegion& r : regions_) all.add(r.bounds());
    return all;
}


Foam::scalar Foam::regionFilling::fill(filledSites& filled) const
{
    if (settings_.equalMass() && model_.dim() == 1)
    {
        return fillEqualMassLine(filled);
    }
    else if (settings_.equalMass())
    {
        return fillEqualMassLattices(filled);
    }
    fillLattice
    (
        settings_.lattice(), regionsBounds(), -1,
        settings_.clearance()*settings_.dx(), filled
    );
    return 0;
}


// ************************************************************************* //
