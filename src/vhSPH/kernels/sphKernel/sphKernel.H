/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphKernel

Description
    Run-time selected SPH kernel in 1, 2 or 3 space dimensions, chosen by the
    keyword \c kernel of a dictionary:
    \verbatim
        kernel      cubicSpline;    // or wendlandC2, wendlandC4
    \endverbatim

    W(r, h) = sigma_d f(r/h)/h^d with support 2h (eq. 14).  The virtual
    functions here serve set-up work (wall-correction tables, tests,
    diagnostics).  The particle loops never call them: their engine
    (sphInteractions::New(kernel)) is a template on the shape, so that the
    shape is inlined and chosen once per run.

SourceFiles
    sphKernel.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphKernel_H
#define vhSPH_sphKernel_H

#include "autoPtr.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "kernelShapes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class sphKernel Declaration
\*---------------------------------------------------------------------------*/

class sphKernel
{
protected:

    // Protected Data

        //- Number of space dimensions (1, 2 or 3)
        const label dim_;


public:

    //- Runtime type information
    TypeName("sphKernel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sphKernel,
            dimension,
            (const label dim),
            (dim)
        );


    // Constructors

        //- Construct for a number of space dimensions
        explicit sphKernel(const label dim);


    // Selectors

        //- Select by name; FatalError for an unknown name or dimension
        static autoPtr<sphKernel> New(const word& kernelName, const label dim);

        //- Select by the keyword "kernel" of dict; FatalIOError naming the
        //- dictionary and entry for an unknown name
        static autoPtr<sphKernel> New(const dictionary& dict, const label dim);


    //- Destructor
    virtual ~sphKernel() = default;


    // Member Functions

        //- Number of space dimensions
        label dim() const
        {
            return dim_;
        }

        //- Support radius in units of h
        static constexpr scalar supportRadius()
        {
            return kernelShapes::supportRadius;
        }

        //- Normalisation sigma_d
        virtual scalar sigma() const = 0;

        //- Shape f(q)
        virtual scalar f(const scalar q) const = 0;

        //- Shape derivative f'(q)
        virtual scalar df(const scalar q) const = 0;

        //- W(r, h)  (eq. 14)
        scalar W(const scalar r, const scalar h) const;

        //- dW/dr  (eq. 16, with h^(d+1))
        scalar dWdr(const scalar r, const scalar h) const;

        //- dW/dh  (eq. 17)
        scalar dWdh(const scalar r, const scalar h) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
