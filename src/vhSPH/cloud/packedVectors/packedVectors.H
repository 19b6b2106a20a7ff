/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::packedVectors

Description
    A copy of a list of vectors that keeps only the components a cloud
    moves in: in 1-D and 2-D the others are the same for every particle
    (the plane of the cloud, zero velocity across it), so they are held
    once.  Where they are not, every component is kept.  unpack() gives the
    list back bit for bit.  For the state kept through a step for a fault's
    write (16 bytes a particle fewer for positions and velocities in 2-D).

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_packedVectors_H
#define vhSPH_packedVectors_H

#include "vectorField.H"
#include "scalarList.H"
#include "error.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class packedVectors Declaration
\*---------------------------------------------------------------------------*/

class packedVectors
{
    // Private Data

        //- Components held for each vector: the first nHeld_
        label nHeld_ = 3;

        //- The others, the same for every vector
        vector rest_ = Zero;

        //- The held components, vector after vector
        scalarList data_;


public:

    // Member Functions

        //- Copy v, holding its first dim components when the others are
        //- the same for every vector (compared bitwise), else all three
        void pack(const UList<vector>& v, const label dim)
        {
            const label n = v.size();
            rest_ = n ? v[0] : vector::zero;
            const vector r(rest_);
            label nOther = 0;
            #pragma omp parallel for schedule(static) reduction(+:nOther)
            for (label i = 0; i < n; ++i)
            {
                for (label k = dim; k < 3; ++k)
                {
                    nOther +=
                        !(v[i][k] == r[k])
                     || std::signbit(v[i][k]) != std::signbit(r[k]);
                }
            }
            nHeld_ = nOther ? 3 : dim;
            data_.setSize(nHeld_*n);
            scalar* __restrict__ d = data_.data();
            const label held = nHeld_;
            #pragma omp parallel for schedule(static)
            for (label i = 0; i < n; ++i)
            {
                for (label k = 0; k < held; ++k)
                {
                    d[held*i + k] = v[i][k];
                }
            }
        }

        //- Number of vectors
        label size() const
        {
            return data_.size()/nHeld_;
        }

        //- The components held for each vector
        label nHeld() const
        {
            return nHeld_;
        }

        //- The list as it was packed, into v of its size
        void unpack(UList<vector>& v) const
        {
            const label n = size();
            if (v.size() != n)
            {
                FatalErrorInFunction
                    << v.size() << " vectors to unpack " << n << " into"
                    << exit(FatalError);
            }
            const scalar* __restrict__ d = data_.cdata();
            const label held = nHeld_;
            for (label i = 0; i < n; ++i)
            {
                vector p(rest_);
                for (label k = 0; k < held; ++k)
                {
                    p[k] = d[held*i + k];
                }
                v[i] = p;
            }
        }

        //- The list as it was packed, as a field
        tmp<vectorField> unpacked() const
        {
            tmp<vectorField> tv(new vectorField(size()));
            unpack(tv.ref());
            return tv;
        }

        //- Memory held [bytes]
        size_t byteSize() const
        {
            return data_.size()*sizeof(scalar);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
