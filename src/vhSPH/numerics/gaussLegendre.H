/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::gaussLegendre

Description
    Gauss-Legendre quadrature rule on [-1, 1] (nodes by Newton iteration on
    the Legendre polynomial), and composite integration of a function over
    [a, b] in equal panels.  For set-up work (tables, tests), not for the
    particle loops.

SourceFiles
    gaussLegendre.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_gaussLegendre_H
#define vhSPH_gaussLegendre_H

#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class gaussLegendre Declaration
\*---------------------------------------------------------------------------*/

class gaussLegendre
{
    // Private Data

        scalarList nodes_;
        scalarList weights_;


public:

    // Constructors

        //- Construct the n-point rule
        explicit gaussLegendre(const label n);


    // Member Functions

        const scalarList& nodes() const
        {
            return nodes_;
        }

        const scalarList& weights() const
        {
            return weights_;
        }

        //- Integral of func over [a, b] in nPanels equal panels
        template<class Func>
        scalar integrate
        (
            const Func& func,
            const scalar a,
            const scalar b,
            const label nPanels = 1
        ) const
        {
            const scalar width = (b - a)/nPanels;
            scalar sum = 0;
            for (label panel = 0; panel < nPanels; ++panel)
            {
                const scalar mid = a + (panel + 0.5)*width;
                scalar panelSum = 0;
                forAll(nodes_, i)
                {
                    panelSum += weights_[i]*func(mid + 0.5*width*nodes_[i]);
                }
                sum += 0.5*width*panelSum;
            }
            return sum;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
