/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphCloud.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    template<class Type>
    void reorderField(Foam::Field<Type>& fld, const Foam::labelUList& order)
    {
        Foam::Field<Type> old(std::move(fld));
        fld.setSize(order.size());
        forAll(order, i)
        {
            fld[i] = old[order[i]];
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphCloud::setSize(const label n)
{
    position.setSize(n, Zero);
    velocity.setSize(n, Zero);
    acceleration.setSize(n, Zero);
    mass.setSize(n, Zero);
    density.setSize(n, Zero);
    smoothingLength.setSize(n, Zero);
    hConstant.setSize(n, Zero);
    densityRate.setSize(n, Zero);
    densityRateOld.setSize(n, Zero);
    pressure.setSize(n, Zero);
    soundSpeed.setSize(n, Zero);
    internalEnergy.setSize(n, Zero);
    beta.setSize(n, Zero);
    wallGamma.setSize(n, 1.0);
    nNeighbours.setSize(n, Zero);
    densityIterations.setSize(n, Zero);
    id.setSize(n, -1);
    origProcId.setSize(n, Zero);
}


void Foam::sphCloud::reorder(const labelUList& order)
{
    reorderField(position, order);
    reorderField(velocity, order);
    reorderField(acceleration, order);
    reorderField(mass, order);
    reorderField(density, order);
    reorderField(smoothingLength, order);
    reorderField(hConstant, order);
    reorderField(densityRate, order);
    reorderField(densityRateOld, order);
    reorderField(pressure, order);
    reorderField(soundSpeed, order);
    reorderField(internalEnergy, order);
    reorderField(beta, order);
    reorderField(wallGamma, order);
    reorderField(nNeighbours, order);
    reorderField(densityIterations, order);
    reorderField(id, order);
    reorderField(origProcId, order);
}


// ************************************************************************* //
