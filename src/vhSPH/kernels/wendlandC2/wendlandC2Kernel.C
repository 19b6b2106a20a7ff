/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    The wendlandC2 kernel (kernelShapes::wendlandC2) in the sphKernel table; its pair
    loops are in interactions/makeSphInteractions.

\*---------------------------------------------------------------------------*/

#include "kernelModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

makeSphKernel(wendlandC2, "wendlandC2")


// ************************************************************************* //
