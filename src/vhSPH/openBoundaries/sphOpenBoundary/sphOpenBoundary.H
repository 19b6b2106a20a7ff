/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphOpenBoundary

Description
    An open boundary of the cloud, where water comes in or goes out: a line
    segment (start, end) in 2-D, a point in 1-D, and the direction in which
    the water crosses it (flowDirection, made normal to the segment).  The
    types (run-time selected, entry type of its dictionary in the
    openBoundaries dictionary of constant/sphProperties):
      inflow   a buffer of particles upstream with a prescribed depth and
               velocity (Function1s of time) that join the fluid as they
               cross the segment; new layers made upstream
      outflow  particles that cross the segment are removed
    Each does its work once per step, at the start of the step, outside
    the particle loops of the model (one virtual call per boundary and
    step).

SourceFiles
    sphOpenBoundary.C
    sphOpenBoundaryNew.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphOpenBoundary_H
#define vhSPH_sphOpenBoundary_H

#include "dictionary.H"
#include "boundBox.H"
#include "wordList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class sphModel;

/*---------------------------------------------------------------------------*\
                        Class sphOpenBoundary Declaration
\*---------------------------------------------------------------------------*/

class sphOpenBoundary
{
public:

    //- What a boundary did in a step on this rank
    struct flows
    {
        scalar massIn = 0;
        scalar massOut = 0;
        label created = 0;
        label removed = 0;
    };


protected:

    // Protected Data

        //- Its name (the keyword of its dictionary) and dictionary
        const word name_;
        const dictionary dict_;

        //- Its index: the value of bufferOf of its buffer's particles
        const label index_;

        //- Number of space dimensions
        const label dim_;

        //- The segment (start = end in 1-D), its unit tangent and length
        point start_;
        point end_;
        vector tangent_;
        scalar length_;

        //- Unit normal to the segment, the direction the water crosses in
        vector normal_;


    // Protected Member Functions

        //- Distance of x past the segment, along the normal
        scalar across(const point& x) const
        {
            return (x - start_) & normal_;
        }

        //- Whether x is beside the segment (always in 1-D)
        bool beside(const point& x) const
        {
            if (dim_ == 1)
            {
                return true;
            }
            const scalar s = (x - start_) & tangent_;
            return s >= 0 && s <= length_;
        }


public:

    //- Runtime type information
    TypeName("sphOpenBoundary");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sphOpenBoundary,
            dictionary,
            (
                const word& name,
                const dictionary& dict,
                const label index,
                const label dim
            ),
            (name, dict, index, dim)
        );


    // Constructors

        sphOpenBoundary
        (
            const word& name,
            const dictionary& dict,
            const label index,
            const label dim
        );


    // Selectors

        static autoPtr<sphOpenBoundary> New
        (
            const word& name,
            const dictionary& dict,
            const label index,
            const label dim
        );


    //- Destructor
    virtual ~sphOpenBoundary() = default;


    // Member Functions

        const word& name() const { return name_; }
        const dictionary& dict() const { return dict_; }

        //- The entries of the boundary's dictionary (misspelt ones fatal)
        virtual wordList keywords() const;

        //- FatalIOError, naming the file and entry, when the segment is not
        //- in the mesh (bounds, in the directions of motion) or its inputs
        //- do not cover the run from startTime to endTime
        virtual void check
        (
            const boundBox& mesh,
            const scalar startTime,
            const scalar endTime
        ) const;

        //- The density and beta (24) of the buffer's particles at time t
        //- (density 0: no buffer)
        virtual void bufferState
        (
            const sphModel& model,
            const scalar t,
            scalar& rho,
            scalar& beta
        ) const
        {
            rho = 0;
            beta = 1;
        }

        //- A fresh start at time t: make what the boundary starts with
        virtual void begin(sphModel& model, const scalar t, label& nextId)
        {}

        //- The start of the step from t to t + dt: particles made, joined
        //- to the fluid or removed, the buffer's motion prescribed
        virtual flows apply
        (
            sphModel& model,
            const scalar t,
            const scalar dt,
            label& nextId
        ) = 0;

        //- The boundary's state for an exact restart
        virtual dictionary state() const
        {
            return dictionary();
        }

        //- Take the written state
        virtual void restart(const dictionary& state)
        {}

        //- One line for the log
        virtual string description() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
