/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphMeshFields

Description
    Eulerian fields on the background mesh at each write time, so that
    foamToVTK, ParaView and OpenFOAM's own probes, sets and surfaces work on
    the SPH solution.  The value in cell c is the particle field at its
    centre, by sphPointInterpolation (Shepard-normalised, images and mirror
    ghosts included, 0 where no particle reaches and behind walls).
    Boundary values are those of the cells next to them.

    In constant/sphProperties:
    \verbatim
        meshFields  (depth U volumeFraction);  // [()] also eta (b + depth),
                                               // rho, p, smoothingLength
    \endverbatim

    The fields are written into the temporary directory of the write, with
    the cloud, and so appear in the time directory only when it is complete.

SourceFiles
    sphMeshFields.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphMeshFields_H
#define vhSPH_sphMeshFields_H

#include "fvMesh.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class sphModel;
class sphCloudIO;

/*---------------------------------------------------------------------------*\
                        Class sphMeshFields Declaration
\*---------------------------------------------------------------------------*/

class sphMeshFields
{
    // Private Data

        const fvMesh& mesh_;

        //- The fields to write
        wordList fields_;


public:

    // Constructors

        //- From the meshFields entry of dict (constant/sphProperties)
        sphMeshFields
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const bool shallowWater
        );


    // Member Functions

        bool active() const
        {
            return !fields_.empty();
        }

        const wordList& fields() const
        {
            return fields_;
        }

        //- Interpolate at the cell centres and write into io's current write
        void write(const sphModel& model, sphCloudIO& io) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
