/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    The cubicSpline kernel (kernelShapes::cubicSpline) in the sphKernel table; its pair
    loops are in interactions/makeSphInteractions.

\*---------------------------------------------------------------------------*/

#include "kernelModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

makeSphKernel(cubicSpline, "cubicSpline")


// ************************************************************************* //
