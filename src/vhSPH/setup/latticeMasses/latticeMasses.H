/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::latticeMasses

Description
    The masses of the particles that sphSetParticles puts on the filled
    sites (massFrom of system/sphSetParticlesDict): from the kernel sum of
    the lattice (of the square lattice of the same spacing for polar), so
    that the interior density is exact (particleLattice), or from the site
    volume (for polar the ring cell's area, scaled as the square lattice's
    sum).  With equalMass one for all: the kernel sum of a lattice in units
    of its spacing is the same at any spacing, so the lattice of spacing dx
    gives it.  And the initial cloud of these masses, the log of the
    lattice and of each region's particles.

SourceFiles
    latticeMasses.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_latticeMasses_H
#define vhSPH_latticeMasses_H

#include "latticeSettings.H"
#include "filledSites.H"
#include "sphModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class latticeMasses Declaration
\*---------------------------------------------------------------------------*/

class latticeMasses
{
    // Private Data

        const latticeSettings& settings_;

        //- The lattice of spacing dx, and the one of its kernel sum
        const particleLattice lattice_;
        const particleLattice sumLattice_;

        //- Number of space dimensions, hRatio, and the water density of
        //- shallow water (0 otherwise)
        const label dim_;
        const scalar hRatio_;
        const scalar rhoW_;

        //- h of the lattice (eq. 8 on it) and its kernel sum L(h)
        const scalar h_;
        const scalar kernelSum_;

        //- With equalMass: rho times the site volume (regionFilling), and
        //- the mass of every particle
        const scalar equalMassPerSite_;
        const scalar equalMass_;


public:

    // Constructors

        latticeMasses
        (
            const latticeSettings& settings,
            const sphModel& model,
            const scalar rhoW,
            const scalar equalMassPerSite
        );


    // Member Functions

        //- The initial cloud on the filled sites (whose positions it takes):
        //- these masses, the sites' densities, the regions' velocities, and
        //- the sites' indices as ids
        sphCloud cloud
        (
            filledSites& filled,
            const PtrList<sphRegion>& regions
        ) const;

        //- The lattice, the masses and each region's particles
        void info
        (
            Ostream& os,
            const filledSites& filled,
            const PtrList<sphRegion>& regions
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
