/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphMeshFields.H"
#include "sphModel.H"
#include "sphCloudIO.H"
#include "sphPointInterpolation.H"
#include "volFields.H"
#include "calculatedFvPatchFields.H"
#include "emptyFvPatch.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Boundary values from the cells next to them
template<class Type>
void setBoundaryFromCells
(
    Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>& fld
)
{
    auto& bf = fld.boundaryFieldRef();
    forAll(bf, patchi)
    {
        if (!Foam::isA<Foam::emptyFvPatch>(bf[patchi].patch()))
        {
            bf[patchi] == bf[patchi].patchInternalField();
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphMeshFields::sphMeshFields
(
    const fvMesh& mesh,
    const dictionary& dict,
    const bool shallowWater
)
:
    mesh_(mesh),
    fields_(dict.getOrDefault<wordList>("meshFields", wordList()))
{
    wordList allowed;
    std::string allowedNames;
    for (const word& f : sphPointInterpolation::names)
    {
        if ((f != "depth" && f != "eta") || shallowWater)
        {
            allowedNames += (allowed.empty() ? "" : " ") + f;
            allowed.append(f);
        }
    }
    forAll(fields_, i)
    {
        const word& f = fields_[i];
        if (!allowed.found(f))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown field '" << f << "' in entry 'meshFields' of "
                << dict.name()
                << (f == "depth" || f == "eta" ? " (" + f + " needs the"
                    " shallowWater equation of state)" : std::string()).c_str()
                << "; expected some of (" << allowedNames.c_str() << ")" << nl
                << exit(FatalIOError);
        }
        if (fields_.find(f) != i)
        {
            FatalIOErrorInFunction(dict)
                << "Field '" << f << "' is listed twice in entry 'meshFields'"
                << " of " << dict.name() << nl << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphMeshFields::write(const sphModel& model, sphCloudIO& io) const
{
    if (!active())
    {
        return;
    }

    const label dim = model.dim();
    const sphPointInterpolation values(model, mesh_.C().primitiveField());

    const dimensionSet dimRho(dimMass/pow(dimLength, scalar(dim)));
    const dimensionSet dimP(dimRho*sqr(dimVelocity));

    for (const word& f : fields_)
    {
        const IOobject fio
        (
            f, mesh_.time().timeName(), mesh_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
        if (f == "U")
        {
            volVectorField fld
            (
                fio, mesh_, dimensionedVector(dimVelocity, Zero),
                calculatedFvPatchField<vector>::typeName
            );
            fld.primitiveFieldRef() = values.velocity;
            setBoundaryFromCells(fld);
            io.writeObject(fld);
            continue;
        }
        dimensionSet dims(dimless);
        if (f == "depth" || f == "eta" || f == "smoothingLength")
        {
            dims.reset(dimLength);
        }
        if (f == "rho") dims.reset(dimRho);
        if (f == "p") dims.reset(dimP);
        volScalarField fld
        (
            fio, mesh_, dimensionedScalar(dims, Zero),
            calculatedFvPatchField<scalar>::typeName
        );
        fld.primitiveFieldRef() = values.scalarValues(f, model);
        setBoundaryFromCells(fld);
        io.writeObject(fld);
    }
}


// ************************************************************************* //
