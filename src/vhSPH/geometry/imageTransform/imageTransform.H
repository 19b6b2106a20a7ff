/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::imageTransform

Description
    An image of the cloud, x -> A x + b with A orthogonal: the identity, a
    reflection in a symmetry plane or a product of two, and a shift (the
    periodic lengths and the reflections' offsets).  Neighbour lists hold
    the image each neighbour is seen through.

SourceFiles
    imageTransform.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_imageTransform_H
#define vhSPH_imageTransform_H

#include "point.H"
#include "tensor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class imageTransform Declaration
\*---------------------------------------------------------------------------*/

//- An image of the cloud: x -> A x + b with A orthogonal (the identity, a
//  reflection in a symmetry plane, or a product of two) and b a shift
//  (periodic lengths and the reflections' offsets)
struct imageTransform
{
    tensor A = tensor::I;
    vector b = Zero;
    bool identityA = true;

    inline point apply(const point& x) const
    {
        return identityA ? x + b : (A & x) + b;
    }

    inline vector applyVector(const vector& v) const
    {
        return identityA ? v : (A & v);
    }

    //- The inverse map, A^T (y - b)
    inline point inverse(const point& y) const
    {
        return identityA ? y - b : (A.T() & (y - b));
    }

    //- Reflection in the plane through p with unit normal n
    static imageTransform mirror(const point& p, const vector& n)
    {
        imageTransform t;
        t.A = tensor::I - 2*(n*n);
        t.b = 2*(p & n)*n;
        t.identityA = false;
        return t;
    }

    //- The same map as other, to round-off (A to 1e-12, b to 1e-12 of
    //- the larger shift, or of 1)
    bool sameAs(const imageTransform& other) const
    {
        const scalar scale = max(max(mag(b), mag(other.b)), scalar(1));
        return
            mag(A - other.A) < 1e-12 && mag(b - other.b) < 1e-12*scale;
    }

    //- This after other: x -> this(other(x))
    imageTransform after(const imageTransform& other) const
    {
        imageTransform t;
        t.A = A & other.A;
        t.b = (A & other.b) + b;
        t.identityA = identityA && other.identityA;
        return t;
    }
};



// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
