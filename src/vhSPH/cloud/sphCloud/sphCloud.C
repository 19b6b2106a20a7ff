/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphCloud.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphCloud::setSize(const label n)
{
    #define vhSPH_setSize(Type, member, file, flags, init)                     \
        member.setSize(n, Type(init));
    VHSPH_CLOUD_FIELDS(vhSPH_setSize)
    #undef vhSPH_setSize
}


void Foam::sphCloud::reorder(const labelUList& order)
{
    forAllFields
    (
        [&](const fieldInfo& info, auto& fld)
        {
            if (info.has(carried))
            {
                auto old(std::move(fld));
                fld.setSize(order.size());
                forAll(order, i)
                {
                    fld[i] = old[order[i]];
                }
            }
        }
    );
}


// ************************************************************************* //
