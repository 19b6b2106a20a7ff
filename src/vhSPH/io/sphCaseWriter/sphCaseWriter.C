/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphCaseWriter.H"
#include "sphModel.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphCaseWriter::sphCaseWriter
(
    const Time& runTime,
    sphCloudIO& io,
    const sphMeshFields& meshFields
)
:
    runTime_(runTime),
    io_(io),
    meshFields_(meshFields),
    written_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphCaseWriter::write
(
    const sphModel& model,
    const sphCloud& cloud,
    const labelUList& cells,
    const sphRunState& state
)
{
    const word timeName(runTime_.timeName());

    forAll(cells, i)
    {
        if (cells[i] < 0)
        {
            WarningInFunction
                << "Particle " << cloud.id[i] << " at " << cloud.position[i]
                << " is outside the background mesh; readers of the case"
                << " will not find it" << endl;
            break;
        }
    }

    io_.beginWrite(timeName, runTime_.writeFormat());

    // The bed at the particles written (for their free surface), as they
    // see it (bedSampling)
    scalarField bed;
    if (model.eos().isShallowWater() && !model.bed().flat())
    {
        bed.setSize(cloud.size());
        model.bedAtParticles(cloud, cloud.size(), bed);
    }
    io_.writeCloud
    (
        cloud, cells, sphCloud::written,
        model.eos().isShallowWater() ? model.eos().referenceDensity() : 0,
        model.hasOpenBoundaries(), bed
    );

    // What Time::writeTimeDict writes
    dictionary timeDict;
    timeDict.add("value", Time::timeName(runTime_.value(), 17));
    timeDict.add("name", string(timeName));
    timeDict.add("index", runTime_.timeIndex());
    timeDict.add("deltaT", runTime_.deltaTValue());
    timeDict.add("deltaT0", runTime_.deltaT0Value());
    io_.writeDictionary("uniform", "time", timeDict);

    // What an exact restart needs
    io_.writeDictionary("uniform", "vhSPHState", state.dict());

    meshFields_.write(model, io_);

    io_.endWrite();

    // purgeWrite: keep the last N time directories this run wrote
    const label purge = runTime_.controlDict().getOrDefault<label>("purgeWrite", 0);
    if (written_.empty() || written_.last() != timeName)
    {
        written_.append(timeName);
    }
    if (purge > 0)
    {
        while (written_.size() > purge)
        {
            sphCloudIO::removeTimeDirectory(runTime_.path(), written_[0]);
            written_.remove(0);
        }
    }
}


// ************************************************************************* //
