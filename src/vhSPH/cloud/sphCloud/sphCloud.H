/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphCloud

Description
    The particle state as contiguous fields (structure of arrays): what the
    pair loops read.  No per-particle objects.

    Per particle I:
      - position x, velocity v (at the step, v^n), acceleration a^n
      - mass m, density rho (2-D mass per area for shallow water, eq. 63)
      - smoothing length h and the constant rho h^d = hConstant (eq. 8)
      - densityRate (eq. 25), and that of the step before, for the first
        guess (57) of the next step
      - pressure p, sound speed c, internal energy per unit mass pi
      - beta (eq. 24), wall correction Gamma (eq. 5)
      - nNeighbours (within 2h), densityIterations, id (origId), origProcId

SourceFiles
    sphCloud.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphCloud_H
#define vhSPH_sphCloud_H

#include "vectorField.H"
#include "scalarField.H"
#include "labelField.H"
#include "word.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class sphCloud Declaration
\*---------------------------------------------------------------------------*/

class sphCloud
{
public:

    // Public Data (the fields; sized together by setSize)

        vectorField position;
        vectorField velocity;
        vectorField acceleration;

        scalarField mass;
        scalarField density;
        scalarField smoothingLength;
        scalarField hConstant;
        scalarField densityRate;
        scalarField densityRateOld;

        scalarField pressure;
        scalarField soundSpeed;
        scalarField internalEnergy;
        scalarField beta;
        scalarField wallGamma;

        labelField nNeighbours;
        labelField densityIterations;
        labelField id;
        labelField origProcId;


    // Constructors

        sphCloud() = default;


    // Member Functions

        label size() const
        {
            return position.size();
        }

        //- Resize every field
        void setSize(const label n);

        //- Reorder every field: new[i] = old[order[i]]
        void reorder(const labelUList& order);

        //- Bytes held per particle by the fields
        static constexpr size_t bytesPerParticle()
        {
            return 3*sizeof(vector) + 11*sizeof(scalar) + 4*sizeof(label);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
