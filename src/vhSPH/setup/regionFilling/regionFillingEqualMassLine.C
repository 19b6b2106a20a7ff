/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "regionFilling.H"
#include "sphSetupChecks.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::DynamicList<Foam::regionFilling::linePiece>
Foam::regionFilling::linePieces(const point& midPlane) const
{
    const scalar dx = settings_.dx();
    const sphBed& bed = model_.bed();
    DynamicList<scalar> ends;
    for (const sphRegion& r : regions_)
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
        const label which = lastRegionHolding(at(0.5*(a + b)));
        if (which < 0) continue;
        const label nSub =
            regions_[which].fromEta() && !bed.flat()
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
    const scalarField b(bedAt(centres));
    DynamicList<linePiece> wet;
    forAll(pieces, p)
    {
        pieces[p].rho = regions_[pieces[p].region].rho(b[p]);
        if (pieces[p].rho > 0) wet.append(pieces[p]);
    }
    return wet;
}


Foam::scalar Foam::regionFilling::fillEqualMassLine
(
    filledSites& filled
) const
{
    const scalar dx = settings_.dx();
    const point midPlane(meshBounds_.centre());
    const DynamicList<linePiece> pieces(linePieces(midPlane));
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
            const word& name = regions_[pieces[first[s]].region].name();
            WarningInFunction
                << "Region " << name << " of " << regionsDict_.name()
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
    const scalarField reach
    (
        settings_.clearance()*scalarField(std::move(spacing))
    );
    const boolList nearWall
    (
        sphSetupChecks::nearWalls(model_.walls(), sites, reach)
    );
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


// ************************************************************************* //
