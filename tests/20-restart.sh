#!/bin/bash
# Restart: a run stopped at a write time and restarted (startFrom latestTime)
# ends in the same particle state as an uninterrupted run: bit for bit with
# writeFormat binary, and with ASCII at writePrecision 17; for the 1-D dam
# break (symmetry plane) and a small wet circular dam (2-D, mirror wall,
# artificial viscosity)
. "$(dirname "$0")/lib.sh" "$1"

fields="positions U acceleration rho densityRate smoothingLength mass p"

compareRuns()
{
    local label="$1" a="$2" b="$3" t="$4" cloud=water differ=""
    for f in $fields
    do
        cmp -s "$a/$t/lagrangian/$cloud/$f" "$b/$t/lagrangian/$cloud/$f" || differ="$differ $f"
    done
    cmp -s <(grep -v '^ *\(name\|index\)' "$a/$t/uniform/vhSPHState") \
           <(grep -v '^ *\(name\|index\)' "$b/$t/uniform/vhSPHState") || differ="$differ vhSPHState"
    if [ -z "$differ" ]
    then
        pass "$label: restarted run identical to the uninterrupted one at t = $t ($fields)"
    else
        fail "$label: restarted run differs at t = $t in:$differ"
    fi
}

restartPair()
{
    local label="$1" tut="$2" fmt="$3" stop="$4" end="$5" dx="$6"
    local base="$runDir/$label"
    newCase "$tut" "$base/full"
    setEntry "$base/full/system/controlDict" writeFormat "$fmt"
    setEntry "$base/full/system/controlDict" writePrecision 17
    setEntry "$base/full/system/controlDict" endTime "$end"
    [ -n "$dx" ] && setEntry "$base/full/system/sphSetParticlesDict" dx "$dx"
    (cd "$base/full" && runApplication blockMesh && runApplication sphSetParticles) || { fail "$label set-up"; return; }
    cp -r "$base/full" "$base/restarted"

    (cd "$base/full" && runApplication vhSPHFoam) || { fail "$label uninterrupted run"; return; }

    setEntry "$base/restarted/system/controlDict" endTime "$stop"
    (cd "$base/restarted" && runApplication -s first vhSPHFoam) || { fail "$label first part"; return; }
    setEntry "$base/restarted/system/controlDict" endTime "$end"
    (cd "$base/restarted" && runApplication -s second vhSPHFoam) || { fail "$label second part"; return; }
    grep -q "Restart from the written state at time $stop" "$base/restarted/log.vhSPHFoam.second" \
        && pass "$label: the second part restarted from t = $stop" \
        || fail "$label: the second part did not restart from t = $stop"
    compareRuns "$label" "$base/full" "$base/restarted" "$end"
}

restartPair damBreakBinary shallowWater/damBreak1DLine binary 0.15 0.3 0.01
restartPair damBreakAscii17 shallowWater/damBreak1DLine ascii 0.15 0.3 0.01
restartPair wetDamBinary shallowWater/circularDamWet binary 0.2 0.3 0.2
