/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::filledSites

Description
    The sites that sphSetParticles fills (regionFilling): their positions,
    regions and densities, in site order (the initial cloud's ids), and per
    region the counts of particles and of dry sites and the densities' range;
    the sites left empty by a wall.

SourceFiles
    filledSitesI.H
    filledSites.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_filledSites_H
#define vhSPH_filledSites_H

#include "DynamicList.H"
#include "pointField.H"
#include "scalarField.H"
#include "sphRegion.H"
#include "sphCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class filledSites Declaration
\*---------------------------------------------------------------------------*/

struct filledSites
{
    // Public Data

        //- The sites, their regions and densities
        DynamicList<point> x;
        DynamicList<label> owner;
        DynamicList<scalar> rho;

        //- Per region: particles, sites left dry (the bed at or above eta),
        //- and the range of the densities
        labelList count;
        labelList nDry;
        scalarField rhoMin;
        scalarField rhoMax;

        //- Sites left empty near a wall (or behind it)
        label nRemoved = 0;


    // Constructors

        //- None yet, for nRegions regions
        explicit filledSites(const label nRegions);


    // Member Functions

        //- A particle at p of the given region and density
        inline void append(const point& p, const label region, const scalar r);

        //- Each particle of the cloud (by its id: the site) the velocity of
        //- its region
        void setVelocities
        (
            sphCloud& cloud,
            const PtrList<sphRegion>& regions
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "filledSitesI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
