/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    Building small mesh-free models and clouds for the physics tests.

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_modelHelpers_H
#define vhSPH_modelHelpers_H

#include "testHelpers.H"
#include "sphModel.H"
#include "Random.H"
#include "labelVector.H"
#include "HashSet.H"

namespace vhSPHTest
{

using namespace Foam;

//- A model from sphProperties text and optional walls text
struct testModel
{
    dictionary dict;
    dictionary wallsDict;
    autoPtr<sphModel> model;

    testModel
    (
        const std::string& props,
        const std::string& walls = "",
        const vector& g = vector(0, 0, -9.81),
        const boundBox& bounds = boundBox(point::zero, point::one)
    )
    :
        dict(makeDict(props)),
        wallsDict(makeDict(walls))
    {
        model.reset(new sphModel(dict, g, wallsDict, bounds, nullptr));
    }

    sphModel& operator()() { return *model; }
    sphCloud& cloud() { return model->cloud(); }
};


//- Largest |FD - T| over max |T|, T = -m a, FD the central difference
//  (step delta) of energy() over the given particles and directions, each
//  also CHECKed to 1e-6 max |T|; every evaluation from the same first
//  guess of the density (so, for constant h, the same h); the model
//  solved again at the end when reinitialise
template<class EnergyFunction>
scalar forceEnergyMismatch
(
    testModel& tm,
    const labelList& probe,
    const scalar delta,
    const EnergyFunction& energy,
    const bool reinitialise
)
{
    sphModel& model = tm();
    sphCloud& cloud = tm.cloud();
    const label dim = model.dim();

    const scalarField guess(cloud.density);
    model.initialise();
    const vectorField T(-cloud.mass*cloud.acceleration);
    scalar maxT = 0;
    forAll(T, i) maxT = max(maxT, mag(T[i]));

    scalar worst = 0;
    for (const label i : probe)
    {
        for (label k = 0; k < dim; ++k)
        {
            scalar e[2];
            for (label s = 0; s < 2; ++s)
            {
                cloud.density = guess;
                const point saved = cloud.position[i];
                cloud.position[i][k] += (s == 0 ? delta : -delta);
                model.initialise();
                e[s] = energy();
                cloud.position[i] = saved;
            }
            const scalar fd = (e[0] - e[1])/(2*delta);
            worst = max(worst, mag(fd - T[i][k])/maxT);
            INFO("particle " << i << " dir " << k << " T " << T[i][k] << " FD " << fd);
            CHECK(mag(fd - T[i][k]) < 1e-6*maxT);
        }
    }
    cloud.density = guess;
    if (reinitialise)
    {
        model.initialise();
    }
    return worst;
}


//- Fill a cloud with a square lattice of nx x ny (x nz) particles of
//  spacing dx from origin + dx/2, density rho, optionally perturbed by
//  amplitude*dx at random
inline void fillLattice
(
    sphCloud& cloud,
    const label dim,
    const labelVector& n,
    const scalar dx,
    const scalar rho,
    const scalar perturbation = 0,
    const label seed = 1234,
    const point& origin = point::zero
)
{
    Random rnd(seed);
    const label nx = n.x();
    const label ny = dim > 1 ? n.y() : 1;
    const label nz = dim > 2 ? n.z() : 1;
    cloud.setSize(nx*ny*nz);
    label k = 0;
    for (label iz = 0; iz < nz; ++iz)
    for (label iy = 0; iy < ny; ++iy)
    for (label ix = 0; ix < nx; ++ix)
    {
        point p(origin.x() + (ix + 0.5)*dx, 0, 0);
        if (dim > 1) p.y() = origin.y() + (iy + 0.5)*dx;
        if (dim > 2) p.z() = origin.z() + (iz + 0.5)*dx;
        for (label c = 0; c < dim; ++c)
        {
            p[c] += perturbation*dx*(2*rnd.sample01<scalar>() - 1);
        }
        cloud.position[k] = p;
        cloud.mass[k] = rho*pow(dx, dim);
        cloud.density[k] = rho;
        cloud.id[k] = k;
        ++k;
    }
}

} // End namespace vhSPHTest

#endif

// ************************************************************************* //
