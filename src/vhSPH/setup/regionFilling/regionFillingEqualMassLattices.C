/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "regionFilling.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::regionFilling::warnSeam
(
    const sphRegion& region,
    const scalar spacing
) const
{
    const periodicBox& periodic = model_.periodic();
    const bool hexagonal = settings_.hexagonal();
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
                << "Region " << region.name() << " of " << regionsDict_.name()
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


Foam::scalar Foam::regionFilling::fillEqualMassLattices
(
    filledSites& filled
) const
{
    const label dim = model_.dim();
    scalar rhoMax = 0;
    for (const sphRegion& r : regions_)
    {
        if (r.fromEta())
        {
            FatalIOErrorInFunction(regionsDict_.subDict(r.name()))
                << "Region " << r.name() << " of " << regionsDict_.name()
                << ": equalMass in " << dim << "-D needs a uniform density"
                << " per region ('depth' or 'rho', not 'eta')" << nl
                << exit(FatalIOError);
        }
        rhoMax = max(rhoMax, r.rho(0));
    }
    forAll(regions_, ri)
    {
        const scalar spacing =
            settings_.dx()*std::pow(rhoMax/regions_[ri].rho(0), 1.0/dim);
        warnSeam(regions_[ri], spacing);
        fillLattice
        (
            settings_.lattice(spacing), regions_[ri].bounds(), ri,
            settings_.clearance()*spacing, filled
        );
    }
    return rhoMax*settings_.lattice().siteVolume();
}


// ************************************************************************* //
