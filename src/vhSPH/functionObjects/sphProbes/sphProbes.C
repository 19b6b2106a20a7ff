/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphProbes.H"
#include "sphModelObject.H"
#include "sphPointInterpolation.H"
#include "sphDictionaryChecks.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphProbes, 0);
    addToRunTimeSelectionTable(functionObject, sphProbes, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::sphProbes::sphProbes
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    regionFunctionObject(name, runTime, dict),
    cloudName_(),
    probes_(),
    fields_(),
    files_()
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::sphProbes::read(const dictionary& dict)
{
    regionFunctionObject::read(dict);

    cloudName_ = dict.getOrDefault<word>("cloud", word::null);
    probes_ = dict.get<pointField>("probeLocations");
    fields_ = dict.get<wordList>("fields");
    for (const word& f : fields_)
    {
        if (!sphPointInterpolation::names.found(f))
        {
            sphDict::badValue
            (
                dict, "fields",
                "names among depth eta rho p U smoothingLength volumeFraction", f
            );
        }
    }
    files_.clear();
    return true;
}


bool Foam::functionObjects::sphProbes::execute()
{
    return true;
}


bool Foam::functionObjects::sphProbes::write()
{
    // The model: by cloud name, or the only one registered
    const sphModelObject* objPtr = nullptr;
    if (cloudName_.size())
    {
        objPtr = obr_.findObject<sphModelObject>
        (
            sphModelObject::objectName(cloudName_)
        );
    }
    else
    {
        const HashTable<const sphModelObject*> all
        (
            obr_.lookupClass<sphModelObject>()
        );
        if (all.size() == 1)
        {
            objPtr = *all.cbegin();
        }
    }
    if (!objPtr)
    {
        WarningInFunction
            << "sphProbes " << name() << ": no SPH cloud "
            << (cloudName_.size() ? cloudName_ : word("(one)"))
            << " in the registry" << endl;
        return false;
    }
    const sphModel& model = objPtr->model();
    const sphPointInterpolation values(model, probes_);     // collective
    if (!Pstream::master())
    {
        return true;
    }

    // Files, opened on first use
    for (const word& f : fields_)
    {
        if (!files_.found(f))
        {
            // postProcessing/<name>/<startTime>/<field>, as probes write
            const fileName dir
            (
                time().globalPath()/"postProcessing"/name()
               /time().timeName(time().startTime().value())
            );
            mkDir(dir);
            autoPtr<OFstream> os(new OFstream(dir/f));
            os->precision(IOstream::defaultPrecision());
            forAll(probes_, pi)
            {
                *os << "# Probe " << pi << ' ' << probes_[pi] << nl;
            }
            *os << "# Time";
            forAll(probes_, pi)
            {
                *os << tab << "probe" << pi;
            }
            *os << nl;
            files_.set(f, os.ptr());
        }
        OFstream& os = *files_[f];
        os  << time().timeOutputValue();
        if (f == "U")
        {
            forAll(probes_, pi)
            {
                os << tab << values.velocity[pi];
            }
        }
        else
        {
            const scalarField v(values.scalarValues(f, model));
            forAll(probes_, pi)
            {
                os << tab << v[pi];
            }
        }
        os << endl;
    }

    return true;
}


// ************************************************************************* //
