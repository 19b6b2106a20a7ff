/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "triSurfaceBed.H"
#include "triSurface.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(triSurfaceBed, 0);
    addToRunTimeSelectionTable(sphBed, triSurfaceBed, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::triSurfaceBed::triSurfaceBed
(
    const dictionary& dict,
    const label dim,
    const boundBox& domain
)
:
    sphBed(dict, dim),
    file_(caseFile("file", fileName("constant")/"triSurface")),
    nTriangles_(0),
    grid_()
{
    sphDict::checkKeywords
    (
        dict,
        {"type", "file", "cellSize", "smoothing", "sampling", "samplingSpacing",
            "samplingTables"}
    );
    grid_ = sample(domain, sphDict::getPositive(dict, "cellSize"));
    const scalar sigma = sphDict::getNonNegativeOrDefault(dict, "smoothing", 0);
    if (sigma > 0)
    {
        grid_ = grid_.smoothed(sigma);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::bedGrid Foam::triSurfaceBed::sample
(
    const boundBox& domain,
    const scalar cellSize
)
{
    if (!domain.valid())
    {
        FatalIOErrorInFunction(dict_)
            << "The bed " << file_ << " of " << dict_.name() << " is sampled"
            << " over the domain, and there is none (no background mesh)"
            << nl << exit(FatalIOError);
    }
    // (OpenFOAM's readers: an unknown extension or a surface they cannot
    // parse is fatal naming the entry and the file)
    if (!triSurface::canRead(file_))
    {
        sphDict::readerFailed
        (
            dict_, "file", "the bed", file_,
            "OpenFOAM's surface readers do not know the extension '"
          + file_.ext() + "'; they read "
          + sphDict::joinWords(triSurface::readTypes().sortedToc())
        );
    }
    const triSurface surf
    (
        sphDict::readWithContext
        (
            dict_, "file", "the bed", file_,
            [&]() { return triSurface(file_); }
        )
    );
    const pointField& pts = surf.points();
    nTriangles_ = surf.size();

    // Nodes over the domain, spacing at most cellSize, the outer ones on
    // its edges; 1-D: one row at the mid-plane
    label n[2];
    scalar x0[2], d[2];
    for (direction k = 0; k < 2; ++k)
    {
        const scalar lo = domain.min()[k], hi = domain.max()[k];
        if (k < dim_)
        {
            n[k] = max(label(std::ceil((hi - lo)/cellSize - 1e-9)) + 1, label(2));
            x0[k] = lo;
            d[k] = (hi - lo)/(n[k] - 1);
        }
        else
        {
            n[k] = 1;
            x0[k] = 0.5*(lo + hi);
            d[k] = 1;
        }
    }
    if (scalar(n[0])*n[1] > 1e8)
    {
        sphDict::badValue
        (
            dict_, "cellSize",
            "a spacing that gives at most 1e8 nodes over the domain "
          + Foam::name(domain.min()) + " " + Foam::name(domain.max()),
            Foam::name(cellSize)
        );
    }

    // Each triangle over the nodes under its projection: the highest point
    // of the surface above each node
    scalarField values(n[0]*n[1], -VGREAT);
    for (const labelledTri& f : surf)
    {
        const point& a = pts[f[0]];
        const point& b = pts[f[1]];
        const point& c = pts[f[2]];
        const scalar area2 =
            (b.x() - a.x())*(c.y() - a.y()) - (c.x() - a.x())*(b.y() - a.y());
        if (mag(area2) < VSMALL)
        {
            continue;       // vertical: nothing above a node
        }
        // (nodes on shared edges on either side; and on the outer edges of
        // a surface in single precision, as STL is)
        const scalar tol = -1e-5;
        label lo[2], hi[2];
        for (direction k = 0; k < 2; ++k)
        {
            const scalar mn = min(min(a[k], b[k]), c[k]);
            const scalar mx = max(max(a[k], b[k]), c[k]);
            lo[k] = max(label(std::ceil((mn - x0[k])/d[k] - 1e-5)), label(0));
            hi[k] = min(label(std::floor((mx - x0[k])/d[k] + 1e-5)), n[k] - 1);
            if (n[k] == 1)
            {
                lo[k] = 0;
                hi[k] = (mn <= x0[k] && x0[k] <= mx) ? 0 : -1;
            }
        }
        for (label j = lo[1]; j <= hi[1]; ++j)
        {
            for (label i = lo[0]; i <= hi[0]; ++i)
            {
                const scalar px = x0[0] + i*d[0], py = x0[1] + j*d[1];
                // barycentric coordinates of (px, py) in the projection
                const scalar l1 =
                    ((b.x() - px)*(c.y() - py) - (c.x() - px)*(b.y() - py))/area2;
                const scalar l2 =
                    ((c.x() - px)*(a.y() - py) - (a.x() - px)*(c.y() - py))/area2;
                const scalar l3 = 1 - l1 - l2;
                if (l1 >= tol && l2 >= tol && l3 >= tol)
                {
                    scalar& v = values[i + j*n[0]];
                    v = max(v, l1*a.z() + l2*b.z() + l3*c.z());
                }
            }
        }
    }

    forAll(values, node)
    {
        if (values[node] == -VGREAT)
        {
            const scalar px = x0[0] + (node % n[0])*d[0];
            const scalar py = x0[1] + (node/n[0])*d[1];
            FatalIOErrorInFunction(dict_)
                << "The bed surface " << file_ << " (entry 'file' of "
                << dict_.name() << ", " << nTriangles_ << " triangles) does"
                << " not cover the domain: no triangle lies over ("
                << px << " " << py << "), sampled at cellSize " << cellSize
                << " over the background mesh's bounds " << domain
                << nl << exit(FatalIOError);
        }
    }

    const boundBox cover
    (
        point(x0[0], x0[1], -VGREAT),
        point(x0[0] + (n[0] - 1)*d[0], x0[1] + (n[1] - 1)*d[1], VGREAT)
    );
    return bedGrid(x0[0], x0[1], d[0], d[1], n[0], n[1], values, cover);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::triSurfaceBed::values
(
    const UList<point>& x,
    const label n,
    UList<scalar>& b
) const
{
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        b[i] = grid_.value(x[i]);
    }
}


void Foam::triSurfaceBed::values
(
    const UList<point>& x,
    const label n,
    UList<scalar>& b,
    UList<vector>& gradB
) const
{
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        b[i] = grid_.value(x[i], gradB[i]);
    }
}


Foam::string Foam::triSurfaceBed::description() const
{
    OStringStream os;
    os  << "triSurface " << file_ << " (" << nTriangles_ << " triangles),"
        << " sampled on " << grid_.description().c_str();
    return os.str();
}


// ************************************************************************* //
