/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphRelaxation

Description
    A start from rest: the particles of a lattice are not an equilibrium of
    the discrete equations (next to walls, on a polar lattice, over a bed),
    so water meant to be at rest would move.  A Hamiltonian system started
    at an equilibrium stays there; relax() finds one by damped dynamics of
    the same model (the walls, the bed, the equation of state and h of the
    run): the time steps of the solver steered by FIRE (Bitzek et al.,
    Phys. Rev. Lett. 97, 170201, 2006: while the power F.v is positive the
    velocities turn towards the forces and the step grows back to the
    stable one; when it turns negative every particle stops and the step
    halves), with a weak velocity damping exp(-dt/tau), until the largest
    speed, and the largest speed the forces give in the time a wave crosses
    h (|a| h/c), are below tolerance times the largest wave speed sqrt(g d)
    (or c), or the time is up.  The masses are kept; the positions
    and densities relax.

    Used by sphSetParticles (an entry of system/sphSetParticlesDict):
    \verbatim
        relaxation
        {
            time        10;     // largest relaxation time [s]
            tolerance   1e-4;   // stop when max |v|, |a| h/c < tolerance max c [1e-4]
            damping     1;      // tau [s] of the weak damping [time/10]
            maxCo       0.3;    // Courant number of its steps [0.3]
            jitter      0.05;   // first move each particle this fraction
                                // of its spacing (m/rho)^(1/D) [0]
            quenchTime  10;     // the last this many seconds of the time
                                // with the damping quenchDamping [0]
            quenchDamping 0.05; // tau [s] of the quench [0.05]
            correctMasses no;   // yes: the masses corrected at each rest
                                // until the rest has the regions'
                                // densities where the particles see the
                                // bed, to tolerance [no]
            massIterations 10;  // iterations of (S1) at each correction [10]
            massInterval 10;    // [s] also correct every this many seconds
                                // of relaxation, at rest or not [never]
            massMinDepth 0.03;  // [m] correct (and measure) only where
                                // the prescribed depth is at least this:
                                // away from the shoreline [0]
            massUntil   450;    // [s] no correction after this much
                                // relaxation: the rest then found with
                                // the masses as they are [time]
        }
    \endverbatim

    correctMasses.  The masses are kept by the damped dynamics, so the rest
    it finds has the depth that those masses balance, not the prescribed
    one: over a bed step sharper than h (1-D, the bed seen through the
    kernel) the lattice's masses came to rest with eta 1.7e-2 d_max off at
    the step.  With correctMasses each rest is followed by the correction
    of massCorrection (S1) at its positions, and the relaxation goes on
    from there until the mismatch at a rest is below tolerance: over that
    step the lake then stayed within 3.9e-4 d_max of flat over 10 s (dx
    0.05, tolerance 1e-4, 37 s of relaxation; 6.7e-4 at dx 0.025 after 193
    s).  The lake's total mass changes with the masses.  massInterval
    corrects also where the cloud does not come to rest (the
    ringing shoreline of the Okushiri still lake).

    massMinDepth.  Next to a shoreline a particle's depth is its kernel's
    truncated sum (the dry side holds no particles), and its correction
    moves the shoreline, whose rest then takes it back: the mismatch falls
    slowly or not at all, and it holds the deep water's correction back.
    With massMinDepth only the particles whose prescribed depth is at least
    that are corrected and measured; the shallower keep their masses (the
    log says how many).  Measured on the 1-D lake at rest in Thacker's
    parabolic basin (0.68 m deep, dx 0.01, the bed seen through the kernel,
    tests/15-bed, tolerance 1e-6): correcting every mass it is not at rest
    in 60 s, and level to 3.2e-5 d_max, shores included; with massMinDepth
    0.3 m at rest in 1.9 s, the water deeper than 0.3 m level to 2.5e-6,
    the shallower (their lattice masses) to 6.2e-3.  In 1-D the shores can
    be corrected; over the Okushiri bed (2-D) the lake whose every mass was
    corrected came to no rest again after the first correction, and with
    massMinDepth 0.03 (lakeAtRest/okushiri/kernel) it comes to rest with
    its deep water level to 1.5e-3 d_max, the shores' 2.2e-2 left.
    massUntil stops the correction after that much relaxation, so that the
    rest found last is the masses' own (with massInterval a correction may
    come just before the end).

    The weak damping (tau = time/10) lets the damped dynamics leave the
    lattice's saddle and cross the cloud, but over a bed with a shoreline
    (the Okushiri still lake) the total power hardly ever turns negative
    (1 stop in 7500 steps), so the stops do nothing, and the slow local
    modes of the shallow water (omega ~ sqrt(g d)/h, a few rad/s in 1 cm of
    water at h 0.05 m) ring on: after 100 s the largest residual |a| h/c
    was 5e-3 of the largest wave speed.  A quench, the last quenchTime
    seconds damped with tau = quenchDamping, takes out most of what is left:
    measured on that lake (dx 0.04, 100 s), the last 5 s at tau 0.05 s left
    |a| h/c 2.5e-3 and the deep water of the run still to 1.7-4.4e-4
    sqrt(g d) over 5 s (without the quench 5.8e-4 to 2.0e-3); the last 10 s
    at tau 0.2 s left 3.9e-3.

    A regular lattice is an equilibrium (every force cancels by symmetry)
    but, of this Hamiltonian, a saddle and not a minimum of the energy: on a
    doubly periodic square lattice at rest (cubic spline, hRatio 1.3 and 2,
    Wendland C2 1.3 and 1.6) round-off grows by exp(3-7 t) to speeds of
    0.03-0.09 sqrt(g d).  The damped dynamics cannot leave an equilibrium
    where every force is zero; jitter displaces each particle in a random
    direction (seeded by its origId, so the same for any decomposition)
    first, and the relaxation then falls into a minimum of the energy,
    from which the run cannot draw kinetic energy.

SourceFiles
    sphRelaxation.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphRelaxation_H
#define vhSPH_sphRelaxation_H

#include "sphModel.H"
#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sphRelaxation Declaration
\*---------------------------------------------------------------------------*/

class sphRelaxation
{
    // Private Data

        const scalar time_;
        const scalar tolerance_;
        const scalar damping_;
        const scalar maxCo_;
        const scalar jitter_;
        const scalar quenchTime_;
        const scalar quenchDamping_;

        //- Correct the masses on the way, so that the rest found has the
        //- prescribed densities (correctMasses)
        const bool correctMasses_;

        //- Iterations of each correction of the masses
        const label massIterations_;

        //- Relaxation time between two corrections of the masses (also at
        //- rest)
        const scalar massInterval_;

        //- Correct only the masses of particles whose prescribed depth is
        //- at least this (0: every particle's)
        const scalar massMinDepth_;

        //- Relaxation time after which the masses are kept (the rest
        //- found then with them)
        const scalar massUntil_;

        //- The dictionary's name (file and entry), for the messages
        const fileName dictName_;


public:

    //- What a relaxation did
    struct result
    {
        scalar time = 0;
        label steps = 0;
        label peaks = 0;
        scalar maxSpeed = 0;        //- |a| h/c at the end
        scalar waveSpeed = 0;       //- the largest c of the cloud
        bool converged = false;
        label nMoved = 0;           //- moved off a mirror wall at the end
        scalar densityMismatch = -1;//- largest |rho - rho0|/max rho0 (-1: none)
    };


    //- The prescribed density of a particle (by its id) where it sees the
    //- bed at b (not positive: none prescribed there)
    typedef std::function<scalar(const label id, const scalar b)>
        densityTarget;


    // Constructors

        //- From the sub-dictionary relaxation
        explicit sphRelaxation(const dictionary& dict);


    // Member Functions

        //- Whether it corrects the masses (correctMasses)
        bool correctsMasses() const
        {
            return correctMasses_;
        }

        //- Relax the model's cloud (its positions, masses, densities as a
        //- first guess) to rest; the velocities are zero at the end
        result relax
        (
            sphModel& model,
            const densityTarget& target = densityTarget()
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
