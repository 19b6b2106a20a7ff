/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::meshPatchesWall

Description
    Walls from the patches of the background mesh: each plane of a selected
    patch's faces becomes a plane wall, with the normal into the domain (a
    box's one wall patch, four plane walls).  A patch of several planes is
    refused where the domain is not convex (a whole plane would cut the
    mesh) or where two of its planes meet at less than 60 degrees (the
    facets of a curved patch, whose corrections would overlap).
    \verbatim
        sides
        {
            type     meshPatches;
            patches  (leftWall "tank.*");   // default: every patch of type wall
        }
    \endverbatim

SourceFiles
    meshPatchesWall.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_meshPatchesWall_H
#define vhSPH_meshPatchesWall_H

#include "planeWall.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class meshPatchesWall Declaration
\*---------------------------------------------------------------------------*/

class meshPatchesWall
:
    public sphWall
{
    // Private Data

        //- One plane per patch
        PtrList<planeWall> planes_;


public:

    //- Runtime type information
    TypeName("meshPatches");


    // Constructors

        meshPatchesWall
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const polyMesh* meshPtr
        );


    //- Destructor
    virtual ~meshPatchesWall() = default;


    // Member Functions

        const PtrList<planeWall>& planes() const
        {
            return planes_;
        }

        virtual void contacts
        (
            const vectorField& x,
            const scalarField& reach,
            DynamicList<contact>& result
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
