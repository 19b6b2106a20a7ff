/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::massCorrection

Description
    Masses corrected so that the density solution of the run's model (its
    kernel, h, walls and mirrors) reproduces the prescribed density at every
    particle (massIterations of system/sphSetParticlesDict): where the
    density varies (a free surface over a bed) the lattice sum with one mass
    per region's density is not the prescribed profile, and the water would
    move.  A fixed point of
    \f[
        m_I \leftarrow m_I \rho^0_I/\rho_I(m)                       (S1)
    \f]
    (rho = sum_J m_J W_IJ(h): smooth errors decay at once, the highest
    frequencies of the lattice slowly).

SourceFiles
    massCorrection.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_massCorrection_H
#define vhSPH_massCorrection_H

#include "sphModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class massCorrection Declaration
\*---------------------------------------------------------------------------*/

class massCorrection
{
    // Private Data

        //- Number of iterations of (S1)
        const label nIterations_;


public:

    // Constructors

        explicit massCorrection(const label nIterations);


    // Member Functions

        //- The largest |rho_I - rho0_I|/max rho0 of the cloud's density
        //- solution against the prescribed densities rho0 (by the cloud's
        //- ids: site order; a particle with rho0 not positive, none
        //- prescribed, and a wall's are left out)
        static scalar densityMismatch
        (
            const sphCloud& cloud,
            const UList<scalar>& rho0
        );

        //- One iteration of (S1) on the model's cloud (the particles with a
        //- prescribed density), then its density solution again
        static void correctOnce(sphModel& model, const UList<scalar>& rho0);

        //- The cloud's masses by (S1), through the model's density solution;
        //- the cloud comes back in the model's order, at rest
        void correct
        (
            sphModel& model,
            sphCloud& cloud,
            const UList<scalar>& rho0
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
