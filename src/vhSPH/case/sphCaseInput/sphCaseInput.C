/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphCaseInput.H"
#include "sphDictionaryChecks.H"
#include "uniformDimensionedFields.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::IOobject constantIO
(
    const Foam::fvMesh& mesh,
    const Foam::word& name,
    const Foam::IOobject::readOption r
)
{
    return Foam::IOobject
    (
        name,
        mesh.time().constant(),
        mesh,
        r,
        Foam::IOobject::NO_WRITE
    );
}


//- constant/g, zero if absent
Foam::vector readGravity(const Foam::fvMesh& mesh)
{
    using namespace Foam;
    IOobject io(constantIO(mesh, "g", IOobject::MUST_READ));
    // (a global object: in parallel it is the case's, not the processor's)
    if (!io.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        return Zero;
    }
    return uniformDimensionedVectorField(io).value();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphCaseInput::sphCaseInput(const fvMesh& mesh)
:
    mesh_(mesh),
    properties_(constantIO(mesh, "sphProperties", IOobject::MUST_READ_IF_MODIFIED)),
    wallsDict_(constantIO(mesh, "sphWalls", IOobject::READ_IF_PRESENT)),
    g_(readGravity(mesh)),
    cloudName_(properties_.getOrDefault<word>("cloudName", "sphCloud"))
{
    // Dimensions against the mesh
    const label dim = sphDict::getLabelInRange(properties_, "nDimensions", 1, 3);
    if (dim != mesh.nSolutionD())
    {
        FatalIOErrorInFunction(properties_)
            << "nDimensions " << dim << " in " << properties_.name()
            << " does not match the mesh, which solves in "
            << mesh.nSolutionD() << " direction(s) (its empty patches)" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sphModel> Foam::sphCaseInput::newModel() const
{
    return autoPtr<sphModel>
    (
        new sphModel(properties_, g_, wallsDict_, mesh_.bounds(), &mesh_)
    );
}


// ************************************************************************* //
