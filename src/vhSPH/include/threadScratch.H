/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::threadScratch

Description
    A growable scratch array of scalars for each thread of a particle loop:
    what one particle's pair sums gather their neighbours' data into.  Made
    once for a loop, before its threads start; each thread takes its own by
    its OpenMP thread number.  (A thread_local array in this shared library
    cost a call to __tls_get_addr and the guard of its initialisation at
    each particle: 1% of a step.)

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_threadScratch_H
#define vhSPH_threadScratch_H

#include "List.H"
#include "scalar.H"
#include <vector>
#include <omp.h>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class threadScratch Declaration
\*---------------------------------------------------------------------------*/

class threadScratch
{
    // Private Data

        //- One array a thread (padded apart: each on its own cache lines)
        struct alignas(64) array
        {
            std::vector<scalar> values;
        };
        List<array> arrays_;


public:

    // Constructors

        //- For the threads a parallel region started now would have
        threadScratch()
        :
            arrays_(omp_get_max_threads())
        {}


    // Member Functions

        //- The calling thread's array, of at least n values
        scalar* get(const label n)
        {
            std::vector<scalar>& v = arrays_[omp_get_thread_num()].values;
            if (label(v.size()) < n)
            {
                v.resize(2*n);
            }
            return v.data();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
