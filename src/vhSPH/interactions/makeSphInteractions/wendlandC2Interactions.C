/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    The pair loops for the wendlandC2 kernel in 1, 2 and 3 dimensions.

\*---------------------------------------------------------------------------*/

#include "makeSphInteractions.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

makeSphInteractions(wendlandC2, "wendlandC2")


// ************************************************************************* //
