/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "machineMemory.H"
#include "IFstream.H"
#include <sys/resource.h>

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::scalar Foam::machineMemory::available()
{
    IFstream is("/proc/meminfo");
    string line;
    while (is.good() && is.getLine(line))
    {
        if (line.find("MemAvailable:") == 0)
        {
            return 1024*std::atof(line.substr(13).c_str());
        }
    }
    return GREAT;
}


Foam::scalar Foam::machineMemory::addressSpaceLimit()
{
    struct rlimit lim;
    if (getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY)
    {
        return scalar(lim.rlim_cur);
    }
    return GREAT;
}


// ************************************************************************* //
