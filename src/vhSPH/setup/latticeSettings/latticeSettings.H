/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::latticeSettings

Description
    The lattice entries of system/sphSetParticlesDict (sphSetParticles),
    read with their checks:
    \verbatim
        lattice     square;         // square | hexagonal (2-D) | polar (2-D)
        dx          0.01;           // spacing
        origin      (0 0 0);        // lattice anchor
        massFrom    latticeSum;     // latticeSum | spacing
        massIterations 0;           // mass corrections (massCorrection) [0]
        equalMass   false;          // one mass for every particle
        wallClearance 0.5;          // no site nearer than this x dx to a wall
    \endverbatim
    A wallClearance below sphWalls::minClearance() is raised to it, with a
    warning; hexagonal and polar need a 2-D case, and equalMass a square or
    hexagonal lattice (FatalIOError naming the file and the entry).

SourceFiles
    latticeSettings.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_latticeSettings_H
#define vhSPH_latticeSettings_H

#include "particleLattice.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class latticeSettings Declaration
\*---------------------------------------------------------------------------*/

class latticeSettings
{
    // Private Data

        //- Number of space dimensions
        const label dim_;

        //- The lattice's name (the entry 'lattice') and type
        word name_;
        particleLattice::type type_;

        //- Spacing and anchor
        scalar dx_;
        point origin_;

        //- massFrom latticeSum (else spacing)
        bool latticeSum_;

        //- One mass for every particle
        bool equalMass_;

        //- No site nearer than this times its spacing to a wall
        scalar clearance_;

        //- Corrections of the masses
        label massIterations_;


public:

    // Constructors

        //- Read from system/sphSetParticlesDict, for a case of dim
        //- dimensions
        latticeSettings(const dictionary& setDict, const label dim);


    // Member Functions

        const word& name() const
        {
            return name_;
        }

        particleLattice::type type() const
        {
            return type_;
        }

        bool polar() const
        {
            return type_ == particleLattice::type::polar;
        }

        bool hexagonal() const
        {
            return type_ == particleLattice::type::hexagonal;
        }

        scalar dx() const
        {
            return dx_;
        }

        const point& origin() const
        {
            return origin_;
        }

        bool latticeSum() const
        {
            return latticeSum_;
        }

        bool equalMass() const
        {
            return equalMass_;
        }

        scalar clearance() const
        {
            return clearance_;
        }

        label massIterations() const
        {
            return massIterations_;
        }

        //- The lattice of these entries (or of another spacing)
        particleLattice lattice() const;
        particleLattice lattice(const scalar spacing) const;

        //- The lattice whose kernel sum gives the masses: this one, or the
        //- square lattice of the same spacing for polar
        particleLattice sumLattice() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
