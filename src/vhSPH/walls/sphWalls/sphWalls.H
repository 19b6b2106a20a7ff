/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphWalls

Description
    The walls of a case (constant/sphWalls: one sub-dictionary per wall,
    each with its type), and the per-particle contact lists built from them
    once per step.

    \verbatim
        left   { type plane;  point (0 0 0); normal (1 0 0); }
        pond   { type circle; centre (0 0 0); radius 5; fluid inside; }
    \endverbatim

SourceFiles
    sphWalls.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphWalls_H
#define vhSPH_sphWalls_H

#include "sphWall.H"
#include "wallContacts.H"
#include "sphGhosts.H"
#include "PtrList.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class sphWalls Declaration
\*---------------------------------------------------------------------------*/

class sphWalls
{
    // Private Data

        PtrList<sphWall> walls_;


    // Private Member Functions

        //- Whether p lies on the wall (within tol) or behind it
        static bool onOrBehind
        (
            const sphWall& wall,
            const point& p,
            const scalar tol
        );

        //- FatalIOError for an open end of a wall (a polyline's) that is
        //- inside the mesh and closed by no other wall nor by the wall
        //- itself
        void checkOpenEnds
        (
            const dictionary& dict,
            const boundBox& meshBounds,
            const label dim
        ) const;

        //- The indices of the walls whose mirror is made by explicit ghost
        //- particles (circles), in wall order: the numbering of the ghosts'
        //- mirrors (buildGhosts, moveGhosts)
        labelList ghostMirrorWalls() const;


public:

    //- A particle behind a wall
    struct crossing
    {
        label count = 0;        //- Particles behind some wall
        label particle = -1;    //- One of them
        label wall = -1;        //- and its wall
        scalar distance = 0;    //- and how far behind
    };


    //- The smallest distance of a particle from a wall, in its spacing
    //- (m/rho)^(1/d): nearer, it meets its own mirror image or the contact
    //- barrier's force, and the time step collapses
    static scalar minClearance()
    {
        return 0.1;
    }


    // Constructors

        //- No walls
        sphWalls() = default;

        //- From a dictionary of walls
        sphWalls
        (
            const dictionary& dict,
            const label dim,
            const polyMesh* meshPtr
        );


    // Member Functions

        label size() const
        {
            return walls_.size();
        }

        bool empty() const
        {
            return walls_.empty();
        }

        const sphWall& operator[](const label i) const
        {
            return walls_[i];
        }

        //- Contacts of every particle within reach[i] of a wall, ordered by
        //- particle, then wall.  The boundary particles of walls (those
        //- with wallOf[i] >= 0, when wallOf is given) have none; the
        //- contacts of a wall of boundary particles are barrierOnly (no
        //- gamma: the contact barrier and the crossing checks)
        void build
        (
            const vectorField& x,
            const scalarField& reach,
            wallContacts& result,
            const labelUList& wallOf = labelUList::null()
        ) const;

        //- Whether some wall has boundary particles
        bool hasBoundaryParticles() const;

        //- Particles behind a wall: negative distance in the contacts, or
        //- behind a symmetry plane
        crossing behind
        (
            const wallContacts& contacts,
            const vectorField& x,
            const labelUList& wallOf = labelUList::null()
        ) const;

        //- Signed distance of p to a symmetry plane or mirror wall
        //- (positive in the fluid)
        static scalar mirrorDistance(const sphWall& wall, const point& p);

        //- The symmetry planes (point, unit normal)
        List<Pair<vector>> mirrors() const;

        //- Whether each point lies behind some wall (outside the fluid)
        boolList outside(const vectorField& x) const;

        //- Put particles behind a mirror wall (symmetry plane or boundary
        //- mirror) back: x -> G(x), and v, a -> dG/dx v, a; their number
        label reflectBehindMirrors
        (
            vectorField& x,
            vectorField& v,
            vectorField& a
        ) const;

        //- Mirror ghosts of the particles within reach of the walls with
        //- boundary mirror, and their ids (for the search), from the
        //- particles' ids.  The reach is the largest list radius: a ghost
        //- of J lies at least J's wall distance from every particle, and
        //- any particle I with a larger radius R_I may see it.  In the
        //- corner of two walls whose mirrors commute the images of the
        //- images are ghosts too.  The ghost ids start at idBase (default:
        //- past the largest id of x)
        void buildGhosts
        (
            const vectorField& x,
            const scalarField& reach,
            const labelUList& ids,
            sphGhosts& ghosts,
            DynamicList<label>& ghostIds,
            const label idBase = -1
        ) const;

        //- The ghosts of buildGhosts (the same parents and mirrors) moved
        //- with their particles at x: positions and Jacobians, bitwise
        //- those buildGhosts gives at x (kept neighbour lists)
        void moveGhosts(const vectorField& x, sphGhosts& ghosts) const;

        //- Whether the ghosts that buildGhosts made with the largest reach
        //- buildReach, hold every ghost it would make now (particles at x,
        //- largest reach reach; move: a bound on each one's move since the
        //- ghosts were made).  A particle
        //- that moved by less than buildReach - reach is as far from a wall
        //- it had no ghost of as then, beyond reach; the others are tested
        //- (within reach of one wall: its ghost is there; of two: no)
        bool ghostsHeld
        (
            const vectorField& x,
            const UList<scalar>& move,
            const sphGhosts& ghosts,
            const scalar reach,
            const scalar buildReach
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
