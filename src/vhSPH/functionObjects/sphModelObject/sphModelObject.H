/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphModelObject

Description
    Registers an sphModel in the mesh's object registry (as
    "sphModel:<cloudName>"), so that function objects (sphProbes) find the
    cloud.  Never read or written.

SourceFiles
    sphModelObject.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphModelObject_H
#define vhSPH_sphModelObject_H

#include "regIOobject.H"
#include "Time.H"
#include "sphModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sphModelObject Declaration
\*---------------------------------------------------------------------------*/

class sphModelObject
:
    public regIOobject
{
    const sphModel& model_;


public:

    //- Runtime type information
    TypeName("sphModelObject");

    //- The registered name for a cloud
    static word objectName(const word& cloudName)
    {
        return "sphModel:" + cloudName;
    }


    // Constructors

        sphModelObject
        (
            const objectRegistry& obr,
            const word& cloudName,
            const sphModel& model
        )
        :
            regIOobject
            (
                IOobject
                (
                    objectName(cloudName),
                    obr.time().constant(),
                    obr,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE,
                    true
                )
            ),
            model_(model)
        {}


    // Member Functions

        const sphModel& model() const
        {
            return model_;
        }

        virtual bool writeData(Ostream&) const
        {
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
