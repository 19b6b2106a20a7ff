/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphOpenBoundaries

Description
    The open boundaries of a case (the dictionary openBoundaries of
    constant/sphProperties, one sub-dictionary per boundary, see
    sphOpenBoundary) and the account of the mass through them:
        fluid mass now = fluid mass at the start + mass in - mass out
    (the buffers' particles are not fluid), checked at every write to
    round-off and logged.  The counters (mass in and out, particles made
    and removed, the next id) and each boundary's state are written in
    <time>/uniform/vhSPHState, so a restart goes on exactly; every total
    is summed over the ranks.

    \verbatim
    openBoundaries
    {
        inlet  { type inflow;  point (0 0 0); flowDirection (1 0 0);
                 depth constant 0.1; velocity constant 2; }
        outlet { type outflow; point (10 0 0); flowDirection (1 0 0); }
    }
    \endverbatim

SourceFiles
    sphOpenBoundaries.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphOpenBoundaries_H
#define vhSPH_sphOpenBoundaries_H

#include "sphOpenBoundary.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class sphOpenBoundaries Declaration
\*---------------------------------------------------------------------------*/

class sphOpenBoundaries
{
public:

    //- The account of the mass (totals over the ranks)
    struct account
    {
        scalar massIn = 0;
        scalar massOut = 0;
        scalar fluidMassStart = 0;
        label created = 0;
        label removed = 0;
        label nextId = 0;
    };


private:

    // Private Data

        PtrList<sphOpenBoundary> boundaries_;

        account account_;


    // Private Member Functions

        //- The fluid mass and buffer mass and count now (totals)
        void masses
        (
            const sphModel& model,
            scalar& fluid,
            scalar& buffer,
            label& nBuffer
        ) const;

        //- Give the model its buffers' densities at time t
        void setBufferDensities(sphModel& model, const scalar t) const;


public:

    // Constructors

        //- From constant/sphProperties (none without openBoundaries), with
        //- the checks against the mesh's bounds and the run's times
        sphOpenBoundaries
        (
            const dictionary& dict,
            const sphModel& model,
            const boundBox& meshBounds,
            const scalar startTime,
            const scalar endTime
        );


    // Member Functions

        bool active() const
        {
            return boundaries_.size() > 0;
        }

        const account& totals() const
        {
            return account_;
        }

        //- A fresh start at time t: the next id after the largest, the
        //- buffers made (before the initial density solution)
        void begin(sphModel& model, const scalar t);

        //- A restart from the written state (begin() when it has none)
        void restart(sphModel& model, const scalar t, const dictionary& state);

        //- The start of the step from t to t + dt (after the particles are
        //- distributed): every boundary's work, the totals summed
        void apply(sphModel& model, const scalar t, const scalar dt);

        //- The state to write (empty without open boundaries)
        dictionary state() const;

        //- The log lines of the account, and a warning when the fluid mass
        //- differs from start + in - out by more than round-off
        void writeTotals(Ostream& os, const sphModel& model) const;

        //- The boundaries, for the log
        void writeDescription(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
