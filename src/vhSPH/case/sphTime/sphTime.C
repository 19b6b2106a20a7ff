/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphTime.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphTime::sphTime(const word& ctrlDictName, const argList& args)
:
    Time(ctrlDictName, args)
{}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::sphTime::readDict()
{
    const int inUse = precision_;

    Time::readDict();

    // Time::readDict sets timePrecision again and renames the current time
    // with it; the time may have been written already under the raised
    // precision (the function objects write their state at it in the next
    // run())
    if (precision_ < inUse)
    {
        precision_ = inUse;
        dimensionedScalar::name() = timeName(value());
    }
}


// ************************************************************************* //
