/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::bedSampling

Description
    How a particle sees the bed: entry \c sampling of the bed sub-dictionary
    of constant/sphProperties.
    \verbatim
        bed
        {
            type            raster;
            file            "constant/bed.asc";
            sampling        kernel;     // point [default] | kernel
            samplingSpacing 0.25;       // kernel: quadrature spacing in units
                                        // of h [1-D 0.25, 2-D 0.5]
            samplingTables  yes;        // kernel, a bed on a grid: tabulated
                                        // over lengths [yes]
        }
    \endverbatim
      - point: b_I = b(x_I), the bed at the particle's position.
      - kernel: the bed averaged over the particle's kernel,
            b~(x, l) = int b(x + l s) W^(s) ds,
        W^(s) = sigma_d f(|s|) the kernel in units of its length (int W^ =
        1), at two lengths: the particle's h and a length l_I of its own,
        fixed (set to h_I where the bed is first evaluated for it: the
        cloud's field bedSamplingLength, carried, written, read back),
            b_I = (b~(x_I, h_I) + b~(x_I, l_I))/2.

    Why: the SPH depth is itself a kernel average, depth_I =
    sum_J m_J W_IJ / rho_w ~ (d * W)(x_I).  A lake at rest, d = eta0 - b,
    has depth_I = eta0 - b~(x_I, h_I): it balances the averaged bed, not the
    point bed, and over a bed step sharper than h no arrangement of the
    particles makes depth_I + b(x_I) flat.  The lake at rest is where
    dE/drho_I is uniform, and with h = h(rho) that has two parts: at fixed
    h, g (depth_I + b_I), flat when b_I = b~(x_I, h_I); and through h,
    g ((1/2) d depth_I/dh + db_I/dh) dh/drho, where the internal energy
    g depth/2 brings half of d depth_I/dh = -db~/dh.  b_I above has the
    value b~(x_I, h_I) at rest (l_I = h_I) and half its h-derivative, so
    both parts vanish.  (The consistency Vacondio, Rogers and Stansby,
    2012, IJNMF 69, obtain with an SPH interpolation of bed particles,
    here in the Hamiltonian.)  eta_I = b_I + depth_I is what is written.

    The potential Pi_bed = sum_I m_I g b_I depends on h_I = h(rho_I), so the
    force is its exact derivative:
        -dPi_bed/dx_J = -m_J g grad b_J - sum_I m_I g (db/dh)_I (dh/drho)_I
                        d rho_I/d x_J,
    the first outside the pair loops, the second a part of dE/drho_I, added
    to p_I/rho_I^2 in the pair loop of the internal forces (41):
        q_I = g (db/dh)_I (dh/drho)_I,   Q_I = beta_I (p_I/rho_I^2 + q_I).
    With s the sample offsets (units of the length l):
        grad b~ = int grad b(x + l s) W^(s) ds,
        db~/dl  = int grad b(x + l s).s W^(s) ds.

    The integral is a product rule over the kernel's support: rings at the
    midpoints of radial panels of width samplingSpacing (2-D: on each ring
    points about samplingSpacing apart, each ring turned by the golden
    angle), weights sigma_d f(r) times the panel's length or area,
    normalised to sum to 1 (a constant bed is exact, a linear one by
    symmetry).  Its spacing times h should resolve the bed's features (the
    raster's cells): the spacing is h samplingSpacing.

    A bed on a grid of nodes (raster, triSurface) is tabulated: b~ and its
    derivative in u = log(l)/log(r) at the grid's nodes for the lengths
    l_k = r^k (r = 2^(1/4), every k a particle's h or l needs, made when
    first needed, by the rule above), each interpolated as the bed is
    (bicubic Catmull-Rom), and between the two lengths around l by the
    cubic Hermite in u:
        b~(x, l) = H(u; b~_k(x), b~'_k(x), b~_(k+1)(x), b~'_(k+1)(x)),
        k = floor(u),
    C1 in x and l, its derivatives the exact ones of this interpolant (so
    the forces stay the derivative of the energy): 8 bicubic evaluations a
    particle a step for its two lengths.  Memory: two grids the bed's size
    a level (4 levels span a factor 2 in h).  The others (plane, flat) use the
    rule at every step, and so does a grid with samplingTables no.

    A sample beyond the domain (the background mesh's bounds) is wrapped
    in a periodic direction and mirrored at the domain's face otherwise, as
    the mirror ghosts of the walls there are: the bed seen beyond a wall is
    the bed's mirror image.  The domain's faces given are moved to the
    mirror walls normal to an axis inside the mesh (sphModel).

    Cost: 8 bicubic evaluations a particle a step for a bed on a grid (and
    once each table, its nodes times the samples), against one for point;
    by the rule twice the number of samples (1-D 16, 2-D 50 at the
    defaults).

SourceFiles
    bedSampling.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_bedSampling_H
#define vhSPH_bedSampling_H

#include "sphBed.H"
#include "sphKernel.H"
#include "periodicBox.H"
#include "Enum.H"
#include "bedGrid.H"
#include <map>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class bedSampling Declaration
\*---------------------------------------------------------------------------*/

class bedSampling
{
public:

    //- The ratio of the tables' successive lengths, 2^(1/4)
    static constexpr scalar levelRatio = 1.189207115002721;

    //- How a particle sees the bed
    enum class samplingType
    {
        point,
        kernel
    };

    static const Enum<samplingType> samplingTypeNames;


private:

    // Private Data

        samplingType type_;

        //- Number of space dimensions
        label dim_;

        //- The sample offsets in units of h (in the plane) and weights
        List<vector> offsets_;
        scalarList weights_;

        //- The spacing of the samples in units of h
        scalar spacing_;

        //- The domain (the background mesh's bounds) and its periodic
        //- directions
        boundBox domain_;
        periodicBox periodic_;

        //- Tabulate a bed on a grid (samplingTables, default yes)
        bool tables_;

        //- A bed on a grid (raster, triSurface): b~ and its derivative in
        //- u = log(l)/log(levelRatio) at its nodes for the lengths
        //- levelRatio^k, made when a particle first needs them
        mutable std::map<label, std::pair<bedGrid, bedGrid>> levels_;


    // Private Member Functions

        //- Build the rule for a kernel
        void makeRule(const sphKernel& kernel);

        //- The sample point x + h s put in the domain; flip[k] = -1 where
        //- it was mirrored in direction k
        inline point placed(const point& x, vector& flip) const;

        //- b~, grad b~ (and db~/dl when given) over kernels of lengths len:
        //- tabulated for a bed on a grid, else by the rule
        void average
        (
            const sphBed& bed,
            const UList<point>& x,
            const UList<scalar>& len,
            const label n,
            UList<scalar>& b,
            UList<vector>& gradB,
            UList<scalar>* dbdh
        ) const;

        //- The same by the rule
        void averageByRule
        (
            const sphBed& bed,
            const UList<point>& x,
            const UList<scalar>& len,
            const label n,
            UList<scalar>& b,
            UList<vector>& gradB,
            UList<scalar>* dbdh
        ) const;

        //- The same from the tables of a bed on a grid
        void averageTabulated
        (
            const sphBed& bed,
            const bedGrid& grid,
            const UList<point>& x,
            const UList<scalar>& len,
            const label n,
            UList<scalar>& b,
            UList<vector>& gradB,
            UList<scalar>* dbdh
        ) const;

        //- The tables of levels kLo to kHi, those missing made
        void makeLevels
        (
            const sphBed& bed,
            const bedGrid& grid,
            const label kLo,
            const label kHi
        ) const;


public:

    // Constructors

        //- From the bed sub-dictionary, for a kernel, in dim directions of
        //- motion over a domain
        bedSampling
        (
            const dictionary& bedDict,
            const sphKernel& kernel,
            const label dim,
            const boundBox& domain,
            const periodicBox& periodic
        );


    // Member Functions

        //- The bed averaged over the kernel (else at the point)
        bool kernel() const
        {
            return type_ == samplingType::kernel;
        }

        //- Number of bed evaluations per particle
        label nSamples() const
        {
            return kernel() ? offsets_.size() : 1;
        }

        //- The bed b_I, its gradient and db_I/dh_I at the first n particles
        //- (positions x, smoothing lengths h, the particles' fixed lengths
        //- ell): (b~(x, h) + b~(x, ell))/2 over the kernel, b(x) at the
        //- point (dbdh 0)
        void sample
        (
            const sphBed& bed,
            const UList<point>& x,
            const UList<scalar>& h,
            const UList<scalar>& ell,
            const label n,
            UList<scalar>& b,
            UList<vector>& gradB,
            UList<scalar>& dbdh
        ) const;

        //- b_I only (the writer)
        void sample
        (
            const sphBed& bed,
            const UList<point>& x,
            const UList<scalar>& h,
            const UList<scalar>& ell,
            const label n,
            UList<scalar>& b
        ) const;

        //- "at the point" or "averaged over the kernel, N samples ..."
        string description() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
