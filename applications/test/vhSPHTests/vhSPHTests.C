/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Application
    vhSPHTests

Description
    Unit tests of the vhSPH library (Catch2).  Usage: vhSPHTests [catch2
    options], e.g. vhSPHTests "[kernel]" or vhSPHTests --list-tests.
    OpenFOAM fatal errors are thrown as Foam::error so that tests can
    expect them.

\*---------------------------------------------------------------------------*/

#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "error.H"
#include "IOstreams.H"

int main(int argc, char* argv[])
{
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();

    return Catch::Session().run(argc, argv);
}


// ************************************************************************* //
