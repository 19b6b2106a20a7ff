/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphOpenBoundaries.H"
#include "sphModel.H"
#include "sphDictionaryChecks.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphOpenBoundaries::sphOpenBoundaries
(
    const dictionary& dict,
    const sphModel& model,
    const boundBox& meshBounds,
    const scalar startTime,
    const scalar endTime
)
:
    boundaries_(),
    account_()
{
    if (!dict.found("openBoundaries", keyType::LITERAL))
    {
        return;
    }
    const dictionary& obDict = sphDict::subDict(dict, "openBoundaries");
    if (!model.eos().isShallowWater())
    {
        FatalIOErrorInFunction(obDict)
            << "Entry 'openBoundaries' of " << dict.name() << ": open"
            << " boundaries are for the shallow-water equations (a depth);"
            << " this case has equationOfState " << model.eos().type()
            << nl << exit(FatalIOError);
    }
    for (const entry& e : obDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(obDict)
                << "Entry '" << e.keyword() << "' of openBoundaries in "
                << dict.name() << ": every entry is a boundary's dictionary"
                << " (with its type: inflow or outflow)" << nl
                << exit(FatalIOError);
        }
        boundaries_.append
        (
            sphOpenBoundary::New
            (
                e.keyword(), e.dict(), boundaries_.size(), model.dim()
            )
        );
        boundaries_.last().check(meshBounds, startTime, endTime);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sphOpenBoundaries::masses
(
    const sphModel& model,
    scalar& fluid,
    scalar& buffer,
    label& nBuffer
) const
{
    const sphCloud& cloud = model.cloud();
    fluid = buffer = 0;
    nBuffer = 0;
    for (label i = 0; i < cloud.nLocal(); ++i)
    {
        if (cloud.bufferOf[i] < 0)
        {
            fluid += cloud.mass[i];
        }
        else
        {
            buffer += cloud.mass[i];
            ++nBuffer;
        }
    }
    reduce(fluid, sumOp<scalar>());
    reduce(buffer, sumOp<scalar>());
    reduce(nBuffer, sumOp<label>());
}


void Foam::sphOpenBoundaries::setBufferDensities
(
    sphModel& model,
    const scalar t
) const
{
    scalarList rho(boundaries_.size()), beta(boundaries_.size());
    forAll(boundaries_, b)
    {
        boundaries_[b].bufferState(model, t, rho[b], beta[b]);
    }
    model.setBufferStates(rho, beta);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphOpenBoundaries::begin(sphModel& model, const scalar t)
{
    if (!active())
    {
        return;
    }
    const sphCloud& cloud = model.cloud();
    label next = 0;
    for (label i = 0; i < cloud.nLocal(); ++i)
    {
        next = max(next, cloud.id[i] + 1);
    }
    account_ = account();
    account_.nextId = returnReduce(next, maxOp<label>());

    scalar fluid, buffer;
    label nBuffer;
    masses(model, fluid, buffer, nBuffer);
    account_.fluidMassStart = fluid;

    for (sphOpenBoundary& b : boundaries_)
    {
        b.begin(model, t, account_.nextId);
    }
    setBufferDensities(model, t);
}


void Foam::sphOpenBoundaries::restart
(
    sphModel& model,
    const scalar t,
    const dictionary& state
)
{
    if (!active())
    {
        return;
    }
    if (!state.found("openBoundaries"))
    {
        Info<< "Open boundaries: no written state at the restart; the"
            << " buffers are made afresh" << nl;
        begin(model, t);
        return;
    }
    const dictionary& d = state.subDict("openBoundaries");
    account_.massIn = d.get<scalar>("massIn");
    account_.massOut = d.get<scalar>("massOut");
    account_.fluidMassStart = d.get<scalar>("fluidMassStart");
    account_.created = d.get<label>("created");
    account_.removed = d.get<label>("removed");
    account_.nextId = d.get<label>("nextId");
    for (sphOpenBoundary& b : boundaries_)
    {
        b.restart(d.subOrEmptyDict(b.name()));
    }
    setBufferDensities(model, t);
}


void Foam::sphOpenBoundaries::apply
(
    sphModel& model,
    const scalar t,
    const scalar dt
)
{
    if (!active())
    {
        return;
    }
    sphOpenBoundary::flows total;
    for (sphOpenBoundary& b : boundaries_)
    {
        const sphOpenBoundary::flows f = b.apply(model, t, dt, account_.nextId);
        total.massIn += f.massIn;
        total.massOut += f.massOut;
        total.created += f.created;
        total.removed += f.removed;
    }
    account_.massIn += returnReduce(total.massIn, sumOp<scalar>());
    account_.massOut += returnReduce(total.massOut, sumOp<scalar>());
    account_.created += returnReduce(total.created, sumOp<label>());
    account_.removed += returnReduce(total.removed, sumOp<label>());

    // the densities of the solution at the end of the step
    setBufferDensities(model, t + dt);
}


Foam::dictionary Foam::sphOpenBoundaries::state() const
{
    dictionary d;
    if (!active())
    {
        return d;
    }
    d.add("massIn", account_.massIn);
    d.add("massOut", account_.massOut);
    d.add("fluidMassStart", account_.fluidMassStart);
    d.add("created", account_.created);
    d.add("removed", account_.removed);
    d.add("nextId", account_.nextId);
    for (const sphOpenBoundary& b : boundaries_)
    {
        d.add(b.name(), b.state());
    }
    return d;
}


void Foam::sphOpenBoundaries::writeTotals
(
    Ostream& os,
    const sphModel& model
) const
{
    if (!active())
    {
        return;
    }
    scalar fluid, buffer;
    label nBuffer;
    masses(model, fluid, buffer, nBuffer);
    const scalar expected =
        account_.fluidMassStart + account_.massIn - account_.massOut;
    const scalar scale =
        max(account_.fluidMassStart + account_.massIn, VSMALL);
    const scalar mismatch = (fluid - expected)/scale;
    os  << "    open boundaries     mass in " << account_.massIn
        << ", out " << account_.massOut
        << " (particles made " << account_.created
        << ", removed " << account_.removed << ")" << nl
        << "    fluid mass          " << fluid << " = start "
        << account_.fluidMassStart << " + in - out "
        << "(mismatch " << mismatch << " relative)" << nl
        << "    buffer mass         " << buffer << " (" << nBuffer
        << " particles)" << nl;
    if (mag(mismatch) > 1e-10)
    {
        WarningInFunction
            << "The fluid mass " << fluid << " is not the start's plus what"
            << " came in minus what went out, " << expected
            << " (relative mismatch " << mismatch << ")" << endl;
    }
}


void Foam::sphOpenBoundaries::writeDescription(Ostream& os) const
{
    for (const sphOpenBoundary& b : boundaries_)
    {
        os  << "    open boundary       " << b.name() << ": "
            << b.description().c_str() << nl;
    }
}


// ************************************************************************* //
