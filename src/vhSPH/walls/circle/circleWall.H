/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::circleWall

Description
    A circular wall in the x-y plane (in 3-D a cylinder along z), the fluid
    inside or outside.  The wall correction uses the distance to the circle
    as for a plane, which is exact as radius/h grows and a close
    approximation for radius >> 2h.
    \verbatim
        pond
        {
            type    circle;         // or cylinder
            centre  (0 0 0);
            radius  5;
            fluid   inside;         // inside | outside
            boundary gamma;         // gamma (default) | mirror
        }
    \endverbatim
    With boundary mirror, the ghost of a particle at radius rho is its
    radial reflection c + (2R - rho) e_r, with velocity dG/dx v.

SourceFiles
    circleWall.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_circleWall_H
#define vhSPH_circleWall_H

#include "sphWall.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                            Class circleWall Declaration
\*---------------------------------------------------------------------------*/

class circleWall
:
    public sphWall
{
    // Private Data

        point centre_;
        scalar radius_;
        bool fluidInside_;

        //- Mirror ghosts (radial reflection) instead of the gamma correction
        bool mirror_;


public:

    //- Runtime type information
    TypeName("circle");


    // Constructors

        circleWall
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const polyMesh* meshPtr
        );


    //- Destructor
    virtual ~circleWall() = default;


    // Member Functions

        virtual bool ghostMirror() const
        {
            return mirror_;
        }

        virtual void mirror
        (
            const point& x,
            point& ghost,
            tensor& jacobian,
            scalar& distance
        ) const;

        virtual void contacts
        (
            const vectorField& x,
            const scalarField& reach,
            DynamicList<contact>& result
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
