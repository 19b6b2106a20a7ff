/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::openBoundaries::outflow

Description
    Free outflow: a fluid particle that has crossed the segment (a point
    in 1-D) in flowDirection, beside it, is removed at the start of the
    next step (its mass counted out), on whichever rank holds it.  Nothing
    is imposed on the water before it leaves: the particles next to the
    segment lose the support of those gone and speed out, as over a free
    overfall.  The mesh must reach past the segment by what a particle
    moves in a step.

    \verbatim
    outlet
    {
        type            outflow;
        start           (10 -0.05 0);   // 2-D; 1-D: point (10 0 0);
        end             (10  0.05 0);
        flowDirection   (1 0 0);        // out of the domain
    }
    \endverbatim

SourceFiles
    outflowBoundary.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_outflowBoundary_H
#define vhSPH_outflowBoundary_H

#include "sphOpenBoundary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace openBoundaries
{

/*---------------------------------------------------------------------------*\
                           Class outflow Declaration
\*---------------------------------------------------------------------------*/

class outflow
:
    public sphOpenBoundary
{
public:

    //- Runtime type information
    TypeName("outflow");


    // Constructors

        outflow
        (
            const word& name,
            const dictionary& dict,
            const label index,
            const label dim
        );


    //- Destructor
    virtual ~outflow() = default;


    // Member Functions

        virtual flows apply
        (
            sphModel& model,
            const scalar t,
            const scalar dt,
            label& nextId
        );

        virtual string description() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace openBoundaries
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
