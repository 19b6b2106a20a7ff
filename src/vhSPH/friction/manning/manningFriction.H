/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::frictionModels::manningFriction

Description
    Manning's bed friction (Chow 1959, Open-channel hydraulics, ch. 5), with
    the friction slope and the rate of du/dt = -k|u|u
        S_f = n^2 |u| u / d^(4/3),   k = g n^2 / d^(4/3)
    for n in s m^(-1/3), d the depth and u the velocity: steady uniform
    flow down a slope S at u = d^(2/3) S^(1/2)/n.  Integrated by the exact
    decay of sphFriction.  n is a number or a raster (frictionCoefficient),
    n >= 0 (n 0: no friction):
    \verbatim
        friction { type manning; n 0.025; }
        friction { type manning; n { type raster; file "constant/n.asc"; } }
    \endverbatim

SourceFiles
    manningFriction.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_manningFriction_H
#define vhSPH_manningFriction_H

#include "sphFriction.H"
#include "frictionCoefficient.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionModels
{

/*---------------------------------------------------------------------------*\
                        Class manningFriction Declaration
\*---------------------------------------------------------------------------*/

class manningFriction
:
    public sphFriction
{
    // Private Data

        //- n, uniform or a raster
        frictionCoefficient n_;


public:

    //- The rate k(c, d) of du/dt = -k|u|u, inline for the particle loop
    struct law
    {
        scalar g;

        inline scalar rate(const scalar c, const scalar d) const
        {
            return g*c*c/(d*std::cbrt(d));       // g n^2/d^(4/3)
        }
    };


    //- Runtime type information
    TypeName("manning");


    // Constructors

        manningFriction
        (
            const dictionary& dict,
            const label dim,
            const boundBox& domain
        );


    //- Destructor
    virtual ~manningFriction() = default;


    // Member Functions

        virtual scalar decay
        (
            sphCloud& cloud,
            const scalar tau,
            const scalar g,
            const scalar rhoW
        ) const;

        virtual string description() const;

        const frictionCoefficient& coefficient() const
        {
            return n_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frictionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
