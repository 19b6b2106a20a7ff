/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Namespace
    Foam::frictionLaws

Description
    The bed friction laws (Chow 1959, Open-channel hydraulics, ch. 5): the
    friction slope S_f of a column of depth d moving at u, and the rate k
    of du/dt = -g S_f = -k|u|u, for a coefficient c (Manning's n, Chezy's
    C):
        manning   S_f = n^2 |u| u / d^(4/3),   k = g n^2 / d^(4/3)
                  n in s m^(-1/3), n >= 0 (0: no friction); steady uniform
                  flow down a slope S at u = d^(2/3) S^(1/2)/n
        chezy     S_f = |u| u / (C^2 d),       k = g / (C^2 d)
                  C in m^(1/2)/s, C > 0; steady uniform flow down a slope
                  S at u = C (d S)^(1/2)

    Each law is a small struct: its model's type name, its coefficient's
    entry and least value, and rate(c, d), inline for the particle loop of
    BedFriction<Law> (sphFriction::decayVelocities).  A new law is a struct
    here and one makeBedFriction line in bedFrictions.C.

SourceFiles
    frictionLaws.H

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_frictionLaws_H
#define vhSPH_frictionLaws_H

#include "scalar.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionLaws
{

//- Manning: k = g n^2/d^(4/3)
struct manning
{
    static const char* typeName() { return "manning"; }
    static const char* coefficientName() { return "n"; }

    //- n >= 0
    static scalar lowest() { return 0; }
    static bool strict() { return false; }

    //- Above this n is no natural channel or floodplain (Chow's tables
    //- reach 0.2 for heavy timber): likely other units, or Strickler's
    //- coefficient 1/n given for n
    static scalar usualHighest() { return 0.3; }
    static scalar usualLowest() { return 0; }
    static const char* unusualHint()
    {
        return "Manning's n of channels and floodplains is 0.01 to 0.2"
            " s m^(-1/3); Strickler's coefficient k_St = 1/n (20 to 100)"
            " given for n would look like this";
    }

    //- The magnitude of gravity
    scalar g;

    inline scalar rate(const scalar c, const scalar d) const
    {
        return g*c*c/(d*std::cbrt(d));       // g n^2/d^(4/3)
    }
};


//- Chezy: k = g/(C^2 d)
struct chezy
{
    static const char* typeName() { return "chezy"; }
    static const char* coefficientName() { return "C"; }

    //- C > 0
    static scalar lowest() { return 0; }
    static bool strict() { return true; }

    //- Below this C is no natural channel (C = R^(1/6)/n is 10 to 100
    //- m^(1/2)/s): likely Manning's n given for C
    static scalar usualHighest() { return GREAT; }
    static scalar usualLowest() { return 5; }
    static const char* unusualHint()
    {
        return "Chezy's C of channels and floodplains is 10 to 100"
            " m^(1/2)/s; a Manning's n (0.01 to 0.2) given for C would"
            " look like this";
    }

    //- The magnitude of gravity
    scalar g;

    inline scalar rate(const scalar c, const scalar d) const
    {
        return g/(c*c*d);                     // g/(C^2 d)
    }
};

} // End namespace frictionLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
