/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphRelaxation.H"
#include "sphDictionaryChecks.H"
#include "PstreamReduceOps.H"
#include "Random.H"
#include "sphWalls.H"
#include "particleRelations.H"
#include "sphRunChecks.H"
#include "massCorrection.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphRelaxation::sphRelaxation(const dictionary& dict)
:
    time_(sphDict::getPositive(dict, "time")),
    tolerance_(sphDict::getInRangeOrDefault(dict, "tolerance", 1e-4, 1e-12, 1)),
    damping_(sphDict::getPositiveOrDefault(dict, "damping", 0.1*time_)),
    maxCo_(sphDict::getInRangeOrDefault(dict, "maxCo", 0.3, 1e-6, 1)),
    jitter_(sphDict::getInRangeOrDefault(dict, "jitter", 0, 0, 0.25)),
    quenchTime_
    (
        sphDict::getInRangeOrDefault(dict, "quenchTime", 0, 0, time_)
    ),
    quenchDamping_
    (
        sphDict::getPositiveOrDefault(dict, "quenchDamping", 0.05)
    ),
    correctMasses_(dict.getOrDefault<bool>("correctMasses", false)),
    massIterations_
    (
        sphDict::getLabelInRangeOrDefault(dict, "massIterations", 10, 1, 1000)
    ),
    massInterval_(sphDict::getPositiveOrDefault(dict, "massInterval", GREAT)),
    massMinDepth_(sphDict::getNonNegativeOrDefault(dict, "massMinDepth", 0)),
    massUntil_
    (
        sphDict::getInRangeOrDefault(dict, "massUntil", time_, 0, time_)
    ),
    dictName_(dict.name())
{
    sphDict::checkKeywords
    (
        dict,
        {
            "time", "tolerance", "damping", "maxCo", "jitter",
            "quenchTime", "quenchDamping", "correctMasses", "massIterations",
            "massInterval", "massMinDepth", "massUntil"
        }
    );
    if (!correctMasses_)
    {
        for
        (
            const word& key
          : {"massIterations", "massInterval", "massMinDepth", "massUntil"}
        )
        {
            if (dict.found(key, keyType::LITERAL))
            {
                WarningInFunction
                    << key << " in " << dictName_ << " is used only with"
                    << " correctMasses yes (it is no): ignored" << endl;
            }
        }
    }
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The speed the forces would give in the time a wave crosses h: the
//- largest |a_I| h_I/c_I (with rest, every particle's force balanced)
Foam::scalar residualSpeed(const Foam::sphCloud& cloud)
{
    using namespace Foam;
    scalar s = 0;
    for (label i = 0; i < cloud.nLocal(); ++i)
    {
        const scalar c = max(cloud.soundSpeed[i], VSMALL);
        s = max(s, mag(cloud.acceleration[i])*cloud.smoothingLength[i]/c);
    }
    return returnReduce(s, maxOp<scalar>());
}

//- Move every particle that the relaxation brought closer to a mirror wall
//- (or symmetry plane) than minClearance of its spacing (m/rho)^(1/d),
//- where the solver would refuse the set-up, out to 1.5 times that along
//- the wall's normal; returns how many moved
Foam::label keepClear(Foam::sphModel& model)
{
    using namespace Foam;
    sphCloud& cloud = model.cloud();
    const sphWalls& walls = model.walls();
    const scalar ratio = sphWalls::minClearance();
    label nMoved = 0;
    for (label i = 0; i < cloud.nLocal(); ++i)
    {
        if (cloud.wallOf[i] >= 0)
        {
            continue;   // a wall's boundary particle stays
        }
        const scalar spacing = particleRelations::spacing
        (
            cloud.mass[i], cloud.density[i], model.dim()
        );
        forAll(walls, w)
        {
            const sphWall& wall = walls[w];
            if (!wall.isMirror() && !wall.ghostMirror())
            {
                continue;
            }
            point ghost;
            tensor J;
            scalar y;
            wall.mirror(cloud.position[i], ghost, J, y);
            const vector d = cloud.position[i] - ghost;
            if (y < ratio*spacing && mag(d) > VSMALL)
            {
                cloud.position[i] += (1.5*ratio*spacing - y)*d/mag(d);
                ++nMoved;
            }
        }
    }
    return returnReduce(nMoved, sumOp<label>());
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::sphRelaxation::result Foam::sphRelaxation::relax
(
    sphModel& model,
    const densityTarget& target
) const
{
    sphCloud& cloud = model.cloud();
    result r;

    cloud.velocity = Zero;
    model.distribute(true);
    model.initialise();

    // Off the lattice's saddle: each particle moved by jitter times its
    // spacing (m/rho)^(1/D), in a direction seeded by its id
    if (jitter_ > 0)
    {
        for (label i = 0; i < cloud.nLocal(); ++i)
        {
            if (cloud.wallOf[i] >= 0)
            {
                continue;   // a wall's boundary particle stays
            }
            Random rng(1 + cloud.id[i]);
            vector e(Zero);
            for (direction k = 0; k < model.dim(); ++k)
            {
                e[k] = 2*rng.sample01<scalar>() - 1;
            }
            const scalar spacing = particleRelations::spacing
            (
                cloud.mass[i], max(cloud.density[i], VSMALL), model.dim()
            );
            cloud.position[i] += jitter_*spacing*e/max(mag(e), VSMALL);
        }
        model.distribute(true);
        model.initialise();
    }

    auto speeds = [&](scalar& vMax, scalar& cMax, scalar& kinetic)
    {
        vMax = 0;
        cMax = 0;
        kinetic = 0;
        for (label i = 0; i < cloud.nLocal(); ++i)
        {
            const scalar v2 = magSqr(cloud.velocity[i]);
            vMax = max(vMax, v2);
            cMax = max(cMax, cloud.soundSpeed[i]);
            kinetic += 0.5*cloud.mass[i]*v2;
        }
        vMax = std::sqrt(returnReduce(vMax, maxOp<scalar>()));
        cMax = returnReduce(cMax, maxOp<scalar>());
        kinetic = returnReduce(kinetic, sumOp<scalar>());
    };

    // correctMasses: the largest |rho_I - rho0_I|/max rho0 against the
    // prescribed densities where the particles see the bed now and, with
    // apply, each mass corrected once by (S1) of massCorrection, at these
    // positions (a particle with none prescribed, dry, keeps its mass)
    const bool massesCorrected = correctMasses_ && bool(target);
    scalarField bAt;
    label nUncorrected = 0;     // shallower than massMinDepth
    scalarField rho0
    (
        massesCorrected && cloud.id.size() ? max(cloud.id) + 1 : 0, Zero
    );
    auto correctMasses = [&](const bool apply) -> scalar
    {
        const label n = cloud.nLocal();
        bAt.setSize(n);
        model.bedAtParticles(cloud, n, bAt);
        for (label i = 0; i < n; ++i)
        {
            rho0[cloud.id[i]] = target(cloud.id[i], bAt[i]);
        }
        if (massMinDepth_ > 0)
        {
            // water shallower than massMinDepth is not corrected, nor
            // measured: next to the shoreline a particle's depth is the
            // kernel's truncated sum, which no mass brings to the
            // prescribed depth without moving the shoreline
            const scalar rhoMin =
                massMinDepth_*model.eos().referenceDensity();
            nUncorrected = 0;
            for (label i = 0; i < n; ++i)
            {
                const scalar r0 = rho0[cloud.id[i]];
                if (r0 > 0 && r0 < rhoMin)
                {
                    rho0[cloud.id[i]] = 0;
                    ++nUncorrected;
                }
            }
            reduce(nUncorrected, sumOp<label>());
        }
        const scalar mismatch = massCorrection::densityMismatch(cloud, rho0);
        if (apply)
        {
            massCorrection::correctOnce(model, rho0);
        }
        return mismatch;
    };
    scalar mismatch = massesCorrected ? correctMasses(false) : 0;
    scalar lastCorrection = 0;

    // FIRE (Bitzek, Koskinen, Gaehler, Moseler, Gumbsch 2006): the
    // velocities are turned towards the forces while the power F.v is
    // positive, and the step grows (to the stable step); when the power
    // turns negative the particles stop and the step halves
    constexpr scalar alphaStart = 0.1;
    scalar alpha = alphaStart;
    scalar dtScale = 1;
    label nPositive = 0;
    scalar vMax = 0, cMax = 0, kinetic = 0;
    label nextReport = 0;
    while (r.time < time_)
    {
        const scalar dt =
            min(dtScale*model.stableDeltaT(maxCo_), time_ - r.time);
        model.distribute(false);
        // the bed seen through the kernel at each particle's current h
        // (bedSampling): the rest found is the one where l = h (reset only
        // every 100 steps, the Okushiri lake's deep water moved at 2.7e-2
        // against 1.1e-3 after it)
        model.resetBedLengths();
        if (!model.step(dt))
        {
            FatalErrorInFunction
                << "A particle left the domain while the cloud was relaxed"
                << " (relaxation in system/sphSetParticlesDict): lower maxCo,"
                << " or look at the walls and the regions" << nl
                << exit(FatalError);
        }
        r.time += dt;
        ++r.steps;

        // NaN or Inf (the floating-point traps are off): named, not written
        {
            const label nL = cloud.nLocal();
            label nBad = 0;
            const label bad = sphRunChecks::firstNonFinite(cloud, nL, nBad);
            if (returnReduce(bad < nL, orOp<bool>()))
            {
                if (bad < nL)
                {
                    Pout<< "    particle " << cloud.id[bad] << " (origId) at "
                        << cloud.position[bad] << ": "
                        << sphDict::joinWords
                           (
                               sphRunChecks::nonFiniteFields(cloud, bad)
                           ).c_str()
                        << " not finite (or rho not positive)" << endl;
                }
                FatalErrorInFunction
                    << "The relaxation (" << dictName_ << ") went wrong at"
                    << " its step " << r.steps << ", t = " << r.time
                    << " s: a particle's state is not finite (above);"
                    << " lower its maxCo (" << maxCo_ << "), or look at the"
                    << " regions, the walls and the bed" << nl
                    << exit(FatalError);
            }
        }

        const label n = cloud.nLocal();
        scalar power = 0, v2 = 0, f2 = 0;
        for (label i = 0; i < n; ++i)
        {
            const vector f = cloud.mass[i]*cloud.acceleration[i];
            power += f & cloud.velocity[i];
            v2 += magSqr(cloud.velocity[i]);
            f2 += magSqr(f);
        }
        reduce(power, sumOp<scalar>());
        reduce(v2, sumOp<scalar>());
        reduce(f2, sumOp<scalar>());
        speeds(vMax, cMax, kinetic);
        const scalar aSpeed = residualSpeed(cloud);

        // the weak damping; over the last quenchTime seconds the quench's
        // (the slow local modes of a shoreline, which the weak damping and
        // the stops of the whole cloud leave ringing)
        const bool quench = r.time > time_ - quenchTime_;
        const scalar factor =
            std::exp(-dt/(quench ? quenchDamping_ : damping_));
        if (power > 0)
        {
            const scalar mix = f2 > 0 ? alpha*std::sqrt(v2/f2) : 0;
            for (label i = 0; i < n; ++i)
            {
                cloud.velocity[i] =
                    factor
                   *(
                        (1 - alpha)*cloud.velocity[i]
                      + mix*cloud.mass[i]*cloud.acceleration[i]
                    );
            }
            if (++nPositive > 5)
            {
                dtScale = min(1.1*dtScale, scalar(1));
                alpha *= 0.99;
            }
        }
        else
        {
            cloud.velocity = Zero;
            ++r.peaks;
            dtScale = max(0.5*dtScale, scalar(0.05));
            alpha = alphaStart;
            nPositive = 0;
        }
        r.converged = vMax < tolerance_*cMax && aSpeed < tolerance_*cMax;
        // (correcting once within 10 tolerances of rest instead brought
        // the sharp step at dx 0.025 to rest in 29 s with the damping of
        // time 100, but with that of time 60 its mismatch went up and
        // down, 1.9e-2 after 60 s: at rest it falls every time)
        if
        (
            massesCorrected
         && r.time < massUntil_
         && (r.converged || r.time - lastCorrection >= massInterval_)
        )
        {
            lastCorrection = r.time;
            mismatch = correctMasses(false);
            if (mismatch >= tolerance_)
            {
                // at rest (or massInterval on) but not at the prescribed
                // densities: the masses corrected at these positions, and
                // the relaxation again from rest.  Each rest found takes
                // most of the correction back (the rest's depth follows the
                // bed whatever the masses): over the sharp step (1-D, dx
                // 0.05, the bed seen through the kernel) the mismatch fell
                // from 1.7e-2 to 2.4e-3 in 4 rests, to 1e-4 in 37 (37 s)
                label k = 0;
                while
                (
                    k++ < massIterations_
                 && correctMasses(true) >= 0.01*tolerance_
                )
                {}
                Info<< "    relaxation t = " << r.time << ": "
                    << (r.converged ? "at rest" : "massInterval") << ", density"
                    << " mismatch " << mismatch << ", the masses corrected ("
                    << min(k, massIterations_) << " iterations, "
                    << correctMasses(false) << ")";
                if (massMinDepth_ > 0)
                {
                    Info<< "; " << nUncorrected << " particles in water"
                        << " shallower than massMinDepth " << massMinDepth_
                        << " kept theirs";
                }
                Info<< endl;
                cloud.velocity = Zero;
                alpha = alphaStart;
                dtScale = 1;
                nPositive = 0;
                r.converged = false;
                continue;
            }
        }
        if (r.steps >= nextReport || r.converged)
        {
            Info<< "    relaxation t = " << r.time << ": largest speed "
                << vMax/max(cMax, VSMALL) << ", largest |a| h/c "
                << aSpeed/max(cMax, VSMALL) << " of the largest wave speed "
                << cMax << "; kinetic energy " << kinetic;
            if (massesCorrected)
            {
                Info<< "; density mismatch " << mismatch;
            }
            Info<< endl;
            nextReport = 2*max(r.steps, label(50));
        }
        if (r.converged)
        {
            break;
        }
    }

    // Measured in 2-D; the 1-D lakes over a bed relax with it (and the 2-D
    // Thacker lens, to 2e-7 of the wave speed in 84 s)
    if
    (
        !r.converged && model.dim() > 1
     && model.kernel().type() == "cubicSpline"
    )
    {
        WarningInFunction
            << "relaxation in system/sphSetParticlesDict did not converge,"
            << " with kernel cubicSpline (constant/sphProperties): the cubic"
            << " spline's minimum of the energy pairs the particles (on a"
            << " periodic square lattice at hRatio 1.3 the mean distance to"
            << " the nearest particle fell to 0.45 dx); kernel wendlandC2"
            << " relaxes to rest" << endl;
    }

    // None on a wall: a particle the relaxation brought to a mirror (the
    // last step may end a hair from it) moved out to the set-up's clearance
    r.nMoved = keepClear(model);

    // At rest: the density and forces of the relaxed positions (the bed's
    // lengths their h)
    cloud.velocity = Zero;
    model.resetBedLengths();
    model.initialise();
    speeds(vMax, cMax, kinetic);
    r.maxSpeed = residualSpeed(cloud);
    r.waveSpeed = cMax;
    if (massesCorrected)
    {
        r.densityMismatch = correctMasses(false);
        if (r.densityMismatch >= tolerance_)
        {
            WarningInFunction
                << "relaxation in system/sphSetParticlesDict: with"
                << " correctMasses its rest is at the regions' densities"
                << " only to " << r.densityMismatch << " of the largest"
                << " (tolerance " << tolerance_ << "): more time?"
                << " Seen at the point (bed.sampling point of"
                << " constant/sphProperties), a bed sharper than h has no"
                << " rest with the surface flat (over a step the masses"
                << " drift and the mismatch stays 0.11): bed { sampling"
                << " kernel; }" << endl;
        }
    }
    return r;
}


// ************************************************************************* //
