/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::annulusRegion

Description
    A ring region of sphSetParticles (2-D),
    innerRadius <= |x - centre| < outerRadius:
    \verbatim
        pond { type annulus; centre (0 0 0); innerRadius 0.5; outerRadius 5; depth 0.5; }
    \endverbatim

SourceFiles
    annulusRegion.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_annulusRegion_H
#define vhSPH_annulusRegion_H

#include "sphRegion.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class annulusRegion Declaration
\*---------------------------------------------------------------------------*/

class annulusRegion
:
    public sphRegion
{
    // Private Data

        point centre_;
        scalar innerRadius_;
        scalar outerRadius_;


public:

    //- Runtime type information
    TypeName("annulus");


    // Constructors

        annulusRegion
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const scalar rhoW
        );


    //- Destructor
    virtual ~annulusRegion() = default;


    // Member Functions

        virtual bool contains(const point& p) const;

        virtual boundBox bounds() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
