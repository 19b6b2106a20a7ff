/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Class
    Foam::sphSetupChecks

Description
    What can go wrong in a set-up by sphSetParticles, and how to tell: old
    time directories beside the new cloud (a rerun), a lattice too fine for
    a cloud or for the machine's memory, sites on or behind a wall or a
    symmetry plane (left empty), regions that hold no site, particles
    outside the background mesh.  The fatal ones are FatalIOErrors naming
    the file and the entry (or the region).

SourceFiles
    sphSetupChecks.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphSetupChecks_H
#define vhSPH_sphSetupChecks_H

#include "latticeSettings.H"
#include "filledSites.H"
#include "sphWalls.H"
#include "sphCloud.H"
#include "boolList.H"
#include "Time.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class sphSetupChecks Declaration
\*---------------------------------------------------------------------------*/

class sphSetupChecks
{
public:

    // Before the sites are filled

        //- Time directories of an earlier run besides the start time, which
        //- a rerun of sphSetParticles would leave beside the new cloud (or,
        //- with startFrom latestTime, write the new cloud over): vhSPHFoam
        //- would mix them with the new results.  FatalIOError naming them
        static void checkOtherTimes(const Time& runTime);

        //- The lattice sites in the regions' box, about (as a real: a count
        //- that would overflow a label is what this is for), and whether the
        //- machine can hold them: FatalIOError on dx of setDict if not
        static void checkSites
        (
            const dictionary& setDict,
            const latticeSettings& settings,
            const boundBox& box,
            const label dim
        );


    // While they are filled

        //- Whether each site lies nearer than its clearance to a wall, or
        //- behind it; a site at the clearance exactly is kept (a round-off
        //- margin: a polar ring at dx/2 from a circle wall kept only in part
        //- left a pond with holes at its edge, which did not stay at rest; a
        //- stretch that ends at a wall keeps its end sites)
        static boolList nearWalls
        (
            const sphWalls& walls,
            const pointField& sites,
            const scalarField& clearance
        );


    // After

        //- FatalIOError on setDict when the regions hold no site
        static void checkNotEmpty
        (
            const dictionary& setDict,
            const latticeSettings& settings,
            const filledSites& filled
        );

        //- Every particle's fields as the solver checks them after a step
        //- (sphRunChecks::nonFiniteFields), and its mass, finite (the
        //- floating-point traps are off: floatingPointTraps.H); a
        //- FatalError naming the first that is not, and its fields
        static void checkFinite(const sphCloud& cloud);

        //- The mesh cell of each particle; FatalIOError on the region of a
        //- particle outside the mesh, or, after a relaxation (its
        //- dictionary, else nullptr) and the particle's site before it
        //- (sites, by id) inside the mesh, on the relaxation, naming the
        //- open boundaries it does not have (openBoundaries, of the file
        //- propertiesName)
        static labelList cellsInMesh
        (
            const fvMesh& mesh,
            const sphCloud& cloud,
            const filledSites& filled,
            const PtrList<sphRegion>& regions,
            const dictionary& regionsDict,
            const dictionary* relaxationDict,
            const pointField& sites,
            const wordList& openBoundaries,
            const fileName& propertiesName
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
