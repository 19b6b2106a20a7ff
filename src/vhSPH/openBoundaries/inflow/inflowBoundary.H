/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::openBoundaries::inflow

Description
    Water coming in across a segment (a point in 1-D) with a prescribed
    depth d_b(t) and normal velocity u_b(t), both OpenFOAM Function1s
    (constant, table, tableFile, csvFile, sine, ...).

    Upstream of the segment lies a buffer of layers of particles of mass m
    (particleMass, by default the largest mass of the start's cloud), each
    layer made at one time t with the spacing of the depth then:
        along the segment  N = max(1, round(L/sqrt(m/(rho_w d_b)))),
                           spacing ds = L/N (2-D)
        across it          dn = S m/(rho_w d_b ds)  (S m/(rho_w d_b) in 1-D)
    with S = sum_k W(x_k, h) ds dn the kernel sum of the layer's lattice
    (about 1), so that the SPH density of a lattice of them is rho_w d_b
    (63), as for the masses of sphSetParticles' massFrom latticeSum.  Buffer
    particles move with u_b n (no acceleration); their density is
    rho_w d_b(t), h follows from it (8) and beta = 1 (a uniform lattice):
    they give the fluid near the segment its full support, and the
    pressure there, without being solved; their beta (24) is that of the
    lattice, d rho/(-sum_k m r_k dW/dr), as the fluid's next to them.  A buffer particle that has
    crossed the segment joins the fluid (its mass counted in); when the
    newest layer is more than (layers - 1.5) spacings from the segment, a
    new one is made a spacing behind it, so the buffer reaches at least
    (layers - 0.5) spacings upstream, which must be the kernel's reach
    2 hRatio dn at least.  Ids continue from the largest id; every rank
    counts them alike (the layers are made at the same steps everywhere),
    and the rank whose region holds a new particle keeps it.

    \verbatim
    inlet
    {
        type            inflow;
        start           (0 -0.05 0);    // 2-D; 1-D: point (0 0 0);
        end             (0  0.05 0);
        flowDirection   (1 0 0);        // into the domain
        depth           constant 0.1;   // Function1 of time [m]
        velocity        table ((0 0) (1 2) (100 2));  // normal speed [m/s]
        particleMass    0.5;            // [the cloud's largest mass]
        layers          4;              // [4]
    }
    \endverbatim

SourceFiles
    inflowBoundary.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_inflowBoundary_H
#define vhSPH_inflowBoundary_H

#include "sphOpenBoundary.H"
#include "Function1.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace openBoundaries
{

/*---------------------------------------------------------------------------*\
                           Class inflow Declaration
\*---------------------------------------------------------------------------*/

class inflow
:
    public sphOpenBoundary
{
protected:

    // Protected Data

        //- Depth and normal velocity in time
        autoPtr<Function1<scalar>> depth_;
        autoPtr<Function1<scalar>> velocity_;

        //- Mass of a buffer particle (0 until known)
        scalar mass_;

        //- Number of layers of the buffer
        const label layers_;

        //- Distance of the newest layer past the segment (negative: it is
        //- upstream)
        scalar newestLayer_;


    // Protected Member Functions

        //- The time series of an entry (a Function1: constant, table,
        //- tableFile, csvFile, sine, ...); a mistake in it that OpenFOAM's
        //- reader finds (a file that is not there, a column it does not
        //- have, a value that is not a number) fatal with the entry, the
        //- boundary and the file named
        autoPtr<Function1<scalar>> readSeries(const word& entry) const;

        //- The depth of the buffer at time t (the prescribed d_b(t))
        virtual scalar bufferDepth(const scalar t) const
        {
            return depth_->value(t);
        }

        //- Make the buffer's first layers at time t (particleMass taken
        //- from the cloud when not given; the layers checked against the
        //- kernel's reach)
        void beginBuffer(sphModel& model, const scalar t, label& nextId);

        //- New layers a spacing behind the newest while that one is less
        //- than layers - 1.5 spacings from the segment (every rank alike)
        void addLayers(sphModel& model, const scalar t, label& nextId, label& nMade);

        //- Give the buffer's particles the normal speed u for the step
        void moveBuffer(sphModel& model, const scalar u, const scalar dt);

        //- The spacings (along, across) and number of particles of a layer
        //- made at time t, and beta (24) of its lattice
        void spacings
        (
            const sphModel& model,
            const scalar t,
            scalar& ds,
            scalar& dn,
            label& nAlong,
            scalar& beta
        ) const;

        //- Make a layer at distance xi past the segment at time t; returns
        //- its spacing across
        scalar makeLayer
        (
            sphModel& model,
            const scalar t,
            const scalar xi,
            label& nextId,
            label& nMade
        ) const;

        //- FatalIOError when a table of entry key ends before endTime (or
        //- starts after startTime)
        void checkCovers
        (
            const Function1<scalar>& f,
            const word& key,
            const scalar startTime,
            const scalar endTime
        ) const;


public:

    //- Runtime type information
    TypeName("inflow");


    // Constructors

        inflow
        (
            const word& name,
            const dictionary& dict,
            const label index,
            const label dim
        );

        //- With or without the velocity entry (a derived type that sets
        //- the buffer's velocity itself reads none)
        inflow
        (
            const word& name,
            const dictionary& dict,
            const label index,
            const label dim,
            const bool readVelocity
        );


    //- Destructor
    virtual ~inflow() = default;


    // Member Functions

        virtual wordList keywords() const;

        virtual void check
        (
            const boundBox& mesh,
            const scalar startTime,
            const scalar endTime
        ) const;

        virtual void bufferState
        (
            const sphModel& model,
            const scalar t,
            scalar& rho,
            scalar& beta
        ) const;

        virtual void begin(sphModel& model, const scalar t, label& nextId);

        virtual flows apply
        (
            sphModel& model,
            const scalar t,
            const scalar dt,
            label& nextId
        );

        virtual dictionary state() const;

        virtual void restart(const dictionary& state);

        virtual string description() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace openBoundaries
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
