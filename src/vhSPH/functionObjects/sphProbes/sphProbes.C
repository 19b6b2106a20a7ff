/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphProbes.H"
#include "sphModelObject.H"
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
        if (!wordList({"depth", "rho", "p", "U", "smoothingLength"}).found(f))
        {
            sphDict::badValue
            (
                dict, "fields", "names among depth rho p U smoothingLength", f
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
    const sphCloud& cloud = model.cloud();
    const sphKernel& kernel = model.kernel();
    const List<imageTransform>& images = model.search().images();
    const label dim = model.dim();
    const scalar rhoW = model.eos().referenceDensity();

    // Sums over particles and images at each probe
    scalarField wSum(probes_.size(), Zero);
    HashTable<scalarField> scalarSums;
    HashTable<vectorField> vectorSums;
    for (const word& f : fields_)
    {
        if (f == "U") vectorSums.insert(f, vectorField(probes_.size(), Zero));
        else scalarSums.insert(f, scalarField(probes_.size(), Zero));
    }

    forAll(probes_, pi)
    {
        const point& p = probes_[pi];
        forAll(cloud.position, j)
        {
            const scalar h = cloud.smoothingLength[j];
            for (const imageTransform& T : images)
            {
                vector d = T.apply(cloud.position[j]) - p;
                for (label k = dim; k < 3; ++k) d[k] = 0;
                const scalar r = mag(d);
                if (r >= 2*h)
                {
                    continue;
                }
                const scalar w = cloud.mass[j]/cloud.density[j]*kernel.W(r, h);
                wSum[pi] += w;
                forAllIters(scalarSums, iter)
                {
                    const word& f = iter.key();
                    const scalar value =
                        f == "depth" ? cloud.density[j]/rhoW
                      : f == "rho" ? cloud.density[j]
                      : f == "p" ? cloud.pressure[j]
                      : cloud.smoothingLength[j];
                    iter.val()[pi] += w*value;
                }
                forAllIters(vectorSums, iter)
                {
                    iter.val()[pi] += w*T.applyVector(cloud.velocity[j]);
                }
            }
        }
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
        forAll(probes_, pi)
        {
            const scalar wsum = wSum[pi];
            if (f == "U")
            {
                os << tab
                    << (wsum > 0 ? vectorSums[f][pi]/wsum : vector(Zero));
            }
            else
            {
                os << tab << (wsum > 0 ? scalarSums[f][pi]/wsum : scalar(0));
            }
        }
        os << endl;
    }

    return true;
}


// ************************************************************************* //
