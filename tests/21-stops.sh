#!/bin/bash
# Stops: SIGTERM (stopAtWriteNowSignal) and 'stopAt writeNow' end a run with
# a complete write of the current state; runs killed (SIGKILL) at random
# moments, many during writes, never leave a time directory that looks
# complete but is not, and each restart picks the last complete one; a
# controlDict modified during a run with irregular write times leaves one
# directory per write time (the cloud and OpenFOAM's function-object state
# together)
. "$(dirname "$0")/lib.sh" "$1"

fields="positions U acceleration mass rho densityRate p smoothingLength wallCorrection nNeighbours densityIterations origId origProcId depth"

# Every time directory (but the start) is whole: every field, the state,
# and a positions list that is closed
checkComplete()
{
    local case="$1" bad=0 n=0
    for d in $(cd "$case" && ls -d [0-9]* 2>/dev/null)
    do
        [ "$d" = 0 ] && continue
        n=$((n + 1))
        for f in $fields
        do
            [ -s "$case/$d/lagrangian/water/$f" ] || { echo "incomplete: $d/$f"; bad=1; }
        done
        [ -s "$case/$d/uniform/vhSPHState" ] || { echo "incomplete: $d/uniform/vhSPHState"; bad=1; }
        tail -6 "$case/$d/lagrangian/water/positions" | grep -q '^)' || { echo "cut: $d/positions"; bad=1; }
    done
    echo "$n time directories checked"
    return $bad
}

# Wait for a run, at most $2 seconds (then kill it: a failure)
waitFor()
{
    local pid=$1 limit=$2 t=0
    while kill -0 $pid 2> /dev/null && [ $t -lt $limit ]
    do
        sleep 1
        t=$((t + 1))
    done
    if kill -0 $pid 2> /dev/null
    then
        kill -KILL $pid
        wait $pid 2> /dev/null
        return 124
    fi
    wait $pid
}

c="$runDir/wet"
newCase shallowWater/circularDamWet "$c"
setEntry "$c/system/sphSetParticlesDict" dx 0.07
setEntry "$c/system/controlDict" endTime 100
setEntry "$c/system/controlDict" writeInterval 0.02
(cd "$c" && runApplication blockMesh && runApplication sphSetParticles) || { fail "set-up"; exit 1; }
nParticles=$(sed -n 's/^Wrote \([0-9]*\) particles.*/\1/p' "$c/log.sphSetParticles")
info "wet dam, $nParticles particles, a write every 0.02 s"

# 1. SIGTERM: write now and stop
(cd "$c" && exec vhSPHFoam > log.term 2>&1) &
pid=$!
sleep 4
kill -TERM $pid
waitFor $pid 60
rc=$?
last=$(cd "$c" && ls -d [0-9]* | sort -g | tail -1)
if [ $rc -eq 0 ] && grep -q "^End" "$c/log.term" && checkComplete "$c"
then
    pass "SIGTERM ends the run (exit 0) with a complete write, last time $last"
else
    fail "SIGTERM: exit $rc, last time $last"
fi

# 2. stopAt writeNow in the running controlDict.  OpenFOAM takes a file as
# modified when it is newer than fileModificationSkew (10 s) past the time
# it was read: date the controlDict back first
touch -d '-1 minute' "$c/system/controlDict"
(cd "$c" && exec vhSPHFoam > log.writeNow 2>&1) &
pid=$!
sleep 4
setEntry "$c/system/controlDict" stopAt writeNow
waitFor $pid 60
rc=$?
last2=$(cd "$c" && ls -d [0-9]* | sort -g | tail -1)
setEntry "$c/system/controlDict" stopAt endTime
if [ $rc -eq 0 ] && grep -q "Restart from the written state at time $last" "$c/log.writeNow" \
    && [ "$last2" != "$last" ] && checkComplete "$c"
then
    pass "stopAt writeNow ends the run with a complete write at $last2 (restarted from $last)"
else
    fail "stopAt writeNow: exit $rc, last time $last2"
fi

# 3. SIGKILL at random moments, writing (ASCII) every step so that many
# kills land during a write; purgeWrite keeps the last 4
setEntry "$c/system/controlDict" writeControl timeStep
setEntry "$c/system/controlDict" writeInterval 1
setEntry "$c/system/controlDict" writeFormat ascii
setEntry "$c/system/controlDict" purgeWrite 4
kills=0
midWrite=0
bad=0
for delay in 2.3 3.1 2.7 3.6 2.9 3.3 2.5 3.9
do
    before=$(cd "$c" && ls -d [0-9]* | sort -g | tail -1)
    (cd "$c" && exec vhSPHFoam > log.kill.$kills 2>&1) &
    pid=$!
    sleep $delay
    kill -KILL $pid
    wait $pid 2>/dev/null
    kills=$((kills + 1))
    ls -d "$c"/vhSPH-writing-* > /dev/null 2>&1 && midWrite=$((midWrite + 1))
    checkComplete "$c" > "$c/log.check.$kills" || bad=$((bad + 1))
    # the time directory the run restarted from
    restartTime=$(sed -n 's/^Restart from the written state at time \([^ ]*\) .*/\1/p' "$c/log.kill.$((kills - 1))")
    [ "$restartTime" = "$before" ] \
        || { echo "restart from '$restartTime', last complete '$before'"; bad=$((bad + 1)); }
done
if [ $bad -eq 0 ]
then
    pass "$kills kills (SIGKILL), $midWrite during a write: every time directory complete, every restart from the last one"
else
    fail "$kills kills: $bad problems (see $c/log.check.*)"
fi

# 4. The next restart removes what an interrupted write left and goes on
setEntry "$c/system/controlDict" writeControl adjustableRunTime
setEntry "$c/system/controlDict" writeInterval 0.02
setEntry "$c/system/controlDict" endTime "$(echo "$(cd "$c" && ls -d [0-9]* | sort -g | tail -1) + 0.04" | bc -l)"
(cd "$c" && runApplication -s final vhSPHFoam) || fail "final restart"
if ! ls -d "$c"/vhSPH-writing-* > /dev/null 2>&1 && grep -q "^End" "$c/log.vhSPHFoam.final"
then
    pass "a restart after the kills completes and leaves no incomplete write"
else
    fail "incomplete writes left after the final restart"
fi

# 5. One write time, one directory.  Writing every step at irregular CFL
# times after t = 1, OpenFOAM raises the time precision at most writes; the
# function objects' state is written in the next Time::run(), after a
# controlDict modified meanwhile is read again (Time::readDict set the
# precision back to timePrecision, and the state went to a second
# directory with no cloud).  The controlDict is modified three times during
# the run (fileModificationSkew 0, so each is seen), then stopAt writeNow
c="$runDir/names"
newCase shallowWater/circularDamWet "$c"
setEntry "$c/system/sphSetParticlesDict" dx 0.1
setEntry "$c/system/controlDict" startFrom latestTime
setEntry "$c/system/controlDict" endTime 100
setEntry "$c/system/controlDict" maxDeltaT 1
setEntry "$c/system/controlDict" writeControl timeStep
setEntry "$c/system/controlDict" writeInterval 1
setEntry "$c/system/controlDict" OptimisationSwitches/fileModificationSkew 0
setEntry "$c/constant/sphProperties" meshFields "()"
(cd "$c" && runApplication blockMesh && runApplication sphSetParticles) || { fail "names: set-up"; exit 1; }
mv "$c/0" "$c/1"
(cd "$c" && exec vhSPHFoam > log.vhSPHFoam 2>&1) &
pid=$!
for maxCo in 0.29 0.3 0.29
do
    sleep 2
    setEntry "$c/system/controlDict" maxCo $maxCo
done
sleep 2
setEntry "$c/system/controlDict" stopAt writeNow
waitFor $pid 60
rc=$?
nTimes=$(cd "$c" && ls -d [0-9]* | wc -l)
nRaised=$(grep -c "Increased the timePrecision" "$c/log.vhSPHFoam")
orphans=$(cd "$c" && for d in $(ls -d [0-9]*); do [ -s "$d/lagrangian/water/positions" ] || echo "$d"; done)
if [ $rc -eq 0 ] && [ "$nTimes" -gt 10 ] && [ "$nRaised" -gt 0 ] && [ -z "$orphans" ]
then
    pass "controlDict modified 4 times during a run writing at irregular times ($nRaised precision raises): each of the $nTimes time directories holds its cloud"
else
    fail "one write time, one directory: exit $rc, $nTimes times, $nRaised raises, directories without a cloud: $(echo $orphans)"
fi
