/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::planeWall

Description
    An infinite plane wall (a line in 2-D, a point in 1-D):
        y = (x - point) . normal                                     (eq. 7)
    \verbatim
        left
        {
            type    plane;
            point   (0 0 0);
            normal  (1 0 0);        // into the fluid; any length but zero
            boundary gamma;         // gamma (default) | mirror
        }
    \endverbatim

SourceFiles
    planeWall.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_planeWall_H
#define vhSPH_planeWall_H

#include "sphWall.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                            Class planeWall Declaration
\*---------------------------------------------------------------------------*/

class planeWall
:
    public sphWall
{
    // Private Data

        point origin_;
        vector normal_;

        //- Mirror ghosts instead of the gamma correction
        bool mirror_;


public:

    //- Runtime type information
    TypeName("plane");


    // Constructors

        planeWall
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const polyMesh* meshPtr
        );

        //- From a point and a unit normal (meshPatches)
        planeWall
        (
            const word& name,
            const point& origin,
            const vector& normal,
            const label dim
        );


    //- Destructor
    virtual ~planeWall() = default;


    // Member Functions

        const point& origin() const
        {
            return origin_;
        }

        const vector& normal() const
        {
            return normal_;
        }

        virtual bool ghostMirror() const
        {
            return mirror_;
        }

        //- With boundary mirror, its plane (zero otherwise)
        virtual Pair<vector> mirrorPlane() const
        {
            return
                mirror_
              ? Pair<vector>(origin_, normal_)
              : Pair<vector>(Zero, Zero);
        }

        virtual void mirror
        (
            const point& x,
            point& ghost,
            tensor& jacobian,
            scalar& distance
        ) const
        {
            distance = (x - origin_) & normal_;
            ghost = x - 2*distance*normal_;
            jacobian = tensor::I - 2*(normal_*normal_);
        }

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
