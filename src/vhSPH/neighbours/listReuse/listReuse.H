/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::listReuse

Description
    When neighbour lists built with larger radii Rb_P (Verlet lists, with a
    skin) still hold every pair within the radii R_P of later positions.

    A pair (I, J) the lists do not hold was at least max(Rb_I, Rb_J) apart
    when they were built; with u_P the move of point P since, it is now at
    least Rb_I - |u_I| - |u_J| apart.  So the lists hold every pair within
    max(R_I, R_J) when at every point P (particle or mirror ghost: a ghost
    moves with its particle, mirrored)

        R_P + |u_P| + max_J |u_J| <= Rb_P.

    A ghost a build would make now was made then too: its particle P is
    within max R of the wall, so was within max R + |u_P| <= max Rb.

    Where that fails (the fast particles of a flow somewhere), the moves
    relative to each other decide (serial, no periodic or symmetry images):
    with the points of the build in cells of size max Rb, and for each cell
    the box of its points' moves, a pair (P, J) with J in cell c is now at
    least |x0_P - x0_J| - |u_P - u_J| >= dist(x0_P, c) - w_Pc apart, w_Pc
    the distance from u_P to the farthest corner of c's box.  So the lists
    hold the pairs within R_P of every P when for every cell c within
    R_P + (the largest relative move) of x0_P

        R_P + w_Pc <= Rb_P   or   R_P + w_Pc <= dist(x0_P, c).

    Slow water far from the fast then keeps its lists; the ghosts are then
    checked apart (sphWalls::ghostsHeld).

    The points must be the same (the particles' ids in the same order, the
    same ghosts); cover() says no when they are not.

    The build's points and radii are kept in single precision (16 bytes a
    point fewer), the points relative to the centre c of their box (so that
    coordinates far from the origin, as a DEM's UTM ones, keep the
    precision of the domain's size): each point within e = 2^-23 max|x - c|
    (per component 2^-24 max|x - c|, in at most three; with the double
    roundings of x - c and back) of its float, each Rb rounded down.  The
    tests above take e into every move (a move is at most |x - x0f| + e, a
    relative move at most 2e more, a distance to a cell at least 2e less),
    so they say yes only where the double-precision tests would, and the
    lists, and every result, are unchanged.

SourceFiles
    listReuse.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_listReuse_H
#define vhSPH_listReuse_H

#include "pointField.H"
#include "scalarField.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class listReuse Declaration
\*---------------------------------------------------------------------------*/

class listReuse
{
    // Private Data

        //- A point of the build in single precision
        struct floatPoint
        {
            float x, y, z;
        };

        //- The points at the build, their build radii (rounded down), the
        //- particles' ids
        List<floatPoint> points_;
        List<float> radius_;
        labelList ids_;

        //- The centre of the build's points (the floats are relative to it)
        point origin_;

        //- The largest distance of a point from its float
        scalar pointError_;

        //- Whether there is a build
        bool valid_;


    // Private Member Functions

        //- Whether the lists hold every pair within R by the moves of the
        //- points relative to each other (see above), in dim directions
        bool coversByRelativeMoves
        (
            const vectorField& x,
            const scalarField& radius,
            const label dim
        ) const;


public:

    // Constructors

        listReuse();


    // Member Functions

        //- The build: points (particles, then ghosts), their radii Rb and
        //- the particles' ids (the points and radii transferred)
        void reset
        (
            vectorField& points,
            scalarField& buildRadius,
            const labelUList& ids
        );

        //- The points of the build renumbered: new point p is old point
        //- newToOld[p]; ids the particles' ids in the new order
        void renumber(const labelUList& newToOld, const labelUList& ids);

        //- The points of the build without those gone (oldToNew[p] -1,
        //- else the point's new index); ids the particles' ids now
        void removePoints(const labelUList& oldToNew, const labelUList& ids);

        //- Whether there is a build
        bool valid() const
        {
            return valid_;
        }

        //- The particles' ids at the build
        const labelList& ids() const
        {
            return ids_;
        }

        //- Forget the build
        void clear()
        {
            points_.clear();
            radius_.clear();
            ids_.clear();
            valid_ = false;
        }

        //- Whether the particles are those of the build, in its order
        bool sameParticles(const labelUList& ids) const;

        //- Whether the particles ids are the first of the build's, in its
        //- order (a rank's local particles, before the halo)
        bool sameLocalParticles(const labelUList& ids) const;

        //- Whether the lists of the build hold every pair within the radii
        //- R of the same points at x (with the same particle ids)
        //- By the largest move, else (dim > 0: serial, the search without
        //- images) by the moves relative to each other; relativeUsed: the
        //- second said so (the ghosts are then to be checked apart)
        bool covers
        (
            const vectorField& x,
            const scalarField& radius,
            const labelUList& ids,
            const label dim = 0,
            bool* relativeUsed = nullptr
        ) const;

        //- The largest build radius (max Rb)
        scalar maxBuildRadius() const;

        //- Point p of the build (within pointError() of it)
        point buildPoint(const label p) const
        {
            const floatPoint& f = points_[p];
            return origin_ + vector(f.x, f.y, f.z);
        }

        //- The largest distance of a point of the build from buildPoint()
        scalar pointError() const
        {
            return pointError_;
        }

        //- An upper bound on the move of point p since the build (x: where
        //- it is now)
        scalar moveBound(const point& x, const label p) const
        {
            return mag(x - buildPoint(p)) + pointError_;
        }

        //- An upper bound on the move of the first x.size() points since
        //- the build (x their positions now)
        tmp<scalarField> moves(const UList<point>& x) const;

        //- Memory held [bytes]
        size_t byteSize() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
