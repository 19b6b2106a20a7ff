/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::contactBarrier

Description
    A short-range repulsion that keeps particles off gamma walls (not from
    the paper).  To first order the gamma wall pulls a uniform fluid at rest
    towards itself (the neighbours of a particle that moves towards the wall
    lose density, and nothing stands for the fluid behind the wall that a
    mirror image would give); the barrier holds the particles within a
    fraction of h of the wall.  Its potential per unit mass, for a particle
    at distance y from the wall,
        phi(y) = K (r0/y - 1)^2   for y < r0,  0 beyond,
    with r0 = wallBarrier h_ref (h at the reference density, a constant of
    the particle) and K = c(rho_ref)^2, is part of the energy: the
    acceleration -dphi/dy n is its exact derivative, and phi''(y) = omega^2
    bounds the stable step, dt <= maxCo/omega.  At or behind the wall the
    barrier acts as at 1% of its reach.

    \verbatim
        wallBarrier     0.25;       // r0/h [0.25]; 0: no barrier
    \endverbatim

SourceFiles
    contactBarrier.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_contactBarrier_H
#define vhSPH_contactBarrier_H

#include "sphCloud.H"
#include "wallContacts.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class contactBarrier Declaration
\*---------------------------------------------------------------------------*/

class contactBarrier
{
    // Private Data

        //- Reach over h (0: no barrier)
        const scalar fraction_;

        //- Energy scale K = c(rho_ref)^2
        const scalar K_;

        //- h of a particle at the reference density: from rho h^d (variable
        //- h) or its own h (constant h)
        const bool variableH_;
        const scalar rhoRef_;
        const label dim_;


    // Private Member Functions

        //- The distance the barrier uses for a contact at y
        static inline scalar distance(const scalar y, const scalar r0)
        {
            return max(y, 0.01*r0);
        }

        //- 1/omega, omega^2 = phi''(y), at the (clamped) distance y of a
        //- contact of reach r0 (GREAT beyond the reach)
        inline scalar inverseOmega(const scalar y, const scalar r0) const;


public:

    // Constructors

        //- From the entry wallBarrier of dict, the reference density and
        //- its sound speed
        contactBarrier
        (
            const dictionary& dict,
            const bool variableH,
            const scalar rhoRef,
            const scalar cRef,
            const label dim
        );


    // Member Functions

        bool active() const
        {
            return fraction_ > 0;
        }

        //- Reach r0 of the barrier for particle i
        inline scalar reach(const sphCloud& cloud, const label i) const;

        //- Add the barrier's acceleration to accel; return its energy
        //- sum_I m_I phi(y_I)
        scalar addAcceleration
        (
            const sphCloud& cloud,
            const wallContacts& contacts,
            vectorField& accel
        ) const;

        //- The barrier's energy in the current state
        scalar energy
        (
            const sphCloud& cloud,
            const wallContacts& contacts
        ) const;

        //- 1/omega of the stiffest contact (GREAT without one), at the
        //- depth each particle reaches in the step: the step is at most
        //- maxCo times this, the largest step dt (up to the particle's own
        //- CFL step maxCo h/(c + |v|)) with dt <= maxCo/omega at the
        //- distance y - |v.n| dt it closes to
        scalar timeScale
        (
            const sphCloud& cloud,
            const wallContacts& contacts,
            const scalar maxCo
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
