/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::symmetryPlaneWall

Description
    A plane of symmetry: particles within reach of it interact with the
    mirror images of the cloud (positions reflected, velocities' normal
    part reversed, the same mass, density and smoothing length), and no
    gamma correction applies.  The images move with their particles, so
    forces remain the exact derivative of the energy of the real particles;
    a uniform fluid at rest against the plane is in equilibrium, which the
    gamma wall of eqs. (5)-(7), (41)-(42) is not to first order (it pulls
    the particles next to it towards the wall).  The paper treats the wall
    of its 1-D dam break this way ("a symmetry condition in the fluid").
    A free-slip wall for the viscous terms.
    \verbatim
        back
        {
            type    symmetryPlane;
            point   (0 0 0);
            normal  (1 0 0);        // into the fluid
        }
    \endverbatim

SourceFiles
    symmetryPlaneWall.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_symmetryPlaneWall_H
#define vhSPH_symmetryPlaneWall_H

#include "sphWall.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class symmetryPlaneWall Declaration
\*---------------------------------------------------------------------------*/

class symmetryPlaneWall
:
    public sphWall
{
    // Private Data

        point origin_;
        vector normal_;


public:

    //- Runtime type information
    TypeName("symmetryPlane");


    // Constructors

        symmetryPlaneWall
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const polyMesh* meshPtr
        );


    //- Destructor
    virtual ~symmetryPlaneWall() = default;


    // Member Functions

        virtual bool isMirror() const
        {
            return true;
        }

        virtual Pair<vector> mirrorPlane() const
        {
            return Pair<vector>(origin_, normal_);
        }

        //- No gamma contacts
        virtual void contacts
        (
            const vectorField&,
            const scalarField&,
            DynamicList<contact>&
        ) const
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
