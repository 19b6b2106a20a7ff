/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphPointInterpolation

Description
    The particle fields at arbitrary points (probes, cell centres): the
    Shepard-normalised SPH interpolation
        f(x) = sum_J V_J f_J W(x - x_J, h_J) / sum_J V_J W(x - x_J, h_J),
    V_J = m_J/rho_J, over the particles, their periodic and symmetry images
    and their mirror ghosts (whose velocity is dG/dx v).  volumeFraction is
    the denominator sum_J V_J W itself: about 1 in the fluid, 0 away from
    it.  Every value is 0 where it is 0 and at points behind a wall.  The
    free surface eta of shallow water is the bed at the point plus the
    interpolated depth (so b where the bed is dry).

    One tree search over particles, ghosts and points, the points with
    radius 0, so that each point lists the particles within their own
    kernel radius of it: O(N log N) for any number of points.  The sums are
    the pair-loop engine's (sphInteractions::interpolate), with the kernel
    inlined.

SourceFiles
    sphPointInterpolation.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphPointInterpolation_H
#define vhSPH_sphPointInterpolation_H

#include "sphInteractions.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class sphModel;

/*---------------------------------------------------------------------------*\
                    Class sphPointInterpolation Declaration
\*---------------------------------------------------------------------------*/

class sphPointInterpolation
:
    public pointValues
{
    // Private Data

        //- The bed elevation at the points
        scalarField bed_;


public:

    //- The fields it gives
    static const wordList names;


    // Constructors

        //- Interpolate the model's cloud at the points
        sphPointInterpolation(const sphModel& model, const pointField& points);


    // Member Functions

        //- A field by name: rho, p, smoothingLength, volumeFraction, depth
        //- (rho over the reference density) or eta (b + depth)
        tmp<scalarField> scalarValues
        (
            const word& name,
            const sphModel& model
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
