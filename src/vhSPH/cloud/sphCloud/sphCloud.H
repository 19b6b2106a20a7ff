/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphCloud

Description
    The particle state as contiguous fields (structure of arrays): what the
    pair loops read.  No per-particle objects.  The fields are those of the
    registry sphCloudFields.H, one member each; forAllFields() visits them
    with their file name and flags, so that the jobs that go over every
    field (sizing, reordering, reading, writing, transfer) are written once.

SourceFiles
    sphCloud.C
    sphCloudI.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphCloud_H
#define vhSPH_sphCloud_H

#include "vectorField.H"
#include "scalarField.H"
#include "labelField.H"
#include "sphCloudFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class sphCloud Declaration
\*---------------------------------------------------------------------------*/

class sphCloud
{
public:

    //- What is done with a field (the flags column of sphCloudFields.H)
    enum fieldFlag : unsigned
    {
        written = 1,
        initial = 2,
        required = 4,
        restart = 8,
        carried = 16,
        geometry = 32
    };

    //- A field's name (its file) and flags, as forAllFields gives them
    struct fieldInfo
    {
        const char* name;
        unsigned flags;

        bool has(const unsigned f) const
        {
            return (flags & f) != 0;
        }
    };


    // Public Data: the fields of the registry, sized together by setSize

        #define vhSPH_declareField(Type, member, file, flags, init)          \
            Field<Type> member;
        VHSPH_CLOUD_FIELDS(vhSPH_declareField)
        #undef vhSPH_declareField


    // Constructors

        sphCloud() = default;


    // Member Functions

        label size() const
        {
            return position.size();
        }

        //- Resize every field (new particles take the initial values)
        void setSize(const label n);

        //- Reorder the carried fields, new[i] = old[order[i]]; the others
        //- keep their size (they are solved again before they are read)
        void reorder(const labelUList& order);

        //- Call visit(info, field) for every field, in the registry's order
        template<class Visitor>
        inline void forAllFields(const Visitor& visit);

        template<class Visitor>
        inline void forAllFields(const Visitor& visit) const;

        //- Bytes held per particle by the fields
        static constexpr size_t bytesPerParticle()
        {
            return 0
            #define vhSPH_fieldBytes(Type, member, file, flags, init)        \
                + sizeof(Type)
            VHSPH_CLOUD_FIELDS(vhSPH_fieldBytes)
            #undef vhSPH_fieldBytes
            ;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "sphCloudI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
