/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

#define vhSPH_visitField(Type, member, file, flags, init)                      \
    visit(fieldInfo{file, unsigned(flags)}, member);

template<class Visitor>
inline void Foam::sphCloud::forAllFields(const Visitor& visit)
{
    VHSPH_CLOUD_FIELDS(vhSPH_visitField)
}


template<class Visitor>
inline void Foam::sphCloud::forAllFields(const Visitor& visit) const
{
    VHSPH_CLOUD_FIELDS(vhSPH_visitField)
}

#undef vhSPH_visitField


// ************************************************************************* //
