/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::functionObjects::sphProbes

Description
    Time series of SPH-interpolated particle fields at points, written as
    OpenFOAM's probes write them: postProcessing/<name>/<startTime>/<field>,
    one column per probe.  The value at x is the Shepard-normalised SPH sum
        f(x) = sum_J V_J f_J W(x - x_J, h_J) / sum_J V_J W(x - x_J, h_J),
    V_J = m_J/rho_J, over the particles, their periodic and symmetry images
    and their mirror ghosts (sphPointInterpolation); 0 where no particle
    reaches and behind a wall.

    \verbatim
    functions
    {
        gate
        {
            type            sphProbes;
            cloud           water;          // default: cloudName of sphProperties
            probeLocations  ((2 0.5 0));
            fields          (depth U);      // depth, eta (b + depth), rho, p, U,
                                            // smoothingLength, volumeFraction
            writeControl    timeStep;
            writeInterval   1;
        }
    }
    \endverbatim

SourceFiles
    sphProbes.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphProbes_H
#define vhSPH_sphProbes_H

#include "regionFunctionObject.H"
#include "pointField.H"
#include "boundBox.H"
#include "HashPtrTable.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class sphModelObject;
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                          Class sphProbes Declaration
\*---------------------------------------------------------------------------*/

class sphProbes
:
    public regionFunctionObject
{
    // Private Data

        word cloudName_;
        pointField probes_;
        wordList fields_;
        HashPtrTable<OFstream> files_;

        //- Its dictionary (for the check of the locations at the first
        //- write, when the cloud is known)
        dictionary dict_;


    // Private Member Functions

        //- The cloud's model: by cloud name, or the only one registered
        //- (nullptr if none)
        const sphModelObject* findModel() const;

        //- Fatal when a location is outside the domain of the cloud in its
        //- directions of motion (a gauge there would record zeros all along)
        void checkLocations(const boundBox& domain, const label dim) const;


public:

    //- Runtime type information
    TypeName("sphProbes");


    // Constructors

        sphProbes(const word& name, const Time& runTime, const dictionary& dict);


    //- Destructor
    virtual ~sphProbes() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        virtual bool execute();

        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
