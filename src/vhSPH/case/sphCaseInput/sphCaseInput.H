/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphCaseInput

Description
    The inputs of an SPH case that the solver and sphSetParticles share:
    constant/sphProperties (the model), constant/sphWalls (the walls; none
    when absent) and constant/g (gravity; zero when absent), with
    nDimensions checked against the mesh's solved directions.  newModel()
    makes the mesh-free model from them.

SourceFiles
    sphCaseInput.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphCaseInput_H
#define vhSPH_sphCaseInput_H

#include "sphModel.H"
#include "fvMesh.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class sphCaseInput Declaration
\*---------------------------------------------------------------------------*/

class sphCaseInput
{
    // Private Data

        const fvMesh& mesh_;

        //- constant/sphProperties
        IOdictionary properties_;

        //- constant/sphWalls (empty when absent)
        IOdictionary wallsDict_;

        //- Gravity (constant/g)
        vector g_;

        //- The cloud's name (cloudName, default sphCloud)
        word cloudName_;


public:

    // Constructors

        //- Read the files of the mesh's case
        explicit sphCaseInput(const fvMesh& mesh);


    // Member Functions

        const IOdictionary& properties() const
        {
            return properties_;
        }

        const vector& g() const
        {
            return g_;
        }

        const word& cloudName() const
        {
            return cloudName_;
        }

        //- The model of sphProperties, with the walls and gravity
        autoPtr<sphModel> newModel() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
