/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "gaussLegendre.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::gaussLegendre::gaussLegendre(const label n)
:
    nodes_(n),
    weights_(n)
{
    for (label i = 0; i < (n + 1)/2; ++i)
    {
        // Chebyshev-like first guess, then Newton on P_n
        scalar x = cos(constant::mathematical::pi*(i + 0.75)/(n + 0.5));
        scalar dP = 0;
        for (label iter = 0; iter < 100; ++iter)
        {
            scalar p0 = 1, p1 = x;
            for (label k = 2; k <= n; ++k)
            {
                const scalar p2 = ((2*k - 1)*x*p1 - (k - 1)*p0)/k;
                p0 = p1;
                p1 = p2;
            }
            if (n == 1)
            {
                p0 = 1;
            }
            dP = n*(x*p1 - p0)/(x*x - 1);
            const scalar dx = p1/dP;
            x -= dx;
            if (mag(dx) < 1e-16)
            {
                break;
            }
        }
        // Recompute the derivative at the converged node
        {
            scalar p0 = 1, p1 = x;
            for (label k = 2; k <= n; ++k)
            {
                const scalar p2 = ((2*k - 1)*x*p1 - (k - 1)*p0)/k;
                p0 = p1;
                p1 = p2;
            }
            dP = (n == 1) ? 1 : n*(x*p1 - p0)/(x*x - 1);
        }
        const scalar w = 2/((1 - x*x)*dP*dP);
        nodes_[i] = -x;
        nodes_[n - 1 - i] = x;
        weights_[i] = w;
        weights_[n - 1 - i] = w;
    }
    if (n % 2 == 1)
    {
        nodes_[n/2] = 0;
    }
}


// ************************************************************************* //
