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

    In a parallel run the fields hold, after the particles of this rank,
    during a step, a halo: copies of the particles of other ranks within
    reach of these (nLocal() of size()), whose fields the pair loops read
    as those of any particle and which no loop over particles writes.

SourceFiles
    sphCloud.C
    sphCloudI.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphCloud_H
#define vhSPH_sphCloud_H

#include "DynamicField.H"
#include "vector.H"
#include "Istream.H"
#include "Ostream.H"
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
        geometry = 32,
        haloSearch = 64,
        haloForces = 128,
        openBoundary = 512,
        wallParticle = 1024,
        bedKernel = 2048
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
            DynamicField<Type> member;
        VHSPH_CLOUD_FIELDS(vhSPH_declareField)
        #undef vhSPH_declareField


private:

    // Private Data

        //- Number of halo particles at the end of the fields
        label nHalo_ = 0;

        //- hRatio^d: rho h^d = hRatio^d m (8), the same for every particle
        scalar hConstantPerMass_ = 1;


public:

    // Constructors

        sphCloud() = default;


    // Member Functions

        //- Number of particles, the halo included
        label size() const
        {
            return position.size();
        }

        //- Number of particles of this rank (without the halo)
        label nLocal() const
        {
            return position.size() - nHalo_;
        }

        //- Number of halo particles
        label nHalo() const
        {
            return nHalo_;
        }

        //- rho h^d of particle i (8): hRatio^d m_i (its h(rho) from it)
        scalar hConstant(const label i) const
        {
            return hConstantPerMass_*mass[i];
        }

        //- hRatio^d (the model sets it at its construction, initialise()
        //- and restart(); 1 until then; a copy or assignment takes it
        //- from the source, so a cloud assigned to the model's holds 1
        //- until the model's initialise())
        scalar hConstantPerMass() const
        {
            return hConstantPerMass_;
        }

        void setHConstantPerMass(const scalar hd)
        {
            hConstantPerMass_ = hd;
        }

        //- Resize every field (new particles take the initial values); no
        //- halo
        void setSize(const label n);

        //- Room for n halo particles after the local ones (initial values)
        void setHalo(const label n);

        //- Remove the halo
        void clearHalo();

        //- Keep only the local particles listed, in that order (the halo
        //- is removed)
        void subset(const labelUList& keep);

        //- Write the fields that have any of the flags, of the particles
        //- listed
        void pack
        (
            Ostream& os,
            const labelUList& which,
            const unsigned flags
        ) const;

        //- Read what pack wrote into the particles from index start on
        //- (which must exist); returns the number read
        label unpack(Istream& is, const label start, const unsigned flags);

        //- Append the local particles that pack wrote (the other fields
        //- take their initial values); the halo must be empty
        void append(Istream& is, const unsigned flags);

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
