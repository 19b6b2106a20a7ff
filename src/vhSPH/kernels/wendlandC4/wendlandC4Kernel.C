/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    The wendlandC4 kernel (kernelShapes::wendlandC4) in the sphKernel table, with its
    pair-loop engines for 1, 2 and 3 dimensions.

\*---------------------------------------------------------------------------*/

#include "kernelModelTemplates.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

makeSphKernel(wendlandC4, "wendlandC4")


// ************************************************************************* //
