/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::neighbourDecoder

Description
    What an entry of a neighbour list stands for, in one place for every
    pair loop and the point interpolation.  The lists run over the points
    the search was built with, in this order:
        [0, nReal)                  particles (their data in the cloud)
        [nReal, nReal + nGhosts)    mirror ghosts (sphGhosts): the data of
                                    their parent, the velocity dG/dx v
        beyond                      query points (the point interpolation)
    and an entry holds the point's index and the periodic or symmetry image
    it is seen through (neighbourSearch::index, image).

    decode() gives the particle whose data the entry carries, the ghost
    index (-1 for a particle), and the separation T(x_J) - x_I in the first
    Dim directions (the others zero).

SourceFiles
    neighbourDecoder.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_neighbourDecoder_H
#define vhSPH_neighbourDecoder_H

#include "neighbourSearch.H"
#include "sphGhosts.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class neighbourDecoder Declaration
\*---------------------------------------------------------------------------*/

class neighbourDecoder
{
    // Private Data

        //- Positions of the particles
        const vectorField& x_;

        //- Their mirror ghosts (nReal: the number of particles)
        const sphGhosts& ghosts_;

        //- The images of the search (0: the identity)
        const List<imageTransform>& images_;


public:

    // Constructors

        neighbourDecoder
        (
            const vectorField& x,
            const sphGhosts& ghosts,
            const neighbourSearch& lists
        )
        :
            x_(x),
            ghosts_(ghosts),
            images_(lists.images())
        {}


    // Member Functions

        //- Number of particles: rows and entries below it are particles
        label nReal() const
        {
            return ghosts_.nReal;
        }

        //- Whether an entry is a particle or a ghost (not a query point)
        inline bool isParticleOrGhost(const label entry) const
        {
            return neighbourSearch::index(entry) < ghosts_.nReal + ghosts_.size();
        }

        //- The particle whose data the entry carries (for a ghost: its
        //- parent), the ghost index (-1 for a particle) and the separation
        //- d = T(x_J) - x_I through the entry's image, in Dim directions
        template<int Dim>
        inline label decode
        (
            const label entry,
            const point& xi,
            vector& d,
            label& ghost
        ) const
        {
            const label j = neighbourSearch::index(entry);
            const label k = neighbourSearch::image(entry);
            label p;
            point xj;
            if (j < ghosts_.nReal)
            {
                p = j;
                ghost = -1;
                xj = x_[j];
            }
            else
            {
                ghost = j - ghosts_.nReal;
                p = ghosts_.parent[ghost];
                xj = ghosts_.position[ghost];
            }
            if (k)
            {
                xj = images_[k].apply(xj);
            }
            d.x() = xj.x() - xi.x();
            d.y() = Dim > 1 ? xj.y() - xi.y() : 0;
            d.z() = Dim > 2 ? xj.z() - xi.z() : 0;
            return p;
        }

        //- The velocity of a decoded neighbour (a ghost moves with
        //- dG/dx v_P), through the entry's image
        inline vector velocity
        (
            const label entry,
            const label p,
            const label ghost,
            const vectorField& U
        ) const
        {
            const vector v =
                ghost < 0 ? U[p] : (ghosts_.jacobian[ghost] & U[p]);
            const label k = neighbourSearch::image(entry);
            return k == 0 ? v : images_[k].applyVector(v);
        }

        //- The image of an entry, as a transformation
        inline const imageTransform& image(const label entry) const
        {
            return images_[neighbourSearch::image(entry)];
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
