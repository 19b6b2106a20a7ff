/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    kernelModel<Shape>::newInteractions: the pair-loop engine compiled for
    the shape in 1, 2 and 3 dimensions.  Included by each kernel's .C file.

\*---------------------------------------------------------------------------*/

#include "kernelModel.H"
#include "sphInteractionsImpl.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<template<int> class Shape>
Foam::autoPtr<Foam::sphInteractions>
Foam::kernelModel<Shape>::newInteractions() const
{
    switch (dim_)
    {
        case 1:
            return autoPtr<sphInteractions>(new sphInteractionsImpl<Shape<1>>());
        case 2:
            return autoPtr<sphInteractions>(new sphInteractionsImpl<Shape<2>>());
        default:
            return autoPtr<sphInteractions>(new sphInteractionsImpl<Shape<3>>());
    }
}


// ************************************************************************* //
