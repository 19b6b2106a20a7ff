/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::scopedTimer

Description
    Adds the wall-clock seconds of its lifetime to a total: one per part of
    a time step, so that the step reads as its parts.

SourceFiles
    scopedTimer.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_scopedTimer_H
#define vhSPH_scopedTimer_H

#include "scalar.H"
#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class scopedTimer Declaration
\*---------------------------------------------------------------------------*/

class scopedTimer
{
    scalar& total_;
    const std::chrono::steady_clock::time_point start_;

public:

    explicit scopedTimer(scalar& total)
    :
        total_(total),
        start_(std::chrono::steady_clock::now())
    {}

    scopedTimer(const scopedTimer&) = delete;
    void operator=(const scopedTimer&) = delete;

    ~scopedTimer()
    {
        total_ += std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - start_
        ).count();
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
