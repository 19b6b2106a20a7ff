/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::periodicBox

Description
    The periodic directions of a case: a box [origin, origin + length) with
    length L_k > 0 in each periodic direction k (0 elsewhere), from the
    sub-dictionary periodic of sphProperties:
    \verbatim
        periodic
        {
            y   1;              // a length, from the domain's lower bound
            x   (0 2);          // or a range (min max)
        }
    \endverbatim

SourceFiles
    periodicBox.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_periodicBox_H
#define vhSPH_periodicBox_H

#include "boundBox.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class periodicBox Declaration
\*---------------------------------------------------------------------------*/

//- Periodic directions: length L_k > 0 in a periodic direction, else 0
struct periodicBox
{
    vector origin = Zero;
    vector length = Zero;

    //- From the sub-dictionary periodic of dict (none when absent), for a
    //- domain of the given bounds and dim directions of motion
    static periodicBox read
    (
        const dictionary& dict,
        const boundBox& bounds,
        const label dim
    );

    bool any() const
    {
        return length.x() > 0 || length.y() > 0 || length.z() > 0;
    }

    //- Put a point back into the box [origin, origin + length)
    inline void wrapPoint(point& p) const
    {
        for (direction k = 0; k < 3; ++k)
        {
            const scalar L = length[k];
            if (L > 0)
            {
                const scalar o = origin[k];
                while (p[k] < o) p[k] += L;
                while (p[k] >= o + L) p[k] -= L;
            }
        }
    }
};



// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
