/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphInteractionsImpl

Description
    The pair loops of sphInteractions for one kernel shape in its dimension
    (Shape = kernelShapes::cubicSpline<2>, ...), one file per loop.  Every
    loop is over particles I (in parallel) and their neighbours J, writes
    only data of I, and sums in the order of the neighbour lists, so
    results do not depend on the number of threads.  neighbourDecoder says
    what each list entry stands for; kernelShapes::inSupport whether it lies
    in a kernel's support.

    Notation: d = x_J - x_I (minimum image), r = |d|,
    w_IJ = (dW/dr)/r (r, h_I), Q_I = beta_I p_I/rho_I^2.

SourceFiles
    sphInteractionsImplDensity.C
    sphInteractionsImplForces.C
    sphInteractionsImplViscosity.C
    sphInteractionsImplArtificialViscosity.C
    sphInteractionsImplPoints.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphInteractionsImpl_H
#define vhSPH_sphInteractionsImpl_H

#include "sphInteractions.H"
#include "neighbourDecoder.H"
#include "kernelShapes.H"
#include <Eigen/Dense>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class sphInteractionsImpl Declaration
\*---------------------------------------------------------------------------*/

template<class Shape>
class sphInteractionsImpl
:
    public sphInteractions
{
    // Private Typedefs

        static constexpr int Dim = Shape::dim;
        typedef kernelShapes::kernelFunctions<Shape> K;
        typedef Eigen::Matrix<scalar, Dim, Dim> Matrix;
        typedef Eigen::Matrix<scalar, Dim, 1> Vector;


    // Private Data Types

        //- A particle's neighbours as contiguous arrays (d = x_J - x_I,
        //- v_J - v_I, m_J, Q_J (zero for a ghost), 1/h_J, h_J, c_J,
        //- rho_J) and the particle's own values, for pairSums
        struct pairData
        {
            const scalar* dX; const scalar* dY; const scalar* dZ;
            const scalar* vX; const scalar* vY; const scalar* vZ;
            const scalar* mJ; const scalar* QJ; const scalar* invHJ;
            const scalar* hJ; const scalar* cJ; const scalar* rhoJ;
            scalar* tA; scalar* tDiv; scalar* tVisc;    //- room for the terms
            scalar RIsqr, invHi, Qi, hi, ci, rhoi, alpha, beta;
        };

        //- What pairSums gives: the pressure and viscous accelerations
        //- and the velocity divergence sum of eq. (25)
        struct forceSum
        {
            scalar aX, aY, aZ, avX, avY, avZ, divergence;
        };


    // Private Member Functions

        //- The pair sums of internalForces over one particle's neighbours,
        //- branch-free (in SIMD, AVX2 where the machine has it): Visc 0
        //- none, 1 Monaghan's Pi, 2 the signal-velocity Pi
        template<int Visc>
        static void pairSums
        (
            const pairData& p,
            const label nNbrs,
            forceSum& sum
        );

        //- The sums of a Newton-Raphson sweep over one particle's
        //- neighbours at distances r with masses m (solveDensity): of m f,
        //- m r f', m r ((d+1) f' + q f'') and the count within 2h, in SIMD
        //- (AVX2 where the machine has it); terms: room for 4 nNbrs values
        static void densitySums
        (
            const scalar* __restrict__ r,
            const scalar* __restrict__ m,
            const label nNbrs,
            const scalar invH,
            scalar* __restrict__ terms,
            scalar& sumF,
            scalar& sumRdF,
            scalar& sumD2,
            scalar& nInSupport
        );

        //- |d|^2 in the first Dim directions
        static inline scalar magSqr(const vector& d)
        {
            scalar r2 = d.x()*d.x();
            if (Dim > 1) r2 += d.y()*d.y();
            if (Dim > 2) r2 += d.z()*d.z();
            return r2;
        }

        static inline Vector toEigen(const vector& v)
        {
            Vector e;
            for (int k = 0; k < Dim; ++k) e(k) = v[k];
            return e;
        }

        //- Add to each particle what its ghosts feel, (dG/dx)^T f_g
        static void transferGhostForces
        (
            const sphGhosts& ghosts,
            const vectorField& ghostForce,
            vectorField& accel
        );

        //- Corrected-gradient matrix B_I = M_I^-1 and viscous stress term
        //- S_I = 2 m_I nu d'_I of every particle (eqs. 44-47)
        void viscousStress
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const scalar nu,
            const vectorField& U,
            std::vector<Matrix>& B,
            std::vector<Matrix>& S,
            scalarField& potential
        ) const;


public:

    //- Runtime type information (the name is set by makeSphInteractions)
    TypeName("sphInteractionsImpl");


    // Constructors

        sphInteractionsImpl() = default;


    //- Destructor
    virtual ~sphInteractionsImpl() = default;


    // Member Functions

        virtual label dim() const
        {
            return Dim;
        }

        virtual densityStatistics solveDensity
        (
            sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const wallContacts& contacts,
            const wallCorrection& correction,
            const densityControls& controls,
            UList<scalar>& hSlope
        ) const;

        virtual scalar internalForces
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const wallContacts& contacts,
            const wallCorrection& correction,
            vectorField& accel,
            scalarField& rhoDot,
            const UList<scalar>& potentialQ,
            const pairViscosity& viscosity
        ) const;

        virtual scalar newtonianViscosity
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const scalar nu,
            const vectorField& U,
            vectorField& accel,
            const haloFill& fillHalo = haloFill()
        ) const;

        virtual scalar artificialViscosity
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const pairViscosity& viscosity,
            const vectorField& U,
            vectorField& accel
        ) const;

        virtual scalar dissipativePotential
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const scalar nu,
            const vectorField& U
        ) const;

        virtual void interpolate
        (
            const sphCloud& cloud,
            const neighbourSearch& neighbours,
            const sphGhosts& ghosts,
            const pointField& points,
            const boolList& skip,
            pointValues& values
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "sphInteractionsImplDensity.C"
    #include "sphInteractionsImplForces.C"
    #include "sphInteractionsImplViscosity.C"
    #include "sphInteractionsImplArtificialViscosity.C"
    #include "sphInteractionsImplPoints.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
