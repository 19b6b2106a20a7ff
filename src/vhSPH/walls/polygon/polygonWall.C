/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "polygonWall.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "OStringStream.H"
#include "boundBox.H"
#include <algorithm>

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
    sphDict::checkKeywords(dict, {"type", "points", "fluid", "boundary"});
    readBoundary(dict, false);

    if (dim != 2)
    {
        FatalIOErrorInFunction(dict)
            << "Wall " << name << ": a polygon is a 2-D wall; this case has "
            << dim << " dimension(s)" << nl << exit(FatalIOError);
    }
    forAll(points_, i)
    {
        points_[i].z() = 0;
    }

    // A polygon closes itself: a last point that repeats the first (as a
    // closed line is often written) is left out
    if (points_.size() > 3 && points_.last() == points_.first())
    {
        WarningInFunction
            << "Wall '" << name << "' in " << dict.name() << ": the last of"
            << " the 'points' repeats the first, " << points_.first()
            << "; a polygon closes itself, so it is left out" << endl;
        points_.setSize(points_.size() - 1);
    }
    if (points_.size() < 3)
    {
        sphDict::badValue
        (
            dict, "points", "a list of at least 3 points",
            Foam::name(points_.size()) + " point(s)"
        );
    }
    {
        List<point> distinct;
        for (const point& p : points_)
        {
            if (!distinct.found(p)) distinct.append(p);
        }
        if (distinct.size() < 3)
        {
            sphDict::badValue
            (
                dict, "points", "a polygon of at least 3 distinct points",
                Foam::name(distinct.size()) + " distinct point(s)"
            );
        }
    }

    // Orientation from the signed area
    scalar area2 = 0;
    const label n = points_.size();
    forAll(points_, i)
    {
        const point& a = points_[i];
        const point& b = points_[(i + 1) % n];
        area2 += a.x()*b.y() - b.x()*a.y();
    }
    if (mag(area2) < VSMALL)
    {
        // (a symmetric figure eight has no area either: say so)
        checkChain(points_, true, dict);
        sphDict::badValue(dict, "points", "a polygon of non-zero area", "a degenerate one");
    }
    const bool ccw = area2 > 0;

    // The interior of a counter-clockwise polygon is on the left
    edgeNormals_ = chainNormals(points_, true, ccw == fluidInside_, dict);

    // (an inside that is not one region: the sides of the edges disagree)
    checkChain(points_, true, dict);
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


void Foam::polygonWall::checkChain
(
    const UList<point>& points,
    const bool closed,
    const dictionary& dict
)
{
    const label n = points.size();
    const label nEdges = closed ? n : n - 1;
    if (nEdges < 2)
    {
        return;
    }
    const scalar size = max(boundBox(points).mag(), VSMALL);
    const scalar tol = 1e-9*size;
    auto pointText = [&](const label k)
    {
        OStringStream os;
        os  << k << " " << points[k % n];
        return os.str();
    };

    // Folds: a vertex where the chain turns back on its last segment
    for (label k = closed ? 0 : 1; k < (closed ? n : n - 1); ++k)
    {
        const vector e1 = points[k] - points[(k + n - 1) % n];
        const vector e2 = points[(k + 1) % n] - points[k];
        if (mag(e1 ^ e2) <= 1e-9*mag(e1)*mag(e2) && (e1 & e2) < 0)
        {
            sphDict::badValue
            (
                dict, "points",
                "a chain that does not fold back on itself",
                "one that turns back at point " + pointText(k)
              + " (the segments before and after it overlap: a wall of no"
                " width)"
            );
        }
    }

    // Crossings: segments in order of their smallest x, each tested with
    // those that start before it ends in x
    auto xMin = [&](const label s)
    {
        return min(points[s].x(), points[(s + 1) % n].x());
    };
    labelList order(identity(nEdges));
    std::sort
    (
        order.begin(), order.end(),
        [&](const label a, const label b) { return xMin(a) < xMin(b); }
    );
    auto orient = [](const point& a, const point& b, const point& c)
    {
        return (b.x() - a.x())*(c.y() - a.y()) - (b.y() - a.y())*(c.x() - a.x());
    };
    const scalar areaTol = tol*size;
    auto sgn = [&](const scalar v) { return v > areaTol ? 1 : (v < -areaTol ? -1 : 0); };
    auto within = [&](const point& a, const point& b, const point& c)
    {
        return
            c.x() >= min(a.x(), b.x()) - tol && c.x() <= max(a.x(), b.x()) + tol
         && c.y() >= min(a.y(), b.y()) - tol && c.y() <= max(a.y(), b.y()) + tol;
    };
    forAll(order, ia)
    {
        const label a = order[ia];
        const point& p = points[a];
        const point& q = points[(a + 1) % n];
        const scalar aMax = max(p.x(), q.x()) + tol;
        for (label ib = ia + 1; ib < nEdges && xMin(order[ib]) <= aMax; ++ib)
        {
            const label b = order[ib];
            const label lo = min(a, b), hi = max(a, b);
            if (hi - lo == 1 || (closed && lo == 0 && hi == nEdges - 1))
            {
                continue;
            }
            if (!closed && (lo == 0 || hi == nEdges - 1))
            {
                continue;
            }
            const point& r = points[b];
            const point& t = points[(b + 1) % n];
            const label d1 = sgn(orient(r, t, p)), d2 = sgn(orient(r, t, q));
            const label d3 = sgn(orient(p, q, r)), d4 = sgn(orient(p, q, t));
            const bool meet =
                (d1*d2 < 0 && d3*d4 < 0)
             || (d1 == 0 && within(r, t, p)) || (d2 == 0 && within(r, t, q))
             || (d3 == 0 && within(p, q, r)) || (d4 == 0 && within(p, q, t));
            if (meet)
            {
                sphDict::badValue
                (
                    dict, "points",
                    closed
                  ? "a polygon that does not cross or touch itself"
                  : "a chain that does not cross or touch itself",
                    "one whose segments from point " + pointText(lo)
                  + " and from point " + pointText(hi) + " meet"
                );
            }
        }
    }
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

        // Nor does a vertex where the wall turns away from the fluid (a
        // convex corner of the solid) count for a particle beside the
        // other edge there: that edge's half-plane already holds the solid
        // behind the vertex, and the two together took it twice (Gamma
        // fell by the vertex's share as a particle crossed from the
        // corner's region to the side's, to zero and below at a distance
        // of h/16 from both)
        const label prev = s > 0 ? s - 1 : (closed ? nEdges - 1 : -1);
        auto convex = [&](const label into, const label outOf)
        {
            const vector eOut = points[(outOf + 1) % n] - points[outOf];
            return (eOut & edgeNormals[into]) < 0;
        };
        auto beside = [&](const label other)
        {
            const scalar tOther = closestT(other);
            return tOther > 0 && tOther < 1;
        };
        if
        (
            (t >= 1 && next >= 0 && convex(s, next) && beside(next))
         || (t <= 0 && prev >= 0 && convex(prev, s) && beside(prev))
        )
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
