/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "polygonWall.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace walls
{
    defineTypeNameAndDebug(polygon, 0);
    addToRunTimeSelectionTable(sphWall, polygon, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::walls::polygon::polygon
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const polyMesh* meshPtr
)
:
    sphWall(name, dim),
    points_(dict.get<pointField>("points")),
    fluidInside_
    (
        sphDict::getChoice(dict, "fluid", {"inside", "outside"}) == "inside"
    ),
    edgeNormals_()
{
    sphDict::checkKeywords(dict, {"type", "points", "fluid"});

    if (dim != 2)
    {
        FatalIOErrorInFunction(dict)
            << "Wall " << name << ": a polygon is a 2-D wall; this case has "
            << dim << " dimension(s)" << nl << exit(FatalIOError);
    }
    if (points_.size() < 3)
    {
        sphDict::badValue
        (
            dict, "points", "a list of at least 3 points",
            Foam::name(points_.size()) + " point(s)"
        );
    }

    // Orientation from the signed area
    scalar area2 = 0;
    const label n = points_.size();
    forAll(points_, i)
    {
        points_[i].z() = 0;
    }
    forAll(points_, i)
    {
        const point& a = points_[i];
        const point& b = points_[(i + 1) % n];
        area2 += a.x()*b.y() - b.x()*a.y();
    }
    if (mag(area2) < VSMALL)
    {
        sphDict::badValue(dict, "points", "a polygon of non-zero area", "a degenerate one");
    }
    const bool ccw = area2 > 0;

    edgeNormals_.setSize(n);
    forAll(points_, i)
    {
        const vector e = points_[(i + 1) % n] - points_[i];
        const scalar len = mag(e);
        if (len < VSMALL)
        {
            sphDict::badValue
            (
                dict, "points", "distinct consecutive points",
                "a repeated point (number " + Foam::name(i) + ")"
            );
        }
        const vector left(-e.y()/len, e.x()/len, 0);
        // The interior of a counter-clockwise polygon is on the left
        edgeNormals_[i] = (ccw == fluidInside_) ? left : -left;
    }
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

bool Foam::walls::polygon::inside
(
    const UList<point>& polygon,
    const point& p
)
{
    bool in = false;
    const label n = polygon.size();
    for (label i = 0, j = n - 1; i < n; j = i++)
    {
        const point& a = polygon[i];
        const point& b = polygon[j];
        if ((a.y() > p.y()) != (b.y() > p.y()))
        {
            const scalar xCross =
                a.x() + (p.y() - a.y())*(b.x() - a.x())/(b.y() - a.y());
            if (p.x() < xCross)
            {
                in = !in;
            }
        }
    }
    return in;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::walls::polygon::contacts
(
    const vectorField& x,
    const scalarField& reach,
    DynamicList<contact>& result
) const
{
    const label n = points_.size();
    scalarList t(n);
    scalarList dist(n);
    List<point> closest(n);

    forAll(x, i)
    {
        const point p(x[i].x(), x[i].y(), 0);
        const bool in = inside(p);
        const scalar sign = (in == fluidInside_) ? 1 : -1;

        for (label s = 0; s < n; ++s)
        {
            const point& a = points_[s];
            const vector e = points_[(s + 1) % n] - a;
            t[s] = min(max(((p - a) & e)/(e & e), scalar(0)), scalar(1));
            closest[s] = a + t[s]*e;
            dist[s] = mag(p - closest[s]);
        }

        for (label s = 0; s < n; ++s)
        {
            const scalar y = sign*dist[s];
            if (y >= reach[i])
            {
                continue;
            }
            // A shared closest vertex counts once (for the edge that ends
            // there the next edge starts there)
            if (t[s] >= 1 && t[(s + 1) % n] <= 0)
            {
                continue;
            }
            const vector n =
                dist[s] > 1e-12*mag(points_[(s + 1) % points_.size()] - points_[s])
              ? (sign/dist[s])*(p - closest[s])
              : edgeNormals_[s];
            result.append(contact{i, y, n});
        }
    }
}


// ************************************************************************* //
