/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphCloudIO.H"
#include "finiteValues.H"
#include "IOField.H"
#include "PstreamReduceOps.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "Time.H"
#include "passiveParticle.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// Not a number, so never taken for a time directory (and not hidden, so
// that readDir finds it)
static const Foam::word tmpPrefix("vhSPH-writing-");
static const Foam::word removePrefix("vhSPH-removing-");


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

template<class Type>
bool readOptionalField
(
    const Foam::fvMesh& mesh,
    const Foam::word& timeName,
    const Foam::word& cloudName,
    const Foam::word& name,
    const Foam::label n,
    Foam::Field<Type>& result
)
{
    using namespace Foam;

    IOobject io
    (
        name,
        timeName,
        fileName("lagrangian")/cloudName,
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    const fileName file(io.objectPath());
    if (!isFile(file))
    {
        return false;
    }

    // OpenFOAM's own parse errors become one message naming the file
    Field<Type> fld;
    {
        const bool prev = FatalIOError.throwExceptions(true);
        const bool prevFatal = FatalError.throwExceptions(true);
        try
        {
            IOField<Type> read(io);
            fld.transfer(read);
        }
        catch (const Foam::error& err)
        {
            FatalIOError.throwExceptions(prev);
            FatalError.throwExceptions(prevFatal);
            FatalErrorInFunction
                << "Cannot read the field " << file << " (cut short,"
                << " malformed, of the wrong type, or its list shorter or"
                << " longer than its count):" << nl << "    "
                << err.message().c_str() << nl << exit(FatalError);
        }
        FatalIOError.throwExceptions(prev);
        FatalError.throwExceptions(prevFatal);
    }
    if (fld.size() != n)
    {
        FatalErrorInFunction
            << "Field " << file << " has " << fld.size()
            << " values but the cloud has " << n << " particles"
            << " (from its positions file)" << nl
            << exit(FatalError);
    }
    for (const Type& v : fld)
    {
        if (!isFiniteValue(v))
        {
            FatalErrorInFunction
                << "Field " << file << " holds a value that is not finite ("
                << v << ")" << nl << exit(FatalError);
        }
    }
    result.transfer(fld);
    return true;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphCloudIO::sphCloudIO(const fvMesh& mesh, const word& cloudName)
:
    mesh_(mesh),
    cloudName_(cloudName),
    writeDir_(),
    writeTimeName_(),
    writeFormat_(IOstream::ASCII)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::sphCloudIO::cloudDir(const word& timeName) const
{
    return mesh_.time().path()/timeName/"lagrangian"/cloudName_;
}


Foam::sphCloudIO::contents Foam::sphCloudIO::read
(
    const word& timeName,
    sphCloud& cloud,
    const scalar depthToDensity
) const
{
    contents result;

    // The tet decomposition that decomposePar's barycentric coordinates
    // refer to is made collectively: by every processor, whether its part
    // holds particles or not
    if (Pstream::parRun())
    {
        (void)mesh_.tetBasePtIs();
    }

    const fileName dir(cloudDir(timeName));
    const fileName posFile(dir/"positions");

    if (!isDir(dir) || (!isFile(posFile) && !isFile(dir/"coordinates")))
    {
        if (Pstream::parRun())
        {
            // A processor whose part of the mesh holds no particle
            // (decomposePar writes no cloud there): the case checks that
            // some processor has one
            cloud.setSize(0);
            result.restartable = true;
            return result;
        }
        FatalErrorInFunction
            << "No cloud '" << cloudName_ << "' at time " << timeName
            << ": " << posFile << " is missing." << nl
            << "    Make the initial cloud with sphSetParticles"
            << " (system/sphSetParticlesDict), or check cloudName in"
            << " constant/sphProperties." << nl
            << exit(FatalError);
    }

    vectorField x;
    if (isFile(posFile))
    {
        readPositions(posFile, timeName, x);
    }
    else
    {
        readCoordinates(dir/"coordinates", timeName, x);
    }

    const label n = x.size();

    // The positions to the last bit: decomposePar and reconstructPar write
    // barycentric coordinates, whose Cartesian positions differ from the
    // written ones by round-off (so a parallel run started from them was
    // not the serial one); they carry exactPositionsName, written beside
    // positions, as any field.  Used only where it is the same cloud: within
    // 1e-9 of the mesh's size of the positions (an edited positions file
    // wins, with a warning)
    {
        vectorField exact;
        if
        (
            readOptionalField
            (
                mesh_, timeName, cloudName_, exactPositionsName, n, exact
            )
        )
        {
            const scalar tol = 1e-9*mag(mesh_.bounds().span());
            label nOff = 0;
            forAll(x, i)
            {
                nOff += mag(exact[i] - x[i]) > tol;
            }
            if (nOff)
            {
                WarningInFunction
                    << nOff << " of the " << n << " particles of "
                    << dir/exactPositionsName << " are more than " << tol
                    << " from their positions in " << dir
                    << " (positions edited since it was written?): the"
                    << " positions are used" << nl << endl;
            }
            else
            {
                x.transfer(exact);
            }
        }
    }

    cloud.setSize(n);
    cloud.position.transfer(x);
    result.found = true;
    result.size = n;

    // The fields of the registry that a cloud may hold: missing optional
    // ones keep their initial values, a restart needs all of its own
    result.restartable = true;
    wordHashSet found;
    cloud.forAllFields
    (
        [&](const sphCloud::fieldInfo& info, auto& fld)
        {
            if
            (
                info.has(sphCloud::geometry)
             || !info.has(sphCloud::initial | sphCloud::restart)
            )
            {
                return;
            }
            if (readOptionalField(mesh_, timeName, cloudName_, info.name, n, fld))
            {
                found.insert(info.name);
                return;
            }
            result.restartable = result.restartable && !info.has(sphCloud::restart);
            if (!info.has(sphCloud::required))
            {
                return;
            }

            // The density of shallow water may be given as the depth
            const bool isDensity =
                static_cast<const void*>(&fld) == &cloud.density;
            scalarField depth;
            if
            (
                isDensity
             && depthToDensity > 0
             && readOptionalField(mesh_, timeName, cloudName_, "depth", n, depth)
            )
            {
                cloud.density = depthToDensity*depth;
                return;
            }
            FatalErrorInFunction
                << "Missing field " << dir/info.name
                << (isDensity && depthToDensity > 0 ? " (or depth)" : "")
                << ": every cloud needs its particles' " << info.name << nl
                << exit(FatalError);
        }
    );

    // The ids of a cloud without them are the particle indices
    if (!found.found("origId"))
    {
        forAll(cloud.id, i) cloud.id[i] = i;
    }

    return result;
}


Foam::label Foam::sphCloudIO::size(const word& timeName) const
{
    const fileName dir(cloudDir(timeName));
    for (const word& name : {word("positions"), word("coordinates")})
    {
        if (!isFile(dir/name))
        {
            continue;
        }
        IFstream is(dir/name);
        IOobject io
        (
            name, timeName, fileName("lagrangian")/cloudName_, mesh_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
        const bool prev = FatalIOError.throwExceptions(true);
        label n = -1;
        try
        {
            if (is.good() && io.readHeader(is))
            {
                const token first(is);
                if (first.isLabel() && first.labelToken() >= 0)
                {
                    n = first.labelToken();
                }
            }
        }
        catch (const Foam::error&)
        {}
        FatalIOError.throwExceptions(prev);
        return n;
    }
    return -1;
}


void Foam::sphCloudIO::readPositions
(
    const fileName& posFile,
    const word& timeName,
    vectorField& x
) const
{
    // positions: Cloud<passiveParticle>, entries "(x y z) celli"
    IFstream is(posFile);
    IOobject io
    (
        "positions", timeName, fileName("lagrangian")/cloudName_, mesh_,
        IOobject::NO_READ, IOobject::NO_WRITE, false
    );
    if (!is.good() || !io.readHeader(is))
    {
        FatalIOErrorInFunction(is)
            << "Cannot read the FoamFile header of " << posFile << nl
            << exit(FatalIOError);
    }
    if (is.format() != IOstream::ASCII)
    {
        FatalIOErrorInFunction(is)
            << posFile << " is binary; vhSPHFoam reads and writes ASCII"
            << " positions (lines '(x y z) celli')" << nl
            << exit(FatalIOError);
    }

    token firstToken(is);
    if (!firstToken.isLabel())
    {
        FatalIOErrorInFunction(is)
            << posFile << ": expected the number of particles, found "
            << firstToken.info() << nl << exit(FatalIOError);
    }
    const label n = firstToken.labelToken();
    if (n < 0)
    {
        FatalIOErrorInFunction(is)
            << posFile << ": negative number of particles " << n << nl
            << exit(FatalIOError);
    }
    x.setSize(n);
    label i = 0;
    const bool prev = FatalIOError.throwExceptions(true);
    const bool prevFatal = FatalError.throwExceptions(true);
    try
    {
        is.readBegin("positions");
        for (; i < n; ++i)
        {
            point p;
            label celli;
            is >> p >> celli;
            if (!is.good() || !isFiniteValue(p))
            {
                break;
            }
            x[i] = p;
        }
        if (i == n)
        {
            is.readEnd("positions");
        }
    }
    catch (const Foam::error& err)
    {
        if (i == n) i = n + 1;  // the list did not end
    }
    FatalIOError.throwExceptions(prev);
    FatalError.throwExceptions(prevFatal);
    if (i < n)
    {
        FatalErrorInFunction
            << posFile << ": cannot read particle " << i << " of " << n
            << " (the file is cut short or malformed, or a value is not a"
            << " number)" << nl << exit(FatalError);
    }
    if (i > n || is.bad())
    {
        FatalErrorInFunction
            << posFile << ": the list of " << n << " particles does not"
            << " end with ')' after them (more particles than its count?)"
            << nl << exit(FatalError);
    }
}


void Foam::sphCloudIO::readCoordinates
(
    const fileName& file,
    const word& timeName,
    vectorField& x
) const
{
    // coordinates: Cloud<passiveParticle>, entries "(a b c d) celli
    // tetFacei tetPti" (barycentric in a tet of the mesh), as decomposePar
    // writes them; read as OpenFOAM's particles read them, ASCII or binary
    IFstream is(file);
    IOobject io
    (
        "coordinates", timeName, fileName("lagrangian")/cloudName_, mesh_,
        IOobject::NO_READ, IOobject::NO_WRITE, false
    );
    if (!is.good() || !io.readHeader(is))
    {
        FatalIOErrorInFunction(is)
            << "Cannot read the FoamFile header of " << file << nl
            << exit(FatalIOError);
    }
    const bool prev = FatalIOError.throwExceptions(true);
    const bool prevFatal = FatalError.throwExceptions(true);
    try
    {
        const label n = readLabel(is);
        x.setSize(n);
        is.readBeginList("coordinates");
        for (label i = 0; i < n; ++i)
        {
            const passiveParticle p(mesh_, is, false, true);
            x[i] = p.position();
        }
        is.readEndList("coordinates");
    }
    catch (const Foam::error& err)
    {
        FatalIOError.throwExceptions(prev);
        FatalError.throwExceptions(prevFatal);
        FatalErrorInFunction
            << "Cannot read the particle coordinates " << file << ":" << nl
            << "    " << err.message().c_str() << nl << exit(FatalError);
    }
    FatalIOError.throwExceptions(prev);
    FatalError.throwExceptions(prevFatal);
}


bool Foam::sphCloudIO::readState
(
    const word& timeName,
    dictionary& state
) const
{
    const fileName file(mesh_.time().path()/timeName/"uniform"/"vhSPHState");
    if (!isFile(file))
    {
        return false;
    }
    IFstream is(file);
    IOobject io
    (
        "vhSPHState", timeName, "uniform", mesh_.time(),
        IOobject::NO_READ, IOobject::NO_WRITE, false
    );
    if (!io.readHeader(is))
    {
        FatalIOErrorInFunction(is)
            << "Cannot read " << file << nl << exit(FatalIOError);
    }
    state = dictionary(is);
    return true;
}


void Foam::sphCloudIO::beginWrite
(
    const word& timeName,
    const IOstream::streamFormat fmt
)
{
    writeTimeName_ = timeName;
    writeFormat_ = fmt;
    writeDir_ = mesh_.time().path()/(tmpPrefix + timeName);
    if (isDir(writeDir_))
    {
        rmDir(writeDir_);
    }
    if
    (
        !mkDir(writeDir_/"lagrangian"/cloudName_)
     || !mkDir(writeDir_/"uniform"/"lagrangian"/cloudName_)
    )
    {
        FatalErrorInFunction
            << "Cannot create " << writeDir_ << " (disk full or not writable?)"
            << nl << exit(FatalError);
    }
}


Foam::autoPtr<Foam::OFstream> Foam::sphCloudIO::openFile
(
    const fileName& local,
    const word& name,
    const word& className,
    const IOstream::streamFormat fmt
) const
{
    autoPtr<OFstream> osPtr
    (
        new OFstream(writeDir_/local/name, fmt, IOstream::currentVersion)
    );
    OFstream& os = *osPtr;
    if (!os.good())
    {
        FatalErrorInFunction
            << "Cannot open " << os.name() << " for writing" << nl
            << exit(FatalError);
    }
    IOobject io
    (
        name, writeTimeName_, local, mesh_.time(),
        IOobject::NO_READ, IOobject::NO_WRITE, false
    );
    io.writeHeader(os, className);
    return osPtr;
}


void Foam::sphCloudIO::checkStream(const OFstream& os) const
{
    if (!os.good())
    {
        FatalErrorInFunction
            << "Writing " << os.name() << " failed (disk full?); the time"
            << " directory " << writeTimeName_ << " was not written and "
            << writeDir_ << " can be removed" << nl
            << exit(FatalError);
    }
}


void Foam::sphCloudIO::writePositions
(
    const vectorField& x,
    const labelUList& cells
)
{
    autoPtr<OFstream> osPtr
    (
        openFile
        (
            fileName("lagrangian")/cloudName_, "positions",
            "Cloud<passiveParticle>", IOstream::ASCII
        )
    );
    OFstream& os = *osPtr;
    os.precision(17);
    os << nl << x.size() << nl << token::BEGIN_LIST << nl;
    forAll(x, i)
    {
        os << x[i] << token::SPACE << cells[i] << nl;
    }
    os << token::END_LIST << nl;
    IOobject::writeEndDivider(os);
    checkStream(os);
}


void Foam::sphCloudIO::writeExactPositions(const vectorField& x)
{
    autoPtr<OFstream> osPtr
    (
        openFile
        (
            fileName("lagrangian")/cloudName_, exactPositionsName,
            "vectorField", writeFormat_
        )
    );
    osPtr->precision(17);
    *osPtr << x << nl;
    IOobject::writeEndDivider(*osPtr);
    checkStream(*osPtr);
}


void Foam::sphCloudIO::writeField(const word& name, const scalarField& fld)
{
    autoPtr<OFstream> osPtr
    (
        openFile(fileName("lagrangian")/cloudName_, name, "scalarField", writeFormat_)
    );
    *osPtr << fld << nl;
    IOobject::writeEndDivider(*osPtr);
    checkStream(*osPtr);
}


void Foam::sphCloudIO::writeField(const word& name, const vectorField& fld)
{
    autoPtr<OFstream> osPtr
    (
        openFile(fileName("lagrangian")/cloudName_, name, "vectorField", writeFormat_)
    );
    *osPtr << fld << nl;
    IOobject::writeEndDivider(*osPtr);
    checkStream(*osPtr);
}


void Foam::sphCloudIO::writeField(const word& name, const labelField& fld)
{
    autoPtr<OFstream> osPtr
    (
        openFile(fileName("lagrangian")/cloudName_, name, "labelField", writeFormat_)
    );
    *osPtr << fld << nl;
    IOobject::writeEndDivider(*osPtr);
    checkStream(*osPtr);
}


void Foam::sphCloudIO::writeCloud
(
    const sphCloud& cloud,
    const labelUList& cells,
    const unsigned which,
    const scalar rhoW,
    const bool openBoundaries,
    const UList<scalar>& bed
)
{
    // Whether some particle of some rank has it
    auto anyParticle = [&cloud](const auto& has)
    {
        bool found = false;
        for (label i = 0; i < cloud.nLocal() && !found; ++i)
        {
            found = has(i);
        }
        return returnReduce(found, orOp<bool>());
    };

    // The wall particles' field only when some rank has wall particles, the
    // lengths of the bed seen through the kernel only when some are set
    const bool wallParticles =
        anyParticle([&cloud](const label i) { return cloud.wallOf[i] >= 0; });
    const bool bedLengths =
        anyParticle([&cloud](const label i) { return cloud.bedLength[i] > 0; });

    cloud.forAllFields
    (
        [&](const sphCloud::fieldInfo& info, const auto& fld)
        {
            if
            (
                !info.has(which)
             || (info.has(sphCloud::openBoundary) && !openBoundaries)
             || (info.has(sphCloud::wallParticle) && !wallParticles)
             || (info.has(sphCloud::bedKernel) && !bedLengths)
            )
            {
                return;
            }
            if (info.has(sphCloud::geometry))
            {
                writePositions(cloud.position, cells);
                writeExactPositions(cloud.position);
            }
            else
            {
                writeField(info.name, fld);
            }
        }
    );
    if (rhoW > 0)
    {
        writeField("depth", cloud.density/rhoW);
    }
    if (rhoW > 0 && (which & sphCloud::written))
    {
        // the free surface eta = b + depth (63), b the bed at the particles
        // (none given: a flat bed, b = 0)
        const label n = cloud.size();
        const bool flat = bed.empty();
        if (!flat && bed.size() != n)
        {
            FatalErrorInFunction
                << "The bed at " << bed.size() << " points for a cloud of "
                << n << " particles" << exit(FatalError);
        }
        scalarField eta(n);
        for (label i = 0; i < n; ++i)
        {
            eta[i] = (flat ? 0 : bed[i]) + cloud.density[i]/rhoW;
        }
        writeField("eta", eta);
    }

    // Readers find the cloud through its geometry entry
    dictionary cloudProperties;
    cloudProperties.add("geometry", word("positions"));
    writeDictionary
    (
        fileName("uniform")/"lagrangian"/cloudName_, "cloudProperties",
        cloudProperties
    );
}


void Foam::sphCloudIO::writeDictionary
(
    const fileName& local,
    const word& name,
    const dictionary& dict
)
{
    mkDir(writeDir_/local);
    autoPtr<OFstream> osPtr(openFile(local, name, "dictionary", IOstream::ASCII));
    osPtr->precision(17);
    dict.write(*osPtr, false);
    IOobject::writeEndDivider(*osPtr);
    checkStream(*osPtr);
}


void Foam::sphCloudIO::writeObject(const regIOobject& obj)
{
    autoPtr<OFstream> osPtr
    (
        openFile(fileName::null, obj.name(), obj.type(), writeFormat_)
    );
    OFstream& os = *osPtr;
    obj.writeData(os);
    IOobject::writeEndDivider(os);
    checkStream(os);
}


void Foam::sphCloudIO::endWrite()
{
    const fileName final(mesh_.time().path()/writeTimeName_);

    if (!isDir(final))
    {
        if (!mv(writeDir_, final))
        {
            FatalErrorInFunction
                << "Cannot rename " << writeDir_ << " to " << final << nl
                << exit(FatalError);
        }
    }
    else
    {
        // The time directory exists (other writers, or an earlier run):
        // replace what this write holds, one sub-directory at a time
        for (const word& sub : {word("lagrangian"), word("uniform")})
        {
            const fileName src(writeDir_/sub);
            const fileName dst(final/sub);
            if (sub == "lagrangian")
            {
                const fileName dstCloud(dst/cloudName_);
                if (isDir(dstCloud)) rmDir(dstCloud);
                mkDir(dst);
                mv(src/cloudName_, dstCloud);
            }
            else
            {
                mkDir(dst/"lagrangian");
                if (isDir(dst/"lagrangian"/cloudName_))
                {
                    rmDir(dst/"lagrangian"/cloudName_);
                }
                mv(src/"lagrangian"/cloudName_, dst/"lagrangian"/cloudName_);
                for (const word& f : {word("time"), word("vhSPHState")})
                {
                    if (isFile(src/f))
                    {
                        rm(dst/f);
                        mv(src/f, dst/f);
                    }
                }
            }
        }
        // Mesh fields at the top of the directory
        for (const fileName& f : readDir(writeDir_, fileName::FILE))
        {
            rm(final/f);
            mv(writeDir_/f, final/f);
        }
        rmDir(writeDir_);
    }

    writeDir_.clear();
    writeTimeName_.clear();
}


void Foam::sphCloudIO::removeTimeDirectory
(
    const fileName& casePath,
    const word& timeName
)
{
    const fileName dir(casePath/timeName);
    const fileName away(casePath/(removePrefix + timeName));
    if (isDir(dir) && mv(dir, away))
    {
        rmDir(away);
    }
}


Foam::label Foam::sphCloudIO::removeIncomplete(const fileName& casePath)
{
    label count = 0;
    for (const fileName& d : readDir(casePath, fileName::DIRECTORY, false))
    {
        if (d.startsWith(tmpPrefix) || d.startsWith(removePrefix))
        {
            WarningInFunction
                << "Removing " << casePath/d
                << ", an incomplete write of an interrupted run" << endl;
            rmDir(casePath/d);
            ++count;
        }
    }
    return count;
}


// ************************************************************************* //
