/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline void Foam::filledSites::append
(
    const point& p,
    const label region,
    const scalar r
)
{
    x.append(p);
    owner.append(region);
    rho.append(r);
    ++count[region];
    rhoMin[region] = min(rhoMin[region], r);
    rhoMax[region] = max(rhoMax[region], r);
}


// ************************************************************************* //
