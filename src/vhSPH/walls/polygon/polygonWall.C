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
    defineTypeNameAndDebug(polygonWall, 0);
    addToRunTimeSelectionTable(sphWall, polygonWall, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::polygonWall::polygonWall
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

    // The interior of a counter-clockwise polygon is on the left
    edgeNormals_ = chainNormals(points_, true, ccw == fluidInside_, dict);
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

bool Foam::polygonWall::inside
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

Foam::vectorField Foam::polygonWall::chainNormals
(
    const UList<point>& points,
    const bool closed,
    const bool left,
    const dictionary& dict
)
{
    const label n = points.size();
    vectorField normals(closed ? n : n - 1);
    forAll(normals, s)
    {
        const vector e = points[(s + 1) % n] - points[s];
        const scalar len = mag(e);
        if (len < VSMALL)
        {
            sphDict::badValue
            (
                dict, "points", "distinct consecutive points",
                "a repeated point (number " + Foam::name(s) + ")"
            );
        }
        const vector leftNormal(-e.y()/len, e.x()/len, 0);
        normals[s] = left ? leftNormal : -leftNormal;
    }
    return normals;
}


void Foam::polygonWall::chainContacts
(
    const UList<point>& points,
    const UList<vector>& edgeNormals,
    const bool closed,
    const point& p,
    const scalar sign,
    const scalar reach,
    const label i,
    DynamicList<contact>& result
)
{
    const label n = points.size();
    const label nEdges = closed ? n : n - 1;

    // Closest point of each edge: a + t e, t in [0, 1]
    auto closestT = [&](const label s)
    {
        const point& a = points[s];
        const vector e = points[(s + 1) % n] - a;
        return min(max(((p - a) & e)/(e & e), scalar(0)), scalar(1));
    };

    for (label s = 0; s < nEdges; ++s)
    {
        const point& a = points[s];
        const vector e = points[(s + 1) % n] - a;
        const scalar t = closestT(s);
        const point closest = a + t*e;
        const scalar dist = mag(p - closest);
        const scalar y = sign*dist;
        if (y >= reach)
        {
            continue;
        }
        // A shared closest vertex counts once (for the edge that ends there
        // the next edge starts there)
        const label next = s + 1 < nEdges ? s + 1 : (closed ? 0 : -1);
        if (t >= 1 && next >= 0 && closestT(next) <= 0)
        {
            continue;
        }
        const vector normal =
            dist > 1e-12*mag(e)
          ? (sign/dist)*(p - closest)
          : edgeNormals[s];
        result.append(contact{i, y, normal});
    }
}


void Foam::polygonWall::contacts
(
    const vectorField& x,
    const scalarField& reach,
    DynamicList<contact>& result
) const
{
    forAll(x, i)
    {
        const point p(x[i].x(), x[i].y(), 0);
        const scalar sign = (inside(p) == fluidInside_) ? 1 : -1;
        chainContacts(points_, edgeNormals_, true, p, sign, reach[i], i, result);
    }
}


// ************************************************************************* //
