/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphCaseWriter

Description
    Writes the time directory of the current time whole, in one atomic step
    (sphCloudIO): the cloud (every written field of the registry, with the
    cells of the particles), uniform/time as Time writes it, the state of
    the run for an exact restart (sphRunState), and the fields on the
    background mesh (sphMeshFields); then removes the oldest time
    directories this run wrote beyond purgeWrite.

SourceFiles
    sphCaseWriter.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphCaseWriter_H
#define vhSPH_sphCaseWriter_H

#include "sphCloudIO.H"
#include "sphMeshFields.H"
#include "sphRunState.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class sphModel;

/*---------------------------------------------------------------------------*\
                        Class sphCaseWriter Declaration
\*---------------------------------------------------------------------------*/

class sphCaseWriter
{
    // Private Data

        const Time& runTime_;

        //- The cloud's files
        sphCloudIO& io_;

        //- Fields on the background mesh
        const sphMeshFields& meshFields_;

        //- Time directories written by this run (for purgeWrite)
        DynamicList<word> written_;


public:

    // Constructors

        sphCaseWriter
        (
            const Time& runTime,
            sphCloudIO& io,
            const sphMeshFields& meshFields
        );


    // Member Functions

        //- Write the current time: the particles of the cloud (the model's,
        //- or in parallel those in this processor's part of the mesh), with
        //- the cell of each, the state of the run and the model's fields on
        //- the mesh
        void write
        (
            const sphModel& model,
            const sphCloud& cloud,
            const labelUList& cells,
            const sphRunState& state
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
