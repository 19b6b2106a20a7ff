/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    The registry of particle fields: every field of a particle, declared
    once, one line each.  sphCloud makes its members from this list, and
    every job that goes over the fields of a particle reads it: sizing,
    reordering in memory, reading a cloud, writing a time directory, and
    (through the carried flag) moving particles between ranks and creating
    or removing them.  Adding a particle field is one line here.

    Columns: the value type, the member of sphCloud, the file name in
    <time>/lagrangian/<cloud>/ (and its name in messages), what is done
    with it (the flags of sphCloud::fieldFlag), and its initial value.
      written   in every time directory the solver writes
      initial   part of an initial cloud (sphSetParticles writes it; read
                when present)
      required  every cloud must have it (rho may be given as depth)
      restart   part of the written state an exact restart needs (read
                when present; a restart needs all of them)
      carried   moves with its particle: reordering, transfer to another
                rank, removal; the others are solved again each step
      geometry  written as the cloud's positions file, with the cells
      haloSearch  sent to the ranks whose particles are within reach, before
                the density solve (the search and the density sums)
      haloForces  sent to them after it (the forces; p and c follow from rho)
      openBoundary  written only when the case has open boundaries
      wallParticle  written only when the cloud has wall particles
      bedKernel written only when some particle has a non-zero one (the bed
                seen through the kernel, bedSampling)

    Per particle I (equation numbers of the paper):
      - position x, velocity v (at the step, v^n), acceleration a^n, and
        during a step the velocity at the half step v^(n+1/2) (59)
      - mass m, density rho (for shallow water rho_w times the depth, 63)
      - smoothing length h (its constant rho h^d = hRatio^d m, 8, is
        sphCloud::hConstant, from the mass)
      - densityRate (25) and that of the step before (the guess 57)
      - pressure p and sound speed c (the internal energy per unit mass
        pi, 33, is the equation of state's of rho where a total needs it)
      - beta (24), wall correction Gamma (5)
      (the bed elevation b(x_I) is the model's, where the bed is not flat;
      the free surface eta = b + depth is made when written, sphCaseWriter)
      - nNeighbours (within 2h), densityIterations, origId, origProcId
      - bufferOf: the open boundary whose buffer holds the particle (its
        depth and velocity prescribed), -1 for the fluid (sphOpenBoundaries)
      - wallOf: the wall ('boundary particles;') whose fixed boundary
        particles hold the particle, -1 for the fluid (wallParticles)
      - bedLength: the particle's fixed length l_I of the bed seen through
        the kernel, b_I = (b~(x_I, h_I) + b~(x_I, l_I))/2 (bedSampling); 0
        until the bed is first evaluated there, which sets it to h_I

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphCloudFields_H
#define vhSPH_sphCloudFields_H

//    type    member             file name           flags                                  initial
#define VHSPH_CLOUD_FIELDS(FIELD)                                                                  \
FIELD(vector, position,          "positions",        geometry|written|initial|required|carried|haloSearch, Zero) \
FIELD(vector, velocity,          "U",                written|initial|carried|haloSearch,    Zero)  \
FIELD(vector, acceleration,      "acceleration",     written|restart|carried,               Zero)  \
FIELD(vector, halfStepVelocity,  "halfStepVelocity", carried,                               Zero)  \
FIELD(scalar, mass,              "mass",             written|initial|required|carried|haloSearch, Zero)  \
FIELD(scalar, density,           "rho",              written|initial|required|carried|haloForces, Zero)  \
FIELD(scalar, smoothingLength,   "smoothingLength",  written|restart|carried|haloSearch|haloForces, Zero)  \
FIELD(scalar, densityRate,       "densityRate",      written|restart|carried,               Zero)  \
FIELD(scalar, densityRateOld,    "densityRateOld",   written|restart|carried,               Zero)  \
FIELD(scalar, pressure,          "p",                written,                               Zero)  \
FIELD(scalar, soundSpeed,        "soundSpeed",       0,                                     Zero)  \
FIELD(scalar, beta,              "beta",             haloForces,                            Zero)  \
FIELD(scalar, wallGamma,         "wallCorrection",   written,                               1.0)   \
FIELD(label,  nNeighbours,       "nNeighbours",      written,                               Zero)  \
FIELD(label,  densityIterations, "densityIterations", written,                              Zero)  \
FIELD(label,  id,                "origId",           written|initial|carried|haloSearch,    -1)    \
FIELD(label,  origProcId,        "origProcId",       written|initial|carried,                 Zero)  \
FIELD(label,  bufferOf,          "bufferOf",         written|initial|carried|openBoundary,  -1)    \
FIELD(label,  wallOf,            "wallOf",           written|initial|carried|haloSearch|wallParticle, -1) \
FIELD(scalar, bedLength,         "bedSamplingLength", written|initial|carried|bedKernel,   Zero)

#endif

// ************************************************************************* //
