/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include <type_traits>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphCloud::setSize(const label n)
{
    #define vhSPH_setSize(Type, member, file, flags, init)                     \
        member.setSize(n, Type(init));
    VHSPH_CLOUD_FIELDS(vhSPH_setSize)
    #undef vhSPH_setSize
    nHalo_ = 0;
}


void Foam::sphCloud::setHalo(const label n)
{
    const label nL = nLocal();
    setSize(nL + n);
    nHalo_ = n;
}


void Foam::sphCloud::clearHalo()
{
    if (nHalo_)
    {
        setSize(nLocal());
    }
}


void Foam::sphCloud::subset(const labelUList& keep)
{
    clearHalo();
    forAllFields
    (
        [&](const fieldInfo&, auto& fld)
        {
            auto old(std::move(fld));
            fld.setSize(keep.size());
            forAll(keep, i)
            {
                fld[i] = old[keep[i]];
            }
        }
    );
}


void Foam::sphCloud::pack
(
    Ostream& os,
    const labelUList& which,
    const unsigned flags
) const
{
    os << which.size();
    forAllFields
    (
        [&](const fieldInfo& info, const auto& fld)
        {
            if (info.has(flags))
            {
                List<typename std::decay<decltype(fld[0])>::type> values
                (
                    which.size()
                );
                forAll(which, k)
                {
                    values[k] = fld[which[k]];
                }
                os << values;
            }
        }
    );
}


Foam::label Foam::sphCloud::unpack
(
    Istream& is,
    const label start,
    const unsigned flags
)
{
    const label n = readLabel(is);
    forAllFields
    (
        [&](const fieldInfo& info, auto& fld)
        {
            if (info.has(flags))
            {
                const List<typename std::decay<decltype(fld[0])>::type> values(is);
                forAll(values, k)
                {
                    fld[start + k] = values[k];
                }
            }
        }
    );
    return n;
}


void Foam::sphCloud::append(Istream& is, const unsigned flags)
{
    clearHalo();
    const label start = size();
    const label n = readLabel(is);
    setSize(start + n);
    forAllFields
    (
        [&](const fieldInfo& info, auto& fld)
        {
            if (info.has(flags))
            {
                const List<typename std::decay<decltype(fld[0])>::type> values(is);
                forAll(values, k)
                {
                    fld[start + k] = values[k];
                }
            }
        }
    );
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
                const label n = order.size();
                fld.setSize(n);
                #pragma omp parallel for schedule(static)
                for (label i = 0; i < n; ++i)
                {
                    fld[i] = old[order[i]];
                }
            }
        }
    );
}


// ************************************************************************* //
