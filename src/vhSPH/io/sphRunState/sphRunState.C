/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphRunState.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::dictionary Foam::sphRunState::dict() const
{
    dictionary d;
    d.add("time", time);
    d.add("timeIndex", timeIndex);
    d.add("deltaT", deltaT);
    d.add("firstDeltaT", referenceDeltaT);
    d.add("dissipatedEnergy", dissipatedEnergy);
    d.add("dissipationRate", dissipationRate);
    if (friction)
    {
        d.add("frictionWork", frictionWork);
    }
    d.add("initialEnergy", initialEnergy);
    d.add("wallCrossings", wallCrossings);
    d.add("nParticles", nParticles);
    if (cutValues.size())
    {
        d.add("cutDirections", cutDirections);
        d.add("cutValues", cutValues);
    }
    if (openBoundaries.size())
    {
        d.add("openBoundaries", openBoundaries);
    }
    return d;
}


Foam::sphRunState Foam::sphRunState::read(const dictionary& d)
{
    sphRunState s;
    s.time = d.get<scalar>("time");
    s.timeIndex = d.get<label>("timeIndex");
    s.deltaT = d.get<scalar>("deltaT");
    s.referenceDeltaT = d.getOrDefault<scalar>("firstDeltaT", s.deltaT);
    s.dissipatedEnergy = d.getOrDefault<scalar>("dissipatedEnergy", 0);
    s.dissipationRate = d.getOrDefault<scalar>("dissipationRate", 0);
    s.friction = d.found("frictionWork");
    s.frictionWork = d.getOrDefault<scalar>("frictionWork", 0);
    s.initialEnergy = d.getOrDefault<scalar>("initialEnergy", 0);
    s.wallCrossings = d.getOrDefault<label>("wallCrossings", 0);
    s.nParticles = d.getOrDefault<label>("nParticles", -1);
    d.readIfPresent("cutDirections", s.cutDirections);
    d.readIfPresent("cutValues", s.cutValues);
    s.openBoundaries = d.subOrEmptyDict("openBoundaries");
    return s;
}


// ************************************************************************* //
