/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::polygonWall

Description
    A closed polygon in the x-y plane, the fluid inside or outside.  Every
    edge is a wall segment: a particle within reach of several edges gets a
    contact from each (with the distance to the edge, or to its end vertex),
    so that corners combine as wallContacts describes; where the closest
    point of two edges is their shared vertex (a corner pointing into the
    fluid) the vertex counts once.
    \verbatim
        tank
        {
            type    polygon;
            points  ((0 0 0) (4 0 0) (4 2 0) (0 2 0));
            fluid   inside;         // inside | outside
        }
    \endverbatim

SourceFiles
    polygonWall.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_polygonWall_H
#define vhSPH_polygonWall_H

#include "sphWall.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class polygonWall Declaration
\*---------------------------------------------------------------------------*/

class polygonWall
:
    public sphWall
{
    // Private Data

        //- Vertices (z = 0)
        pointField points_;

        //- Whether the fluid is inside
        bool fluidInside_;

        //- Unit normal of each edge (i -> i+1) towards the fluid
        vectorField edgeNormals_;


    // Private Member Functions

        //- Whether p is inside this wall's polygon
        bool inside(const point& p) const
        {
            return inside(points_, p);
        }


public:

    //- Runtime type information
    TypeName("polygon");


    // Static Functions

        //- Whether p is inside the closed polygon (crossing number, x-y)
        static bool inside(const UList<point>& polygon, const point& p);

        //- Unit normal of each edge of a chain of points (closed: the last
        //- edge back to the first point), to the left of the edge's
        //- direction or to its right; a repeated point is a FatalIOError
        //- on entry 'points' of dict
        static vectorField chainNormals
        (
            const UList<point>& points,
            const bool closed,
            const bool left,
            const dictionary& dict
        );

        //- A chain of points that does not fold back on itself (two
        //- consecutive segments collinear and opposite: a wall of no width)
        //- nor cross itself (two segments that are not consecutive meet or
        //- touch); an open chain's first and last segments may meet the
        //- chain (an end closed on the wall itself).  FatalIOError on entry
        //- 'points' of dict, naming the segments
        static void checkChain
        (
            const UList<point>& points,
            const bool closed,
            const dictionary& dict
        );

        //- Append the contacts of particle i at p with the edges of a chain
        //- of points (closed: a polygon, the last edge back to the first
        //- point) that lie within reach: the distance to each edge signed
        //- by sign, the normal from the edge's closest point (or, on the
        //- edge, edgeNormals[s]); a vertex closest for two edges counts once
        static void chainContacts
        (
            const UList<point>& points,
            const UList<vector>& edgeNormals,
            const bool closed,
            const point& p,
            const scalar sign,
            const scalar reach,
            const label i,
            DynamicList<contact>& result
        );


    // Constructors

        polygonWall
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const polyMesh* meshPtr
        );


    //- Destructor
    virtual ~polygonWall() = default;


    // Member Functions

        virtual void contacts
        (
            const vectorField& x,
            const scalarField& reach,
            DynamicList<contact>& result
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
