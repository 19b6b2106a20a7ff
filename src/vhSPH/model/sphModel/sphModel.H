/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphModel

Description
    The method of Bonet and Rodriguez-Paz (2005) on a particle cloud,
    independent of any mesh: the models chosen in sphProperties, the cloud,
    its neighbour and wall-contact lists, and one time step in the paper's
    order (section 7), each part a function of its own:

        kick      v(n+1/2) = v(n) + dt/2 a(n)                 (59, 61)
        drift     x(n+1)   = x(n) + dt v(n+1/2)               (60)
        boundary  particles behind mirrors put back, periodic wrap, the
                  domain check
        predict   rho(0)   = rho(n) exp(dt rhoDot/rho)        (57), with
                  the rate at the half step extrapolated from this step's
                  and the last (second order; the paper's form is first)
        search    neighbour lists and wall contacts, radius 2h(1 + margin)
        density   Newton-Raphson to tolerance, h = h(rho), beta (51-58, 24)
        state     p, c, pi from the equation of state         (33)
        forces    a(n+1) = g - (T + T_vis)/m - g grad b       (41, 42, 48, 49)
                  with the contact barrier of gamma walls (contactBarrier)
                  and the bed b(x) of shallow water (sphBed)
        kick      v(n+1) = v(n+1/2) + dt/2 a(n+1)

    which is the leap-frog (59)-(61) with variable steps written as
    kick-drift-kick: the same positions and half-step velocities, with
    v(n) at the step for output, energies and restarts.  Viscous forces use
    the predicted v(n+1/2) + dt/2 a(n).  With bed friction (sphFriction),
    its exact decay of the velocities over dt/2 comes before the first kick
    and after the last (Strang splitting).

    Dictionary (constant/sphProperties; defaults in brackets):
    \verbatim
        nDimensions      2;              // 1, 2 or 3
        kernel           cubicSpline;    // wendlandC2, wendlandC4
        wallCorrection   exact;          // [exact] | paperFit (2-D)
        smoothingLength  variable;       // [variable] | constant
        hRatio           1.3;            // h0/(m/rho0)^(1/d), [1.3]
        density
        {
            tolerance       1e-13;       // relative residual (58) [1e-13]
            maxIterations   25;          // [25]
            maxHRatio       100;         // h cap over h(rho_ref) [100]
            maxH            0.1;         // h cap in m, every particle [none]
            minH            0.02;        // h floor in m, every particle [none]
            minHBlend       0.2;         // C1 floor from (1 - w) to (1 + w)
                                         // minH, w in [0, 0.9] [0: hard]
        }
        neighbourMargin  0.02;           // list radius 2h(1 + margin) [0.02]
        neighbourSkin    0.2;            // lists kept over steps: built with
                                         // radius 2h(1 + margin)(1 + skin)
                                         // [0.2]; 0: built every step
        wallBarrier      0.25;           // contact barrier reach / h [0.25]; 0: none
        reorderInterval  10;             // Morton re-sort every N steps [10]
        equationOfState  { type shallowWater; rhoW 1000; }
        dissipation      { type none; }  // [none]
        bed              { type flat; }  // [flat] shallow water: plane,
                                         // raster, triSurface (sphBed)
        friction         { type none; }  // [none] shallow water: manning,
                                         // chezy (sphFriction)
        periodic         { y 1; }        // direction: length or (min max)
    \endverbatim

SourceFiles
    sphModel.C
    sphModelStep.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphModel_H
#define vhSPH_sphModel_H

#include "sphKernel.H"
#include "wallCorrection.H"
#include "sphInteractions.H"
#include "equationOfState.H"
#include "sphDissipation.H"
#include "sphBed.H"
#include "bedSampling.H"
#include "sphFriction.H"
#include "sphWalls.H"
#include "listReuse.H"
#include "contactBarrier.H"
#include "neighbourSearch.H"
#include "sphPartition.H"
#include "sphHalo.H"
#include "boundBox.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polyMesh;

/*---------------------------------------------------------------------------*\
                           Class sphModel Declaration
\*---------------------------------------------------------------------------*/

class sphModel
{
public:

    //- Totals of the cloud (summed over processors)
    struct totals
    {
        scalar mass = 0;
        vector momentum = Zero;
        vector angularMomentum = Zero;
        scalar kinetic = 0;
        scalar internal = 0;
        scalar potential = 0;
        scalar wallContact = 0;
        scalar dissipated = 0;

        //- The bed friction's work, part of dissipated (when friction
        //- is on)
        bool friction = false;
        scalar frictionWork = 0;

        scalar energy() const
        {
            return kinetic + internal + potential + wallContact;
        }
    };

    //- Wall-clock seconds spent in the parts of the steps
    struct phaseTimes
    {
        scalar search = 0;
        scalar density = 0;
        scalar forces = 0;
        scalar integration = 0;
        //- Within those: the bed (its values and gradient, its force),
        //- the bed friction, and the open boundaries (particles made,
        //- joined and removed before the step, the buffers' prescribed
        //- states in it)
        scalar bed = 0;
        scalar friction = 0;
        scalar openBoundaries = 0;
        label steps = 0;
        label iterations = 0;       //- Newton-Raphson corrections, summed
        label particleSteps = 0;
        label migrated = 0;         //- Particles moved between ranks
        label listBuilds = 0;       //- Lists built (not filtered from kept)
        label listUpdates = 0;      //- Lists built or filtered
        label listTrims = 0;        //- Kept lists cut to the particles
                                    //- left after some were removed

        void reset() { *this = phaseTimes(); }
    };

    //- What the last density solution and search did
    struct stepStatistics
    {
        densityStatistics density;
        label nRebuilds = 0;
        label minNeighbours = 0;
        label maxNeighbours = 0;
        scalar meanNeighbours = 0;
        scalar meanIterations = 0;
        sphWalls::crossing behindWall;
        label nMirrorSwaps = 0;
        label nReflected = 0;

        //- The particle put back furthest from behind a gamma wall in the
        //- last step (wallCrossing warn), and its wall
        sphWalls::crossing reflected;

        //- Parallel runs: particles moved between ranks at the last
        //- distribute(), rebalancings so far, and the largest rank's count
        //- over the mean
        label nMigrated = 0;
        label nRebalanced = 0;
        scalar imbalance = 1;

        //- A particle that left the domain in the drift (or -1): the step
        //- stopped there
        label outside = -1;
    };


private:

    // Private Data

        //- The dictionary (constant/sphProperties)
        const dictionary& dict_;

        //- Number of space dimensions
        const label dim_;

        //- Models
        autoPtr<sphKernel> kernel_;
        autoPtr<wallCorrection> wallCorrection_;
        autoPtr<sphInteractions> interactions_;
        autoPtr<equationOfState> eos_;
        autoPtr<sphDissipation> dissipation_;
        autoPtr<sphBed> bed_;
        autoPtr<sphFriction> friction_;
        sphWalls walls_;

        //- Density controls
        densityControls densityControls_;

        //- The contact barrier of gamma walls
        contactBarrier barrier_;

        //- h0 over the particle's own length (m/rho)^(1/d)
        scalar hRatio_;

        //- Relative margin of the list radius over 2h
        scalar neighbourMargin_;

        //- Relative skin of kept lists over the list radius (0: the lists
        //- are built every step)
        scalar neighbourSkin_;

        //- Gravity (constant/g) and its part in the directions of motion
        vector g_;
        vector bodyForce_;

        //- The magnitude of gravity (of the bed's potential m g b)
        scalar gBed_;

        //- grad b at the local particles, for the bed force of the step
        vectorField bedGradient_;

        //- The bed elevation b(x_I) at the particles (empty for a flat bed)
        scalarField bedElevation_;

        //- Periodic directions
        periodicBox periodic_;

        //- How the particles see the bed (at the point or over the kernel)
        bedSampling bedSampling_;

        //- With the bed over the kernel: db~/dh and dh/drho at the local
        //- particles, and the bed's part of dE/drho per unit mass,
        //- g db~/dh dh/drho, with the halo (bedSampling)
        scalarField bedDbdh_;
        scalarField hSlope_;
        scalarField bedQ_;

        //- The particles
        sphCloud cloud_;

        //- A parallel run: which rank computes which particle, the halo of
        //- particles of other ranks, and what fills the halo of per-particle
        //- lists of the pair loops
        const bool parallel_;
        sphPartition partition_;
        sphHalo halo_;
        haloFill fillHalo_;

        //- Largest rank's share over the mean before the particles are
        //- distributed again
        scalar maxImbalance_;

        //- Neighbour lists, mirror ghosts, wall contacts and the radii they
        //- used
        neighbourSearch search_;
        sphGhosts ghosts_;
        wallContacts contacts_;
        scalarField searchRadius_;

        //- Kept lists (neighbourSkin > 0): whether they still hold every
        //- pair; the ghosts' ids (of the search)
        listReuse listReuse_;
        DynamicList<label> ghostIds_;

        //- A parallel run with kept lists: the particles move to their
        //- ranks (and are stored along the Morton curve) when the lists are
        //- built, not at every step; whether a move is due, the local
        //- particles of the build, and the step of the last reorder
        bool migrationDue_;
        label keptNLocal_;
        label lastReorder_;

        //- Energy dissipated so far, and the last dissipation rate
        scalar dissipated_;
        scalar dissipationRate_;

        //- The bed friction's work so far (in dissipated_ too)
        scalar frictionWork_;

        //- The last time step (for the second-order density guess)
        scalar lastDeltaT_;

        //- Steps taken (the time index), and the interval of reordering
        //- the particles into the order of the tree (memory locality)
        label stepIndex_;
        label reorderInterval_;

        //- Put particles found behind a gamma wall back (when crossings are
        //- only warned about)
        bool reflectCrossings_;

        //- The domain (the background mesh's bounds): a step stops when a
        //- particle leaves it (or a position is not finite)
        boundBox domain_;

        //- Open boundaries (sphOpenBoundaries): the density rho_w d_b of
        //- the buffer particles of each (bufferOf); empty without them
        scalarList bufferDensity_;
        scalarList bufferBeta_;

        //- Statistics of the last step
        stepStatistics stats_;

        //- Time spent, by part
        phaseTimes times_;


    // Private Member Functions

        //- Keep only the components of motion
        inline vector inPlane(const vector& v) const
        {
            vector p(v);
            for (direction k = dim_; k < 3; ++k) p[k] = 0;
            return p;
        }

        // The parts of a step, in order (sphModelStep.C)

            //- Every reorderInterval steps, store the particles along a
            //- Morton curve (memory locality only)
            void reorderParticles();

            //- v(n+1/2) = v(n) + dt/2 a(n), x(n+1) = x(n) + dt v(n+1/2)
            //- (59)-(61)
            void kickAndDrift(const scalar dt);

            //- Particles behind mirrors (and, when crossings are only
            //- warned about, behind gamma walls) put back; periodic wrap.
            //- False when a particle left the domain (stats_.outside)
            bool applyBoundaries();

            //- The first guess of the density from its rate (57), and h
            void predictDensity(const scalar dt);

            //- The velocity of the forces, v(n+1/2) + dt/2 a(n)
            void predictVelocity(const scalar dt);

            //- Lists for the current positions and smoothing lengths (in
            //- parallel, with the halo of the other ranks' particles)
            void buildLists();

            //- The particles of the halo: those of the last build, filled
            //- again (reuse), else found for list radii factor 2h
            //- (collective)
            void makeHalo(const scalar factor, const bool reuse);

            //- The search radii 2h(1 + margin) of the particles and the
            //- halo, the periodic lengths checked against them
            void setSearchRadii(const scalar factor);

            //- Wall contacts of the local particles, for the search radii
            void findContacts();

            //- Kept lists after particles were removed (an outflow): when
            //- the particles are those of the build but some (in its
            //- order) and the largest id the same (the ghosts' ids follow
            //- it), the kept lists, ghosts and build without the particles
            //- gone; false (nothing changed) otherwise.  Serial
            bool dropRemovedParticles();

            //- Whether the kept lists can be used again: the same local
            //- particles on every rank (collective)
            bool keptLocalParticles() const;

            //- Move the particles to the ranks whose regions hold them,
            //- every one checked to be on exactly one rank (collective)
            void migrateParticles();

            //- Kept lists, ghosts and their build for the particles
            //- reordered (new particle i is old particle order[i])
            void renumberLists(const labelUList& order);

            //- The ghosts of some of the particles (new particle i is old
            //- particle particles[i]), each after its particle in that
            //- order, with their ids; the search's points: new point p is
            //- old point newToOld[p] (returned)
            labelList selectGhosts(const labelUList& particles);

            //- Whether the lists are kept over steps (neighbourSkin > 0,
            //- with a key box)
            bool keepsLists() const
            {
                return neighbourSkin_ > 0 && domain_.valid();
            }

            //- The points of the search (particles, then ghosts), their
            //- radii (a ghost its parent's) and ids
            tmp<vectorField> searchPositions() const;
            tmp<scalarField> searchRadii(const scalarField& radius) const;
            labelList searchIds() const;

            //- Solve the density (rebuilding lists while h outgrows them),
            //- then the equation of state
            void solveDensity();

            //- The buffer particles of open boundaries: the prescribed
            //- density (depth), h from it (8) and beta of their lattice, in place of the
            //- solved ones (their support is cut off upstream)
            void prescribeBufferDensities();

            //- The buffer particles move as prescribed: no acceleration, no
            //- density rate
            void holdBuffers();

            //- The boundary particles of walls (wallOf >= 0) stay where they
            //- are: no velocity, no acceleration, no density rate
            void holdWallParticles();

            //- The bed at the particles, b(x_I) and grad b, and the free
            //- surface eta_I = b_I + depth_I (shallow water); forForces:
            //- also the bed's part of dE/drho (after a density solve)
            void evaluateBed(const bool forForces = true);

            //- Accelerations and density rates from the current state; U
            //- is the velocity for the dissipation and the density rate
            void computeAccelerations(const vectorField& U);

            //- v(n+1) = v(n+1/2) + dt/2 a(n+1)
            void kick(const scalar dt);

            //- The bed friction's exact decay of the velocities over tau;
            //- the kinetic energy it removed on this rank
            scalar applyFriction(const scalar tau);

            //- Neighbour statistics
            void collectStatistics();


public:

    //- Runtime type information
    ClassName("sphModel");


    // Constructors

        //- From the dictionary, gravity, the walls dictionary (may be
        //- empty), the bounds of the domain (origin of periodic directions)
        //- and the mesh (for mesh-patch walls; may be null)
        sphModel
        (
            const dictionary& dict,
            const vector& g,
            const dictionary& wallsDict,
            const boundBox& bounds,
            const polyMesh* meshPtr = nullptr
        );


    // Member Functions

        // Access

            label dim() const { return dim_; }
            const dictionary& dict() const { return dict_; }
            const sphKernel& kernel() const { return *kernel_; }
            const wallCorrection& correction() const { return *wallCorrection_; }
            const sphInteractions& interactions() const { return *interactions_; }
            const equationOfState& eos() const { return *eos_; }
            const sphDissipation& dissipation() const { return *dissipation_; }
            const sphBed& bed() const { return *bed_; }
            const bedSampling& bedSampler() const { return bedSampling_; }

            //- Each particle's own length of the bed seen through the
            //- kernel set again to its h at the next evaluation (the
            //- relaxation: its rest state is where l = h, bedSampling)
            void resetBedLengths();

            //- The bed as the particles of a cloud see it (at the point or
            //- over their kernels), at its first n particles
            void bedAtParticles
            (
                const sphCloud& cloud,
                const label n,
                UList<scalar>& b
            ) const;
            const sphFriction& friction() const { return *friction_; }
            const sphWalls& walls() const { return walls_; }
            const contactBarrier& barrier() const { return barrier_; }
            const periodicBox& periodic() const { return periodic_; }
            const neighbourSearch& search() const { return search_; }
            const wallContacts& contacts() const { return contacts_; }
            const sphGhosts& ghosts() const { return ghosts_; }
            bool variableH() const { return densityControls_.variableH; }
            scalar hRatio() const { return hRatio_; }
            //- The relative skin of the lists kept over steps; 0 where they
            //- are built every step
            scalar keptListSkin() const
            {
                return keepsLists() ? neighbourSkin_ : 0;
            }
            const vector& bodyForce() const { return bodyForce_; }
            const stepStatistics& statistics() const { return stats_; }
            phaseTimes& times() { return times_; }
            scalar dissipated() const { return dissipated_; }
            scalar dissipationRate() const { return dissipationRate_; }
            void setDissipated(const scalar e, const scalar rate)
            {
                dissipated_ = e;
                dissipationRate_ = rate;
            }
            scalar frictionWork() const { return frictionWork_; }
            void setFrictionWork(const scalar w) { frictionWork_ = w; }
            void setLastDeltaT(const scalar dt) { lastDeltaT_ = dt; }
            void setStepIndex(const label i) { stepIndex_ = i; }
            void setReflectCrossings(const bool b) { reflectCrossings_ = b; }
            //- Open boundaries: the buffer density and beta of each (by
            //- bufferOf)
            void setBufferStates(const scalarList& rho, const scalarList& beta)
            {
                bufferDensity_ = rho;
                bufferBeta_ = beta;
            }
            bool hasOpenBoundaries() const { return bufferDensity_.size() > 0; }
            //- The domain: a particle outside it stops the step; the box
            //- of the search's Morton keys
            void setDomain(const boundBox& bb);
            const boundBox& domain() const { return domain_; }
            const sphPartition& partition() const { return partition_; }
            sphPartition& partition() { return partition_; }
            sphHalo& halo() { return halo_; }

            sphCloud& cloud() { return cloud_; }
            const sphCloud& cloud() const { return cloud_; }


        // Evolution

            //- Start from positions, velocities, masses and densities (the
            //- initial guess): set h and its constant, solve the density,
            //- pressures and accelerations
            void initialise();

            //- Continue from a complete written state (positions,
            //- velocities, accelerations, densities, density rates and, for
            //- constant h, smoothing lengths): nothing is re-solved, so a
            //- restart continues the run exactly
            void restart();

            //- A parallel run: give every rank about as many particles (when
            //- the largest share is over maxImbalance times the mean, or when
            //- asked), and move the particles to the ranks that compute
            //- them (with kept lists, that waits for their next build unless
            //- the particles were balanced); nothing in serial (collective)
            void distribute(const bool rebalance);

            //- Advance by dt (kick-drift-kick, see above).  False on every
            //- rank, with the step unfinished, when a particle left the
            //- domain in the drift (statistics().outside on its rank)
            bool step(const scalar dt);

            //- Stable step (62): maxCo min_I h_I/(c_I + |v_I|), the contact
            //- barrier's limit, and the dissipation's explicit limit
            scalar stableDeltaT(const scalar maxCo) const;

            //- The step (62) of the cloud at rest at the reference density:
            //- maxCo h_min/c(rho_ref), the scale a collapsing step is
            //- measured against
            scalar referenceDeltaT(const scalar maxCo) const;


        // Totals and diagnostics

            //- Totals of mass, momentum, angular momentum (about the origin)
            //- and energies at the step; the potential energy holds the
            //- body force's and the bed's, sum m_I g b(x_I)
            totals computeTotals() const;

            //- Total internal energy sum m pi(rho) of the current state,
            //- with the contact barrier's energy
            scalar internalEnergy() const;

            //- Bytes per particle held by the cloud, lists and contacts
            scalar bytesPerParticle() const;

            //- The log line of the last step: iterations, neighbours, and
            //- what the boundaries did
            void info(Ostream& os) const;

            //- The totals, with the change of energy + dissipated energy
            //- (with the friction work) relative to E0 (when E0 is not
            //- zero)
            static void writeTotals
            (
                Ostream& os,
                const totals& t,
                const scalar E0
            );

            //- Where the time of the steps since the last reset went, with
            //- the seconds of output over them
            void writeTimes(Ostream& os, const scalar output) const;

            //- A parallel run: every rank's particles, halo and seconds per
            //- step since the last reset, the largest share over the mean,
            //- particles migrated and halo data sent (collective)
            void writeProcessors(Ostream& os);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
