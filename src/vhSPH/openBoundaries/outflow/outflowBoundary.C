/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "outflowBoundary.H"
#include "sphModel.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace openBoundaries
{
    defineTypeNameAndDebug(outflow, 0);
    addToRunTimeSelectionTable(sphOpenBoundary, outflow, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::openBoundaries::outflow::outflow
(
    const word& name,
    const dictionary& dict,
    const label index,
    const label dim
)
:
    sphOpenBoundary(name, dict, index, dim)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::sphOpenBoundary::flows Foam::openBoundaries::outflow::apply
(
    sphModel& model,
    const scalar t,
    const scalar dt,
    label& nextId
)
{
    flows f;
    sphCloud& cloud = model.cloud();
    cloud.clearHalo();
    const label n = cloud.nLocal();
    DynamicList<label> keep(n);
    for (label i = 0; i < n; ++i)
    {
        const point& x = cloud.position[i];
        if (cloud.bufferOf[i] < 0 && across(x) > 0 && beside(x))
        {
            f.massOut += cloud.mass[i];
            ++f.removed;
        }
        else
        {
            keep.append(i);
        }
    }
    if (f.removed)
    {
        cloud.subset(keep);
    }
    return f;
}


Foam::string Foam::openBoundaries::outflow::description() const
{
    return "outflow (free)";
}


// ************************************************************************* //
