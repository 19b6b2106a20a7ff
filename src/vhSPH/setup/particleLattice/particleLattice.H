/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::particleLattice

Description
    A regular lattice of particle sites of spacing dx (square/cubic,
    hexagonal in 2-D, or polar in 2-D: rings of radius (k + 1/2) dx about
    the origin, each with round(2 pi r/dx) sites, for circular domains
    whose walls it follows), anchored at an origin, and the particle mass
    that makes the SPH density of the lattice exactly a prescribed value
    (for the polar lattice, the square lattice's sum is used).

    With h = hRatio (m/rho)^(1/d) (eq. 8 with rho h^d = hRatio^d m), the
    density of an infinite lattice is rho = m L(h), L(h) = sum_J W(r_J, h),
    and h solves h^d L(h) = hRatio^d whatever m is; so
        m = rho/L(h)
    gives the interior density rho exactly (massFrom latticeSum), where
    m = rho dx^d (massFrom spacing) gives it to the lattice-sum error of the
    kernel (about 1e-3 for the cubic spline with hRatio 1.3).

SourceFiles
    particleLattice.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_particleLattice_H
#define vhSPH_particleLattice_H

#include "sphKernel.H"
#include "pointField.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class particleLattice Declaration
\*---------------------------------------------------------------------------*/

class particleLattice
{
public:

    enum class type { square, hexagonal, polar };


private:

    // Private Data

        const label dim_;
        const type type_;
        const scalar dx_;
        const point origin_;


public:

    // Constructors

        particleLattice
        (
            const label dim,
            const type latticeType,
            const scalar dx,
            const point& origin
        );


    // Member Functions

        //- Volume (area, length) per site (on average for polar)
        scalar siteVolume() const;

        //- Volume of a site at p (the ring cell for polar)
        scalar siteVolume(const point& p) const;

        //- Sites inside a box (including the box's lower faces)
        pointField sites(const boundBox& box) const;

        //- L(h) = sum over the infinite lattice of W(r_J, h), site 0 included
        scalar kernelSum(const sphKernel& kernel, const scalar h) const;

        //- h with h^d L(h) = hRatio^d (eq. 8 on the lattice)
        scalar smoothingLength(const sphKernel& kernel, const scalar hRatio) const;

        //- Mass per site that gives density rho: rho/L(h) ("latticeSum")
        scalar calibratedMass
        (
            const sphKernel& kernel,
            const scalar hRatio,
            const scalar rho
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
