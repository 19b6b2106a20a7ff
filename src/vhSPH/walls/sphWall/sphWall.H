/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphWall

Description
    A rigid wall, run-time selected by the entry \c type of its
    sub-dictionary in constant/sphWalls:
      - plane        point, normal into the fluid (in 1-D: a point wall)
      - circle       centre, radius, fluid inside or outside (in 3-D a
                     cylinder along z)
      - polygon      closed polygon, fluid inside or outside
      - polyline     open chain of segments, fluid on its left or right
      - meshPatches  the planar patches of the background mesh
    plane and circle walls take 'boundary gamma;' (default: the paper's
    gamma correction and contact force) or 'boundary mirror;' (mirror ghosts
    of the particles near the wall, sphGhosts: no pull towards the wall).
    Every wall but a symmetry plane takes 'boundary particles;': layers of
    fixed particles behind it (sphSetParticles makes them, wallParticles),
    which add to the density of the fluid near it and are part of the
    energy, so that its force is the energy's derivative for any shape.
      - symmetryPlane  a mirror: the particles near it see their mirror
                     images (no gamma correction); exact for a plane, as the
                     paper treats the wall of its dam break

    contacts() gives, for every particle within reach of the wall, the
    signed distance y (positive on the fluid side, eq. 7) and the unit normal
    n into the fluid (the direction in which y grows), so that the wall
    correction gamma(y/h) and its force (42) follow.  One virtual call per
    wall per step; the loop over particles is inside.

SourceFiles
    sphWall.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphWall_H
#define vhSPH_sphWall_H

#include "dictionary.H"
#include "pointField.H"
#include "DynamicList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "Pair.H"
#include "tensor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polyMesh;

/*---------------------------------------------------------------------------*\
                          Class sphWall Declaration
\*---------------------------------------------------------------------------*/

class sphWall
{
public:

    //- One particle-wall contact
    struct contact
    {
        label particle;
        scalar distance;
        vector normal;
    };


protected:

    // Protected Data

        //- Name (the sub-dictionary keyword)
        const word name_;

        //- Number of space dimensions
        const label dim_;

        //- Whether the wall is made of fixed boundary particles behind it
        //- ('boundary particles;', wallParticles), not gamma nor mirrors
        bool particles_;


    // Protected Member Functions

        //- Zero the components beyond dim of a vector
        vector project(const vector& v) const;

        //- The entry 'boundary': gamma (the default), particles (sets
        //- particles_), or mirror where the wall has mirror ghosts
        //- (mirrors); FatalIOError for any other.  Whether it is mirror
        bool readBoundary(const dictionary& dict, const bool mirrors);


public:

    //- Runtime type information
    TypeName("sphWall");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sphWall,
            dictionary,
            (
                const word& name,
                const dictionary& dict,
                const label dim,
                const polyMesh* meshPtr
            ),
            (name, dict, dim, meshPtr)
        );


    // Constructors

        sphWall(const word& name, const label dim);


    // Selectors

        static autoPtr<sphWall> New
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const polyMesh* meshPtr
        );


    //- Destructor
    virtual ~sphWall() = default;


    // Member Functions

        const word& name() const
        {
            return name_;
        }

        //- Whether the wall is a symmetry plane (mirror images, no gamma)
        virtual bool isMirror() const
        {
            return false;
        }

        //- A mirror plane's (a symmetryPlane's, a plane's with boundary
        //- mirror) point and unit normal into the fluid; zero for others
        virtual Pair<vector> mirrorPlane() const
        {
            return Pair<vector>(Zero, Zero);
        }

        //- Whether the wall is fixed boundary particles behind it
        //- (boundary particles): no gamma, no mirror ghosts, no contact
        //- force; the wall's geometry places them and finds particles
        //- that cross it
        bool boundaryParticles() const
        {
            return particles_;
        }

        //- Whether particles near the wall get mirror ghosts (boundary
        //- mirror) instead of the gamma correction
        virtual bool ghostMirror() const
        {
            return false;
        }

        //- The mirror G(x) of a point, the Jacobian dG/dx, and the signed
        //- distance of x to the wall (positive in the fluid)
        virtual void mirror
        (
            const point& x,
            point& ghost,
            tensor& jacobian,
            scalar& distance
        ) const
        {
            ghost = x;
            jacobian = tensor::I;
            distance = GREAT;
        }

        //- Append the contacts of every particle closer than reach[i]
        //- (and every particle behind the wall), in particle order
        virtual void contacts
        (
            const vectorField& x,
            const scalarField& reach,
            DynamicList<contact>& result
        ) const = 0;

        //- The ends of an open wall (a polyline's first and last points),
        //- round which the fluid could flow unless another wall or the
        //- mesh's edge closes them; none for a closed wall
        virtual List<point> openEnds() const
        {
            return List<point>();
        }

        //- Whether the wall itself closes its open end 'end' (0 the first,
        //- 1 the last): the end lies on the rest of the wall, within tol,
        //- or behind it
        virtual bool closesOwnEnd(const label end, const scalar tol) const
        {
            return false;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
