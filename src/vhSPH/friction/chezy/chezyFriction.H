/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::frictionModels::chezyFriction

Description
    Chezy's bed friction (Chow 1959, Open-channel hydraulics, ch. 5), with
    the friction slope and the rate of du/dt = -k|u|u
        S_f = |u| u / (C^2 d),   k = g / (C^2 d)
    for C in m^(1/2)/s, d the depth and u the velocity: steady uniform
    flow down a slope S at u = C (d S)^(1/2).  Integrated by the exact
    decay of sphFriction.  C is a number or a raster (frictionCoefficient),
    C > 0:
    \verbatim
        friction { type chezy; C 50; }
        friction { type chezy; C { type raster; file "constant/C.asc"; } }
    \endverbatim

SourceFiles
    chezyFriction.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_chezyFriction_H
#define vhSPH_chezyFriction_H

#include "sphFriction.H"
#include "frictionCoefficient.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frictionModels
{

/*---------------------------------------------------------------------------*\
                        Class chezyFriction Declaration
\*---------------------------------------------------------------------------*/

class chezyFriction
:
    public sphFriction
{
    // Private Data

        //- C, uniform or a raster
        frictionCoefficient C_;


public:

    //- The rate k(c, d) of du/dt = -k|u|u, inline for the particle loop
    struct law
    {
        scalar g;

        inline scalar rate(const scalar c, const scalar d) const
        {
            return g/(c*c*d);                     // g/(C^2 d)
        }
    };


    //- Runtime type information
    TypeName("chezy");


    // Constructors

        chezyFriction
        (
            const dictionary& dict,
            const label dim,
            const boundBox& domain
        );


    //- Destructor
    virtual ~chezyFriction() = default;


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
            return C_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frictionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
