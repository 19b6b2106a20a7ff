/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::kernelModel

Description
    The sphKernel of a kernel shape (kernelShapes.H) in 1, 2 or 3 dimensions.
    makeSphKernel(Shape, name) adds a shape to the selection table; its pair
    loops are selected apart (sphInteractions::New, makeSphInteractions).

SourceFiles
    kernelModel.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_kernelModel_H
#define vhSPH_kernelModel_H

#include "sphKernel.H"
#include "kernelShapes.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class kernelModel Declaration
\*---------------------------------------------------------------------------*/

template<template<int> class Shape>
class kernelModel
:
    public sphKernel
{
public:

    //- Runtime type information (the name is set by makeSphKernel)
    TypeName("kernelModel");


    // Constructors

        explicit kernelModel(const label dim)
        :
            sphKernel(dim)
        {}


    //- Destructor
    virtual ~kernelModel() = default;


    // Member Functions

        virtual scalar sigma() const
        {
            return
                dim_ == 1 ? Shape<1>::sigma()
              : dim_ == 2 ? Shape<2>::sigma()
              : Shape<3>::sigma();
        }

        virtual scalar f(const scalar q) const
        {
            return
                dim_ == 1 ? Shape<1>::f(q)
              : dim_ == 2 ? Shape<2>::f(q)
              : Shape<3>::f(q);
        }

        virtual scalar df(const scalar q) const
        {
            return
                dim_ == 1 ? Shape<1>::df(q)
              : dim_ == 2 ? Shape<2>::df(q)
              : Shape<3>::df(q);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam


//- Add a kernel shape to the sphKernel selection table under Name
#define makeSphKernel(Shape, Name)                                             \
                                                                               \
    typedef Foam::kernelModel<Foam::kernelShapes::Shape> Shape##KernelModel;   \
                                                                               \
    namespace Foam                                                             \
    {                                                                          \
        defineTemplateTypeNameAndDebugWithName(Shape##KernelModel, Name, 0);   \
        addToRunTimeSelectionTable(sphKernel, Shape##KernelModel, dimension);  \
    }


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
