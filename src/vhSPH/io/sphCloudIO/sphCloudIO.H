/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphCloudIO

Description
    Reading and writing a particle cloud in an OpenFOAM case, in the form
    that foamToVTK, ParaView's OpenFOAM reader, decomposePar and
    reconstructPar read:

        <time>/lagrangian/<cloud>/positions     Cloud<passiveParticle>, ASCII,
                                                lines "(x y z) celli", 17 digits
                                                (read also: coordinates, the
                                                barycentric positions that
                                                decomposePar writes)
        <time>/lagrangian/<cloud>/<field>       IOField (scalarField,
                                                vectorField, labelField)
        <time>/uniform/lagrangian/<cloud>/cloudProperties  geometry positions;
        <time>/uniform/time                     as Time writes it
        <time>/uniform/vhSPHState               exact time, step, energies

    A time directory is written whole into a hidden temporary directory
    (vhSPH-writing-<time>) and renamed into place, so a run stopped during
    a write never leaves a time directory that looks complete but is not.
    Fields are written straight from the cloud's storage (no second copy).

SourceFiles
    sphCloudIO.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphCloudIO_H
#define vhSPH_sphCloudIO_H

#include "sphCloud.H"
#include "fvMesh.H"
#include "dictionary.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class sphCloudIO Declaration
\*---------------------------------------------------------------------------*/

class sphCloudIO
{
    // Private Data

        const fvMesh& mesh_;
        const word cloudName_;

        //- Directory being written (empty outside a write)
        fileName writeDir_;
        word writeTimeName_;
        IOstream::streamFormat writeFormat_;


    // Private Member Functions

        //- Open a file of the current write, with its header
        autoPtr<OFstream> openFile
        (
            const fileName& local,
            const word& name,
            const word& className,
            const IOstream::streamFormat fmt
        ) const;

        //- Fail with a message naming the file if the stream went bad
        void checkStream(const OFstream& os) const;

        //- Read the positions file (ASCII, this solver's)
        void readPositions
        (
            const fileName& file,
            const word& timeName,
            vectorField& x
        ) const;

        //- Read the coordinates file (barycentric, decomposePar's)
        void readCoordinates
        (
            const fileName& file,
            const word& timeName,
            vectorField& x
        ) const;


public:

    //- The field of the positions to the last bit (see read)
    static constexpr const char* exactPositionsName = "exactPositions";

    //- What a directory holds
    struct contents
    {
        bool found = false;
        label size = 0;
        bool restartable = false;   // every restart field of the registry
    };


    // Constructors

        sphCloudIO(const fvMesh& mesh, const word& cloudName);


    // Member Functions

        const word& cloudName() const
        {
            return cloudName_;
        }

        //- Directory of the cloud at a time
        fileName cloudDir(const word& timeName) const;

        //- Read positions (and the fields named) at timeName.  Missing
        //- required fields, mismatched sizes, bad files: FatalIOError naming
        //- the file.  In parallel a processor without the cloud has no
        //- particles.  depthToDensity: multiply a 'depth' field by it when
        //- there is no 'rho' (shallow water; 0 to forbid).
        contents read
        (
            const word& timeName,
            sphCloud& cloud,
            const scalar depthToDensity
        ) const;

        //- The number of particles of the cloud at timeName, from the
        //- first token of its positions (or coordinates) file after the
        //- header, without reading the particles (so that the memory they
        //- need is known first); -1 when the file is missing or that token
        //- is not a count (read() then says what is wrong)
        label size(const word& timeName) const;

        //- Read uniform/vhSPHState at timeName, if present
        bool readState(const word& timeName, dictionary& state) const;


        // Writing (begin, fields, end)

            //- Start writing time timeName in the temporary directory
            void beginWrite(const word& timeName, const IOstream::streamFormat fmt);

            //- Positions (ASCII, 17 digits) with the cell of each particle
            void writePositions(const vectorField& x, const labelUList& cells);

            //- The same positions as a vector field (exactPositionsName, 17
            //- digits in ASCII), which decomposePar and reconstructPar
            //- carry unchanged where they turn positions into barycentric
            //- coordinates
            void writeExactPositions(const vectorField& x);

            void writeField(const word& name, const scalarField& fld);
            void writeField(const word& name, const vectorField& fld);
            void writeField(const word& name, const labelField& fld);

            //- The cloud: the fields of the registry that have the flag
            //- which (sphCloud::written, or initial for an initial cloud;
            //- those flagged openBoundary only when openBoundaries,
            //- wallParticle only
            //- when some rank has wall particles), the positions with
            //- the cell of each particle, the depth rho/rhoW of shallow
            //- water (rhoW > 0) and, in a written state (which has
            //- written), its free surface eta = b + depth (bed: b at the
            //- particles; empty for a flat bed, b = 0), and cloudProperties
            //- for readers
            void writeCloud
            (
                const sphCloud& cloud,
                const labelUList& cells,
                const unsigned which,
                const scalar rhoW,
                const bool openBoundaries = false,
                const UList<scalar>& bed = UList<scalar>()
            );

            //- A dictionary file below the time directory (e.g. "uniform")
            void writeDictionary
            (
                const fileName& local,
                const word& name,
                const dictionary& dict
            );

            //- An object of the mesh (a volField) at the top of the time
            //- directory, in the write format
            void writeObject(const regIOobject& obj);

            //- Rename the temporary directory into place
            void endWrite();

            //- Remove temporary directories left by an interrupted run
            static label removeIncomplete(const fileName& casePath);

            //- Remove a time directory: renamed out of the way first (one
            //- atomic step), then deleted, so a run stopped meanwhile never
            //- leaves half a time directory
            static void removeTimeDirectory
            (
                const fileName& casePath,
                const word& timeName
            );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
