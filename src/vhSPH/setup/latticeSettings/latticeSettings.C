/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "latticeSettings.H"
#include "sphDictionaryChecks.H"
#include "sphWalls.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::latticeSettings::latticeSettings
(
    const dictionary& setDict,
    const label dim
)
:
    dim_(dim),
    name_
    (
        sphDict::getChoiceOrDefault
        (
            setDict, "lattice", "square", {"square", "hexagonal", "polar"}
        )
    ),
    type_
    (
        name_ == "square" ? particleLattice::type::square
      : name_ == "hexagonal" ? particleLattice::type::hexagonal
      : particleLattice::type::polar
    ),
    dx_(sphDict::getPositive(setDict, "dx")),
    origin_(setDict.getOrDefault<point>("origin", Zero)),
    latticeSum_
    (
        sphDict::getChoiceOrDefault
        (
            setDict, "massFrom", "latticeSum", {"latticeSum", "spacing"}
        ) == "latticeSum"
    ),
    equalMass_(false),
    clearance_
    (
        sphDict::getInRangeOrDefault(setDict, "wallClearance", 0.5, 0, 10)
    ),
    massIterations_
    (
        sphDict::getLabelInRangeOrDefault
        (
            setDict, "massIterations", 0, 0, 1000
        )
    )
{
    if (clearance_ < sphWalls::minClearance())
    {
        // the solver stops for a particle closer than this to a wall
        WarningInFunction
            << "wallClearance " << clearance_ << " in " << setDict.name()
            << " is below " << sphWalls::minClearance() << ": sites closer"
            << " than " << sphWalls::minClearance() << " dx to a wall are"
            << " left empty all the same" << endl;
        clearance_ = sphWalls::minClearance();
    }
    equalMass_ =
        Switch
        (
            sphDict::getChoiceOrDefault
            (
                setDict, "equalMass", "false",
                {"true", "false", "yes", "no", "on", "off"}
            )
        );

    if (type_ != particleLattice::type::square && dim_ != 2)
    {
        sphDict::badValue
        (
            setDict, "lattice",
            "square in a " + Foam::name(dim_) + "-D case (hexagonal and polar"
            " are 2-D)",
            name_
        );
    }
    if (equalMass_ && polar())
    {
        sphDict::badValue
        (
            setDict, "lattice",
            "square or hexagonal with equalMass (the polar lattice's ring"
            " cells differ in area)",
            name_
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::particleLattice Foam::latticeSettings::lattice() const
{
    return lattice(dx_);
}


Foam::particleLattice Foam::latticeSettings::lattice
(
    const scalar spacing
) const
{
    return particleLattice(dim_, type_, spacing, origin_);
}


Foam::particleLattice Foam::latticeSettings::sumLattice() const
{
    return particleLattice
    (
        dim_, polar() ? particleLattice::type::square : type_, dx_, origin_
    );
}


// ************************************************************************* //
