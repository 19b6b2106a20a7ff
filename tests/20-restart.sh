#!/bin/bash
# Restart: a run stopped at a write time and restarted (startFrom latestTime)
# ends in the same particle state as an uninterrupted run: bit for bit with
# writeFormat binary, and with ASCII at writePrecision 17; for the 1-D dam
# break (symmetry plane), a small wet circular dam (2-D, mirror wall,
# artificial viscosity) and Thacker's 1-D basin with the bed seen through
# the kernel
. "$(dirname "$0")/lib.sh" "$1"

fields="positions U acceleration rho densityRate smoothingLength mass p"

compareRuns()
{
    local label="$1" a="$2" b="$3" t="$4" cloud=water differ="" all="$fields"
    # the lengths of the bed seen through the kernel, when written
    [ -f "$a/$t/lagrangian/$cloud/bedSamplingLength" ] && all="$all bedSamplingLength"
    for f in $all
    do
        cmp -s "$a/$t/lagrangian/$cloud/$f" "$b/$t/lagrangian/$cloud/$f" || differ="$differ $f"
    done
    cmp -s <(grep -v '^ *\(name\|index\)' "$a/$t/uniform/vhSPHState") \
           <(grep -v '^ *\(name\|index\)' "$b/$t/uniform/vhSPHState") || differ="$differ vhSPHState"
    if [ -z "$differ" ]
    then
        pass "$label: restarted run identical to the uninterrupted one at t = $t ($all)"
    else
        fail "$label: restarted run differs at t = $t in:$differ"
    fi
}

restartPair()
{
    local label="$1" tut="$2" fmt="$3" stop="$4" end="$5" dx="$6" prep="${7:-}"
    local base="$runDir/$label"
    newCase "$tut" "$base/full"
    [ -n "$prep" ] && { (cd "$base/full" && eval "$prep") || { fail "$label preparation"; return; }; }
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
# Thacker's 1-D basin (a raster bed), the bed seen through the kernel: the
# particles' own lengths of it (bedSamplingLength) written and read back
restartPair thackerKernelBinary shallowWater/thackerBasin binary 1.003 2.006 "" \
    "/usr/bin/python3 thacker.py bed . && foamDictionary -entry bed.sampling -add kernel constant/sphProperties > /dev/null"
