/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::polylineWall

Description
    An open chain of segments in the x-y plane (a sloping bank, a breakwater
    that meets the domain's edge), with the fluid on one side of it: left or
    right as one walks the points in order.  Each segment is a wall segment,
    with contacts as for a polygon's edges.  The side of a point is that of
    the chain's closest point: the segment's normal there, the mean of the
    two normals at a vertex, the end segment's normal beyond an end.  The
    chain is one-sided: fluid must not flow round its ends, so let them
    meet the mesh's edge or another wall.

    \verbatim
        bank
        {
            type    polyline;
            points  ((0 1 0) (2 0.5 0) (4 0.5 0));
            fluid   right;          // left | right of the points' order
        }
    \endverbatim

SourceFiles
    polylineWall.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_polylineWall_H
#define vhSPH_polylineWall_H

#include "sphWall.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class polylineWall Declaration
\*---------------------------------------------------------------------------*/

class polylineWall
:
    public sphWall
{
    // Private Data

        //- Vertices (z = 0)
        pointField points_;

        //- Unit normal of each segment (i -> i+1) towards the fluid
        vectorField edgeNormals_;


    // Private Member Functions

        //- +1 on the fluid side of a chain of points with these segment
        //- normals, -1 behind it
        static scalar chainSide
        (
            const UList<point>& points,
            const UList<vector>& normals,
            const point& p
        );

        //- +1 on the fluid side of the chain, -1 behind it
        scalar side(const point& p) const
        {
            return chainSide(points_, edgeNormals_, p);
        }


public:

    //- Runtime type information
    TypeName("polyline");


    // Constructors

        polylineWall
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const polyMesh* meshPtr
        );


    //- Destructor
    virtual ~polylineWall() = default;


    // Member Functions

        virtual void contacts
        (
            const vectorField& x,
            const scalarField& reach,
            DynamicList<contact>& result
        ) const;

        //- The first and the last point
        virtual List<point> openEnds() const
        {
            return List<point>({points_.first(), points_.last()});
        }

        //- Whether the end lies on the chain without its end segment
        //- (within tol), or behind it
        virtual bool closesOwnEnd(const label end, const scalar tol) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
