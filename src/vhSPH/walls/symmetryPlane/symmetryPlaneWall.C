/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "symmetryPlaneWall.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(symmetryPlaneWall, 0);
    addToRunTimeSelectionTable(sphWall, symmetryPlaneWall, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::symmetryPlaneWall::symmetryPlaneWall
(
    const word& name,
    const dictionary& dict,
    const label dim,
    const polyMesh* meshPtr
)
:
    sphWall(name, dim),
    origin_(dict.get<point>("point")),
    normal_(sphDict::getDirection(dict, "normal"))
{
    sphDict::checkKeywords(dict, {"type", "point", "normal"});
    const vector projected(project(normal_));
    if (mag(projected - normal_) > 1e-9)
    {
        sphDict::badValue
        (
            dict, "normal",
            "a direction within the " + Foam::name(dim)
          + " direction(s) of motion (a symmetry plane may not be oblique"
            " to the plane of motion)",
            "(" + Foam::name(normal_.x()) + " " + Foam::name(normal_.y())
          + " " + Foam::name(normal_.z()) + ")"
        );
    }
}


// ************************************************************************* //
