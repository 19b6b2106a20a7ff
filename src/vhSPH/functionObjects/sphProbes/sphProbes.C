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
    files_(),
    dict_()
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::sphModelObject* Foam::functionObjects::sphProbes::findModel() const
{
    // The model: by cloud name, or the only one registered
    if (cloudName_.size())
    {
        return obr_.findObject<sphModelObject>
        (
            sphModelObject::objectName(cloudName_)
        );
    }
    const HashTable<const sphModelObject*> all
    (
        obr_.lookupClass<sphModelObject>()
    );
    return all.size() == 1 ? *all.cbegin() : nullptr;
}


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
    dict_ = dict;

    // The cloud and the locations checked now if there is a cloud (there is
    // when the run starts the function objects), else at the first write
    const sphModelObject* objPtr = findModel();
    if (!objPtr && cloudName_.size())
    {
        const wordList keys(obr_.lookupClass<sphModelObject>().sortedToc());
        wordList clouds(keys.size());
        forAll(keys, k)
        {
            clouds[k] = keys[k].substr(sphModelObject::objectName("").size());
        }
        if (clouds.size())
        {
            sphDict::getChoice(dict, "cloud", clouds);
        }
    }
    if (objPtr)
    {
        checkLocations(objPtr->model().domain(), objPtr->model().dim());
    }
    return true;
}


void Foam::functionObjects::sphProbes::checkLocations
(
    const boundBox& domain,
    const label dim
) const
{
    if (!domain.valid())
    {
        return;
    }
    const scalar tol = 1e-9*max(mag(domain.span()), scalar(1));
    forAll(probes_, pi)
    {
        const point& p = probes_[pi];
        for (direction k = 0; k < dim; ++k)
        {
            if (p[k] < domain.min()[k] - tol || p[k] > domain.max()[k] + tol)
            {
                sphDict::badValue
                (
                    dict_, "probeLocations",
                    "locations inside the domain of the cloud, the background"
                    " mesh's bounds " + Foam::name(domain.min()) + " "
                  + Foam::name(domain.max()),
                    "probe " + Foam::name(pi) + " at " + Foam::name(p)
                );
            }
        }
    }
}


bool Foam::functionObjects::sphProbes::execute()
{
    return true;
}


bool Foam::functionObjects::sphProbes::write()
{
    const sphModelObject* objPtr = findModel();
    if (!objPtr)
    {
        WarningInFunction
            << "sphProbes " << name() << ": no SPH cloud "
            << (cloudName_.size() ? cloudName_ : word("(one)"))
            << " in the registry" << endl;
        return false;
    }
    const sphModel& model = objPtr->model();
    if (files_.empty())
    {
        checkLocations(model.domain(), model.dim());
    }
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
