/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphGhosts

Description
    Mirror images of the particles near mirror walls: ghost g of particle P
    sits at G(x_P) (the reflection in the wall: a plane, or the radial
    reflection in a circle), carries P's mass, density, smoothing length and
    pressure, and moves with the velocity dG/dx v_P.  The ghosts are slaved
    to their particles: the energy is that of the particles alone, and the
    force on a particle includes, through the Jacobian, what its ghosts feel
    (dG/dx_P)^T f_g, so that the forces remain the exact derivative of the
    energy.  A uniform fluid at rest against a mirror wall is in
    equilibrium (to the wall's curvature), where a gamma wall pulls it in.

    The neighbour lists are built over the particles followed by the
    ghosts; an entry j >= nReal is ghost j - nReal.

SourceFiles
    sphGhosts.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphGhosts_H
#define vhSPH_sphGhosts_H

#include "vectorField.H"
#include "tensorField.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class sphGhosts Declaration
\*---------------------------------------------------------------------------*/

struct sphGhosts
{
    //- Number of real particles (ghost g is point nReal + g)
    label nReal = 0;

    //- Ghost positions, parents and Jacobians dG/dx at the parent
    vectorField position;
    labelList parent;
    tensorField jacobian;

    //- The mirror that made each ghost (sphWalls::moveGhosts): the index
    //- of the wall among the mirror walls, or their number plus the index
    //- of the corner's pair of walls
    labelList mirror;

    //- Ghosts of each particle: [offsets[i], offsets[i+1])
    labelList offsets;

    label size() const
    {
        return parent.size();
    }

    bool empty() const
    {
        return parent.empty();
    }

    //- No ghosts, for n particles
    void clear(const label n)
    {
        nReal = n;
        position.clear();
        parent.clear();
        jacobian.clear();
        mirror.clear();
        offsets.setSize(n + 1);
        offsets = 0;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
