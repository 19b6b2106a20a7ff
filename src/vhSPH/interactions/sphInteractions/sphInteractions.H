/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphInteractions

Description
    The particle-pair loops of the method, one virtual call per loop:
      - solveDensity     density by Newton-Raphson with h = h(rho)
                         (eqs. 51-58, beta of eq. 24 corrected), or the
                         plain sum with constant h (standard SPH)
      - internalForces   -T_I/m_I of eq. (41) with the wall contact force
                         (42), and the density rate (25)
      - newtonianViscosity  -T_vis/m from the dissipative potential
                         (43)-(48) with linearly consistent (corrected)
                         gradients (newtonianTerms.H)
      - artificialViscosity Monaghan (1992) pair viscosity (not from the
                         paper), for bores and shocks (monaghanPi.H)
      - interpolate      Shepard SPH interpolation at query points
                         (sphPointInterpolation)

    The lists run over the particles and their mirror ghosts (sphGhosts);
    neighbourDecoder says what each entry stands for.

    Selected for a kernel by New(kernel): the implementation
    sphInteractionsImpl<Shape> is a template on the kernel shape and
    dimension, so that the kernel is inlined in every loop, and each shape
    registers its three dimensions (makeSphInteractions.H).

SourceFiles
    sphInteractions.C
    sphInteractionsNew.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphInteractions_H
#define vhSPH_sphInteractions_H

#include "sphCloud.H"
#include "pointField.H"
#include "neighbourSearch.H"
#include "wallContacts.H"
#include "wallCorrection.H"
#include "sphGhosts.H"
#include "sphKernel.H"
#include "runTimeSelectionTables.H"
#include "boolList.H"
#include "tensorField.H"
#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Controls of the density solution
struct densityControls
{
    //- Variable h (the paper) or constant h (standard SPH)
    bool variableH = true;

    //- Relative residual |R|/rho to reach (eq. 58)
    scalar tolerance = 1e-13;

    //- Largest number of Newton-Raphson iterations
    label maxIterations = 25;

    //- h may not grow past this times h at the reference density (a
    //- particle that drifts away alone would have no solution); there the
    //- particle keeps that h (the plain sum, beta = 1/Gamma)
    scalar maxHRatio = 100;

    //- h may not grow past this length either, the same for every particle
    //- (the cap above scales with each particle's mass); GREAT: none
    scalar maxH = GREAT;

    //- h may not fall below this length, the same for every particle (a
    //- light particle next to heavy ones would shrink its h below the
    //- spacing); there the particle keeps it (constant h); 0: none
    scalar minH = 0;

    //- The floor's relative width w: 0, a hard floor (h = max(h(rho),
    //- minH), the force jumping by beta at it); w > 0, h joins it in C1
    //- between (1 - w) minH and (1 + w) minH (particleRelations::flooredH),
    //- the relation h(rho) of every particle there, beta from its slope
    scalar minHBlend = 0;

    //- The reference density
    scalar referenceDensity = 1;
};


//- Coefficients of a pair viscosity evaluated in the loop of the internal
//- forces (alpha = beta = 0: none): Monaghan's (1992) form, or the signal
//- velocity form of Monaghan (1997), modelled on Riemann solvers
struct pairViscosity
{
    scalar alpha = 0;
    scalar beta = 0;
    bool signalVelocity = false;

    bool active() const
    {
        return alpha > 0 || beta > 0;
    }
};


//- What one density solution did
struct densityStatistics
{
    //- Newton-Raphson corrections, summed over particles
    label totalIterations = 0;

    //- Largest number of corrections of a particle
    label maxIterations = 0;

    //- Particles that did not reach the tolerance
    label nUnconverged = 0;

    //- One of them (or -1), with its residual
    label firstUnconverged = -1;
    scalar worstResidual = 0;

    //- Particles whose kernel grew past the search radius (set by
    //- sphModel::solveDensity, with the buffers' prescribed h)
    label nOutOfReach = 0;

    //- Particles with a non-positive or non-finite result
    label nInvalid = 0;
    label firstInvalid = -1;

    //- Particles held at a bound of h (minH, maxH, maxHRatio)
    label nCapped = 0;
};


//- Fills the halo entries (after the local ones) of a per-particle field
//- from the ranks that own them, in a parallel run (empty in serial)
typedef std::function<void(tensorField&)> haloFill;


//- Values interpolated at query points (sphPointInterpolation)
struct pointValues
{
    //- sum_J V_J W_J: about 1 in the fluid, 0 away from it
    scalarField volumeFraction;

    //- Shepard-normalised density, pressure, smoothing length, velocity
    scalarField density;
    scalarField pressure;
    scalarField smoothingLength;
    vectorField velocity;

    //- Zero values at n points
    void setSize(const label n)
    {
        volumeFraction.setSize(n, Zero);
        density.setSize(n, Zero);
        pressure.setSize(n, Zero);
        smoothingLength.setSize(n, Zero);
        velocity.setSize(n, Zero);
    }
};


/*---------------------------------------------------------------------------*\
                       Class sphInteractions Declaration
\*---------------------------------------------------------------------------*/

class sphInteractions
{
public:

    //- Runtime type information
    TypeName("sphInteractions");


    // Declare run-time constructor selection table: one entry per kernel
    // shape and dimension, named <kernel><dim> (cubicSpline2, ...)

        declareRunTimeSelectionTable
        (
            autoPtr,
            sphInteractions,
            kernel,
            (),
            ()
        );


    // Constructors

        sphInteractions() = default;


    // Selectors

        //- The loops compiled for the kernel's shape in its dimension
        static autoPtr<sphInteractions> New(const sphKernel& kernel);


    //- Destructor
    virtual ~sphInteractions() = default;


    // Member Functions

        //- Number of space dimensions
        virtual label dim() const = 0;

        //- Solve the density of every particle, starting from the current
        //- cloud.density; sets density, smoothingLength, beta, wallGamma,
        //- nNeighbours, densityIterations.  (Whether h grew past the lists
        //- is the caller's to check: sphModel, which knows which densities
        //- it prescribes.)  When hSlope is sized, dh/drho of each local
        //- particle goes into it (0 where h is held: constant h, a bound)
        virtual densityStatistics solveDensity
        (
            sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const wallContacts& contacts,
            const wallCorrection& correction,
            const densityControls& controls,
            UList<scalar>& hSlope
        ) const = 0;

        //- Acceleration from the internal and wall forces, -T_I/m_I
        //- (eqs. 41-42), set into accel; density rate (25) into rhoDot,
        //- both with the cloud's velocity.  Needs pressure and beta in the
        //- cloud.  potentialQ, when sized (the halo included), is a
        //- potential's part of dE/drho_I per unit mass beside p_I/rho_I^2
        //- (the bed averaged over the kernel, bedSampling):
        //- Q_I = beta_I (p_I/rho_I^2 + potentialQ_I).  With an active pair
        //- viscosity its acceleration is added in the same loop, and its
        //- dissipation rate returned (else 0).
        virtual scalar internalForces
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const wallContacts& contacts,
            const wallCorrection& correction,
            vectorField& accel,
            scalarField& rhoDot,
            const UList<scalar>& potentialQ,
            const pairViscosity& viscosity = pairViscosity()
        ) const = 0;

        //- Add -T_vis/m (48) of a Newtonian fluid of kinematic viscosity
        //- nu, for the velocities U, to accel.  Returns the dissipation
        //- rate 2 pi_dis = sum_I v_I . T_vis_I >= 0.
        virtual scalar newtonianViscosity
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const scalar nu,
            const vectorField& U,
            vectorField& accel,
            const haloFill& fillHalo = haloFill()
        ) const = 0;

        //- Add the pair viscosity (Monaghan's 1992 form, or the signal
        //- velocity form) for the velocities U to accel.  Returns the
        //- dissipation rate.
        virtual scalar artificialViscosity
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const pairViscosity& viscosity,
            const vectorField& U,
            vectorField& accel
        ) const = 0;

        //- Dissipative potential pi_dis = sum m nu d':d' (44, 45) for
        //- velocities U (for tests of T_vis = d pi_dis/d v)
        virtual scalar dissipativePotential
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const scalar nu,
            const vectorField& U
        ) const = 0;

        //- At the query points the lists were built with (after the
        //- particles and their ghosts; see neighbourSearch::build), the
        //- Shepard-normalised interpolation of the particle fields and the
        //- volume fraction, zero at the points marked skip (behind a wall)
        virtual void interpolate
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const pointField& points,
            const boolList& skip,
            pointValues& values
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
