/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    makeSphInteractions(Shape, Name): the pair loops compiled for a kernel
    shape in 1, 2 and 3 dimensions, in the sphInteractions selection table
    as Name1, Name2, Name3 (Name: the kernel's name in sphProperties).

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_makeSphInteractions_H
#define vhSPH_makeSphInteractions_H

#include "sphInteractionsImpl.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeSphInteractionsDim(Shape, Name, Dim)                               \
                                                                               \
    typedef Foam::sphInteractionsImpl<Foam::kernelShapes::Shape<Dim>>          \
        Shape##Interactions##Dim;                                              \
                                                                               \
    namespace Foam                                                             \
    {                                                                          \
        defineTemplateTypeNameAndDebugWithName                                 \
        (                                                                      \
            Shape##Interactions##Dim, Name #Dim, 0                             \
        );                                                                     \
        addToRunTimeSelectionTable                                             \
        (                                                                      \
            sphInteractions, Shape##Interactions##Dim, kernel                  \
        );                                                                     \
    }


#define makeSphInteractions(Shape, Name)                                       \
    makeSphInteractionsDim(Shape, Name, 1)                                     \
    makeSphInteractionsDim(Shape, Name, 2)                                     \
    makeSphInteractionsDim(Shape, Name, 3)


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
