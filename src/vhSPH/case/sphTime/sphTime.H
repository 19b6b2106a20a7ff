/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphTime

Description
    OpenFOAM's Time, with one write time named the same by every writer.

    Time::operator++ raises the time directory precision at a write time
    whose name at timePrecision would not read back as the time (irregular
    CFL steps, stopAt writeNow at any time), and the cloud is written under
    that name.  The function objects' state
    (uniform/functionObjects/functionObjectProperties) is written later, in
    the next Time::run(), after Time::readModifiedObjects(); when
    controlDict was modified meanwhile, Time::readDict() has set the
    precision back to timePrecision and the state went into a second
    directory named at timePrecision, a time with no cloud for every reader.
    Here readDict() keeps the precision in use when it is higher than
    timePrecision (as operator++ never lowers it), so the name of a time
    does not change between the writes at that time.

SourceFiles
    sphTime.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphTime_H
#define vhSPH_sphTime_H

#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class sphTime Declaration
\*---------------------------------------------------------------------------*/

class sphTime
:
    public Time
{
protected:

    // Protected Member Functions

        //- Time::readDict, keeping a time precision raised by operator++
        virtual void readDict();


public:

    // Constructors

        //- As Time(ctrlDictName, args)
        sphTime(const word& ctrlDictName, const argList& args);


    //- Destructor
    virtual ~sphTime() = default;


    // Member Functions

        //- The current time directory precision
        static int precision()
        {
            return precision_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
