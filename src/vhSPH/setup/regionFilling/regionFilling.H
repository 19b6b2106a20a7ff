/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::regionFilling

Description
    The sites of the regions of system/sphSetParticlesDict (sphSetParticles):
    each to the last region holding it, none nearer than the wall clearance
    to a wall or behind it, nor (for a free-surface elevation eta) where the
    bed is at or above eta; on one lattice, or with equal masses:

    - in 1-D the sites follow the mass along the line, M(x) = int rho dx, at
          M(x_k) = (k + 1/2) m_x,    i.e.  x_{k+1} = x_k + m_x/rho(x),
      with m_x = rhoMax dx (adjusted so that each wet stretch holds a whole
      number of particles), the clearance in units of each site's spacing;
    - in 2-D and 3-D each region has its own lattice (square or hexagonal)
      of spacing dx (rhoMax/rho)^(1/d), rho the region's uniform density.

SourceFiles
    regionFilling.C
    regionFillingEqualMassLine.C
    regionFillingEqualMassLattices.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_regionFilling_H
#define vhSPH_regionFilling_H

#include "latticeSettings.H"
#include "filledSites.H"
#include "sphModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class regionFilling Declaration
\*---------------------------------------------------------------------------*/

class regionFilling
{
    // Private Data

        const latticeSettings& settings_;
        const PtrList<sphRegion>& regions_;
        const sphModel& model_;
        const boundBox meshBounds_;

        //- The regions' dictionary (for the messages)
        const dictionary& regionsDict_;


    // Private Member Functions

        //- The last region holding p, or -1
        label lastRegionHolding(const point& p) const;

        //- The bed's elevation at the sites (zero for a flat bed)
        scalarField bedAt(const UList<point>& sites) const;

        //- The lattice sites over a box that holds the regions; in the
        //- directions without motion at the mesh's mid-plane
        pointField latticeSites
        (
            const particleLattice& lattice,
            boundBox all
        ) const;

        //- Fills the sites of a lattice over the box all: each site to the
        //- last region holding it (and only those of region onlyRegion if
        //- >= 0: its own lattice with equalMass), none nearer than clearance
        //- to a wall or behind it, nor (for a free-surface elevation eta)
        //- where the bed is at or above eta
        void fillLattice
        (
            const particleLattice& lattice,
            const boundBox& all,
            const label onlyRegion,
            const scalar clearance,
            filledSites& filled
        ) const;


        // Equal masses on a line (1-D)

            //- A stretch of the line of one region and one density
            struct linePiece
            {
                scalar begin;
                scalar end;
                label region;
                scalar rho;
            };

            //- The stretches of the line that the regions fill, in order,
            //- each of one density: between the regions' ends, and of at
            //- most dx/8 under eta over a bed (a midpoint rule for the
            //- mass); none where the bed is at or above eta
            DynamicList<linePiece> linePieces(const point& midPlane) const;

            //- Fills the line with particles of equal mass: in each wet
            //- stretch (pieces end to end), the sites where the mass from
            //- the stretch's start M(x) = int rho dx is
            //- M_k = M_0 + (k + 1/2) mx, k = 0 .. N-1, so that
            //- x_{k+1} = x_k + mx/rho(x) (mx/rho: the spacing; dx where rho
            //- is largest).  N is the stretch's mass in units of rhoMax dx,
            //- rounded; mx the total mass over the total N, and M_0 centres
            //- the N particles in the stretch.  Sites nearer to a wall than
            //- clearance times their spacing are left out (a stretch's first
            //- site, half a spacing from a wall at its start, is kept).
            //- Returns mx: mass (times the site length) per particle
            scalar fillEqualMassLine(filledSites& filled) const;


        // Equal masses on a lattice per region (2-D, 3-D)

            //- A warning when a region's lattice of the given spacing does
            //- not fit a periodic length (a whole number of rows, even for
            //- hexagonal rows in y): its rows would meet across the period
            //- at another spacing
            void warnSeam(const sphRegion& region, const scalar spacing) const;

            //- Fills each region with its own lattice of spacing
            //- dx (rhoMax/rho)^(1/d) (the regions' densities must be uniform,
            //- from depth or rho).  Returns rhoMax times the site volume at
            //- spacing dx: the mass (for massFrom spacing) of every particle
            scalar fillEqualMassLattices(filledSites& filled) const;


public:

    // Constructors

        regionFilling
        (
            const latticeSettings& settings,
            const PtrList<sphRegion>& regions,
            const sphModel& model,
            const boundBox& meshBounds,
            const dictionary& regionsDict
        );


    // Member Functions

        //- A box that holds the regions
        boundBox regionsBounds() const;

        //- Fills the regions' sites: on one lattice, or with equal masses.
        //- Returns the equal mass per site (rho times the site volume; 0
        //- without equalMass)
        scalar fill(filledSites& filled) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
