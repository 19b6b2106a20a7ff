#!/bin/bash
# Parallel runs (decomposePar, mpirun -np N vhSPHFoam -parallel,
# reconstructPar) against serial runs of the same cases, particle by
# particle (origId):
#   1. the same answer: the wet dam on 2 and 3 ranks (simple and
#      hierarchical decompositions), the dry dam on 3 (h grows tenfold), the
#      periodic strip on 4 with a flow across its periodic sides (particles
#      migrate across periodic and processor boundaries), and a Newtonian
#      viscosity (its stresses pass through the halo): bit for bit the
#      serial run (the same steps, no particle lost or twice, every
#      particle's position, velocity and density identical; positions
#      through decomposePar by exactPositions); the wet dam's ranks keep
#      their neighbour lists over steps
#   2. balance: the strip decomposed along x keeps its largest rank within
#      1.2 of the mean at every write, as the water moves
#   3. a parallel restart is bit-exact against the uninterrupted run
#   4. a fault on one rank stops every rank with its message, after the
#      state before it is written in every processor directory; a cloud
#      decomposed without its cloudProperties (no particles) is an error
#      that names that file
#   5. reconstructPar gives the serial answer bit for bit, and foamToVTK reads it
#   6. SIGUSR1 to mpirun writes, stopAt writeNow ends a parallel run, each
#      with a time in every processor directory, and a time that only some
#      processors hold (an interrupted write) is removed at the start; with
#      irregular write times and a controlDict modified during the run,
#      every time directory of every processor holds its cloud
#   7. the fields on the mesh, reconstructed, are the serial ones
. "$(dirname "$0")/lib.sh" "$1"

export OMP_NUM_THREADS=1
if [ "$(id -u)" -eq 0 ]
then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
compare="$VHSPH_TOP/tests/scripts/compareClouds.py"

# prepare DIR TUTORIAL DX END WRITE [FILE:ENTRY=VALUE ...]: a case whose
# cloud is written in ASCII at 17 digits, without function objects
prepare()
{
    local d="$1" tut="$2" dx="$3" end="$4" write="$5"; shift 5
    newCase "shallowWater/$tut" "$d"
    setEntry "$d/system/sphSetParticlesDict" dx "$dx"
    setEntry "$d/system/controlDict" endTime "$end"
    setEntry "$d/system/controlDict" writeInterval "$write"
    setEntry "$d/system/controlDict" writeFormat ascii
    setEntry "$d/system/controlDict" writePrecision 17
    setEntry "$d/system/controlDict" functions "{}"
    local e file kv
    for e in "$@"
    do
        file=${e%%:*}; kv=${e#*:}
        setEntry "$d/$file" "${kv%%=*}" "${kv#*=}"
    done
    (cd "$d" && runApplication blockMesh && runApplication sphSetParticles) \
        || { fail "set-up of $d"; return 1; }
}

# decomposition DIR NPROCS METHOD "(a b c)"
decomposition()
{
    cat > "$1/system/decomposeParDict" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $2;
method $3;
coeffs { n $4; order xyz; }
DICT
}

# parallelRun DIR NPROCS: decomposePar and the solver on NPROCS ranks
parallelRun()
{
    (cd "$1" && rm -rf processor* && runApplication decomposePar \
        && timeout 300 mpirun -np "$2" --oversubscribe vhSPHFoam -parallel \
            > log.vhSPHFoam 2>&1) \
        || { fail "parallel run in $1 (see its log.*)"; return 1; }
}

lastTime() { (cd "$1" && ls -d [0-9]* | sort -g | tail -1); }
steps() { grep -c '^Time = ' "$1/log.vhSPHFoam"; }

# same NAME SERIAL PARALLEL: the figures of compareClouds at the last time
same()
{
    local name="$1" s="$2" p="$3" t figs
    t=$(lastTime "$s")
    figs=$(/usr/bin/python3 "$compare" "$s" "$p" "$t") || { fail "$name: compare"; return 1; }
    read -r ns np dup miss dx du drho dmass <<< "$figs"
    local ss=$(steps "$s") sp=$(steps "$p")
    if [ "$ss" = "$sp" ] && [ "$ns" = "$np" ] && [ "$dup" = 0 ] && [ "$miss" = 0 ] \
        && /usr/bin/python3 -c "import sys; sys.exit(not ($dx == 0 and $du == 0 and $drho == 0 and $dmass < 1e-14))"
    then
        pass "$name: bit for bit, $ss steps in both, $np particles, none lost or twice; at t = $t max |dx|/L $dx, max |dU|/Umax $du, max |drho|/rho $drho, mass $dmass"
    else
        fail "$name: steps $ss/$sp, particles $ns/$np, twice $dup, lost $miss, |dx|/L $dx, |dU|/Umax $du, |drho|/rho $drho, mass $dmass (bit for bit expected)"
    fi
}

# 1. The same answer -------------------------------------------------------

# The wet dam, 2 ranks (simple) and 3 (hierarchical), about 200 steps
s="$runDir/wet/serial"
prepare "$s" circularDamWet 0.1 1.9 0.95 || exit 1
for np in 2 3
do
    p="$runDir/wet/np$np"
    rm -rf "$p"; cp -r "$s" "$p"
    [ $np = 2 ] && decomposition "$p" 2 simple "(2 1 1)"
    [ $np = 3 ] && decomposition "$p" 3 hierarchical "(3 1 1)"
    parallelRun "$p" $np
done
(cd "$s" && runApplication vhSPHFoam) || fail "serial wet dam"
same "wet dam (mirror circle), 2 ranks, simple" "$s" "$runDir/wet/np2"
same "wet dam (mirror circle), 3 ranks, hierarchical" "$s" "$runDir/wet/np3"
# ... with the lists kept over steps on the ranks as in serial: most steps
# filtered from kept lists (the ranks test the largest move over all
# ranks; serial runs also the moves relative to each other, so they build
# as often or less)
lists() { sed -n 's/^Neighbour lists built \([0-9]*\) times in \([0-9]*\) updates.*/\1 \2/p' "$1/log.vhSPHFoam" | awk '{b += $1; u += $2} END {print b + 0, u + 0}'; }
read -r bs us <<< "$(lists "$s")"
for np in 2 3
do
    read -r bp up <<< "$(lists "$runDir/wet/np$np")"
    if [ "$up" = "$us" ] && [ "$bp" -gt 0 ] && [ "$bs" -le "$bp" ] && [ $((2*bp)) -lt "$up" ]
    then
        pass "wet dam, $np ranks: neighbour lists kept over steps, built $bp times in $up updates (serial $bs in $us)"
    else
        fail "wet dam, $np ranks: lists built $bp times in $up updates, serial $bs in $us (kept lists expected: fewer than half the updates, serial no more)"
    fi
done

# The dry dam on 3 ranks to t = 0.6 s: h grows tenfold, most of the domain
# is empty at the start
s="$runDir/dry/serial"
prepare "$s" circularDamDry 0.025 0.6 0.3 || exit 1
p="$runDir/dry/np3"; rm -rf "$p"; cp -r "$s" "$p"
decomposition "$p" 3 simple "(3 1 1)"
parallelRun "$p" 3
(cd "$s" && runApplication vhSPHFoam) || fail "serial dry dam"
same "dry dam, 3 ranks" "$s" "$p"

# The periodic strip with a flow across its periodic sides, 4 ranks along x
s="$runDir/strip/serial"
prepare "$s" damBreak1D 0.02 0.6 0.05 \
    "system/sphSetParticlesDict:regions/dam/U=(0 0.5 0)" || exit 1
p="$runDir/strip/np4"; rm -rf "$p"; cp -r "$s" "$p"
decomposition "$p" 4 simple "(4 1 1)"
parallelRun "$p" 4
(cd "$s" && runApplication vhSPHFoam) || fail "serial strip"
same "periodic strip with flow across the periodic sides, 4 ranks" "$s" "$p"
migrated=$(sed -n 's/.*particles migrated \([0-9]*\).*/\1/p' "$p/log.vhSPHFoam" | awk '{s += $1} END {print s + 0}')
[ "${migrated:-0}" -gt 0 ] \
    && pass "strip: $migrated particles moved between ranks (across processor and periodic boundaries) with the serial answer" \
    || fail "strip: no particle migrated"

# 2. Balance: the largest rank's share at every write, on 2 and 4 ranks
p2="$runDir/strip/np2"; rm -rf "$p2"; cp -r "$s" "$p2"
rm -rf "$p2"/[1-9]* "$p2"/0.[0-9]* "$p2"/log.vhSPHFoam
decomposition "$p2" 2 simple "(2 1 1)"
parallelRun "$p2" 2
for p in "$p2" "$runDir/strip/np4"
do
    worst=$(sed -n 's/.*largest share over the mean \([0-9.e+-]*\),.*/\1/p' "$p/log.vhSPHFoam" | sort -g | tail -1)
    nw=$(grep -c "largest share over the mean" "$p/log.vhSPHFoam")
    /usr/bin/python3 -c "import sys; sys.exit(not ($worst <= 1.2))" \
        && pass "balance, strip decomposed along x on $(basename $p | tr -d np) ranks: largest share over the mean at most $worst at $nw writes (target 1.2)" \
        || fail "balance on $(basename $p): largest share $worst"
done

# A Newtonian viscosity: the corrected gradients and stresses of the halo
s="$runDir/viscous/serial"
prepare "$s" circularDamWet 0.1 0.2 0.1 \
    "constant/sphProperties:dissipation={ type newtonian; nu 0.01; }" || exit 1
p="$runDir/viscous/np3"; rm -rf "$p"; cp -r "$s" "$p"
decomposition "$p" 3 simple "(1 3 1)"
parallelRun "$p" 3
(cd "$s" && runApplication vhSPHFoam) || fail "serial viscous"
same "Newtonian viscosity (dissipative potential), 3 ranks" "$s" "$p"

# 3. A parallel restart: from the first write, against the run through ----
p="$runDir/wet/np3"
r="$runDir/wet/restart"
rm -rf "$r"; cp -r "$p" "$r"
t2=$(lastTime "$runDir/wet/serial")
for d in "$r"/processor*
do
    rm -rf "$d/$t2"
done
setEntry "$r/system/controlDict" startFrom latestTime
(cd "$r" && timeout 300 mpirun -np 3 --oversubscribe vhSPHFoam -parallel > log.restart 2>&1) \
    || fail "parallel restart run"
/usr/bin/python3 - "$p" "$r" "$t2" "$VHSPH_TOP" <<'PY'
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(sys.argv[4], "tutorials", "shallowWater", "scripts"))
import vhsphcase
a_dir, b_dir, t = sys.argv[1:4]
worst = 0.0
n = 0
fields = ["U", "acceleration", "rho", "densityRate", "densityRateOld", "smoothingLength", "p", "mass"]
for proc in sorted(d for d in os.listdir(a_dir) if d.startswith("processor")):
    A = vhsphcase.Case(os.path.join(a_dir, proc), "water").cloud(t)
    B = vhsphcase.Case(os.path.join(b_dir, proc), "water").cloud(t)
    ia, ib = np.argsort(A["origId"]), np.argsort(B["origId"])
    if not np.array_equal(A["origId"][ia], B["origId"][ib]):
        print("FAIL 40-parallel: restart: processor %s holds other particles" % proc)
        sys.exit(0)
    n += len(ia)
    for k in ["positions"] + fields:
        if len(ia):
            worst = max(worst, np.abs(A[k][ia] - B[k][ib]).max())
ok = worst == 0.0 and n > 0
print("%s 40-parallel: parallel restart from t = 0.95 on 3 ranks bit-exact at t = %s against the run through (%d particles, positions and %d fields, largest difference %g)"
      % ("PASS" if ok else "FAIL", t, n, len(fields), worst))
PY
grep -q "Restart from the written state at time 0.95" "$r/log.restart" \
    || fail "restart: did not restart from 0.95"

# 4. A fault on one rank ----------------------------------------------------
fc="$runDir/fault"
prepare "$fc" damBreak1DLine 0.02 0.2 0.1 \
    "system/controlDict:adjustTimeStep=no" "system/controlDict:deltaT=0.001" \
    "constant/sphProperties:checks={ unstableDeltaT warn; }" || exit 1
/usr/bin/python3 - "$fc/0/lagrangian/water/U" "$VHSPH_TOP" <<'PY'
import sys
sys.path.insert(0, sys.argv[2] + "/tutorials/shallowWater/scripts")
import vhsphcase
path = sys.argv[1]
U = vhsphcase.read_field(path).reshape(-1, 3)
text = open(path).read()
head = text[:text.index("// * * * *")]
lines = ["(%r %r %r)" % tuple(u) for u in U]
lines[80] = "(500 0 0)"      # computed by the second of two ranks
open(path, "w").write(head + "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n%d\n(\n%s\n)\n" % (len(U), "\n".join(lines)))
PY
decomposition "$fc" 2 simple "(2 1 1)"
(cd "$fc" && runApplication decomposePar \
    && timeout 120 mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.vhSPHFoam 2>&1)
rc=$?
# (the ranks' outputs interleave: no anchors)
nMsg=$(grep -c "\[[01]\] Particle 80 at .* left the background mesh" "$fc/log.vhSPHFoam")
written=$(sed -n 's/.*Wrote the state before the fault at time \([0-9.e+-]*\).*/\1/p' "$fc/log.vhSPHFoam" | head -1)
if [ $rc -ne 0 ] && [ $rc -ne 124 ] && [ "$nMsg" -eq 2 ] && [ -n "$written" ] \
    && [ -d "$fc/processor0/$written/lagrangian/water" ] && [ -d "$fc/processor1/$written" ]
then
    pass "a particle leaving the mesh on one rank stops both ranks (exit $rc), each with the message naming particle 80, after the state before it (t = $written) is written in every processor directory"
else
    fail "fault on one rank: exit $rc, messages $nMsg, written '$written' (see $fc/log.vhSPHFoam)"
fi

# A cloud copied without its uniform/lagrangian/water/cloudProperties (which
# says "geometry positions"): decomposePar then looks for barycentric
# coordinates, finds none and writes no particles; the solver's error says
# where to look
nc="$runDir/noCloudProperties"
rm -rf "$nc"; mkdir -p "$nc" && cp -r "$fc"/system "$fc"/constant "$fc"/0 "$nc"/ && rm -rf "$nc"/0/uniform
(cd "$nc" && runApplication decomposePar \
    && timeout 120 mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.vhSPHFoam 2>&1)
rc=$?
if [ $rc -ne 0 ] && [ $rc -ne 124 ] && grep -q "has no particles" "$nc/log.vhSPHFoam" \
    && grep -q "uniform/lagrangian/water/cloudProperties" "$nc/log.vhSPHFoam"
then
    pass "a cloud decomposed without its cloudProperties (no particles on any processor): exit $rc, the error names uniform/lagrangian/water/cloudProperties"
else
    fail "cloud without cloudProperties: exit $rc (see $nc/log.vhSPHFoam)"
fi

# 5. reconstructPar and foamToVTK --------------------------------------------
p="$runDir/wet/np2"
s="$runDir/wet/serial"
t=$(lastTime "$s")
(cd "$p" && runApplication reconstructPar -time "$t" && runApplication foamToVTK -time "$t") \
    || fail "reconstructPar/foamToVTK"
figs=$(/usr/bin/python3 "$compare" "$s" "$p" "$t" --reconstructed)
read -r ns np dup miss dx du drho dmass <<< "$figs"
vtp=$(ls "$p"/VTK/lagrangian/water/*_*.vtp 2>/dev/null | tail -1)
nvtk=$(grep -o "NumberOfPoints=.[0-9]*" "$vtp" 2>/dev/null | head -1 | tr -dc 0-9)
if [ "$np" = "$ns" ] && [ "$dup" = 0 ] && [ "$miss" = 0 ] && [ "${nvtk:-0}" = "$ns" ] \
    && /usr/bin/python3 -c "import sys; sys.exit(not ($dx == 0 and $du == 0 and $drho == 0))"
then
    pass "reconstructPar gives back the $np particles with the serial answer bit for bit (exactPositions; |dx|/L $dx, |dU|/Umax $du) and foamToVTK writes them ($nvtk points)"
else
    fail "reconstructPar: particles $np of $ns, twice $dup, lost $miss, |dx|/L $dx, VTK points '$nvtk'"
fi

# 7. The fields on the mesh, reconstructed, against the serial ones
/usr/bin/python3 - "$s/$t/depth" "$p/$t/depth" "$VHSPH_TOP" <<'PY'
import sys
import numpy as np
sys.path.insert(0, sys.argv[3] + "/tutorials/shallowWater/scripts")
import vhsphcase
a = vhsphcase.read_internal_field(sys.argv[1])
b = vhsphcase.read_internal_field(sys.argv[2])
ok = a is not None and b is not None and a.shape == b.shape and np.abs(a - b).max() < 1e-10
d = np.abs(a - b).max() if ok or (a is not None and b is not None and a.shape == b.shape) else float("nan")
print("%s 40-parallel: depth on the mesh, written by 2 processors and reconstructed, against the serial one: %d cells, max difference %.3e m"
      % ("PASS" if ok else "FAIL", len(a) if a is not None else 0, d))
PY

# 6. stopAt writeNow, and a time only some processors hold ------------------
w="$runDir/writeNow"
rm -rf "$w"; cp -r "$runDir/wet/serial" "$w"
rm -rf "$w"/[1-9]* "$w"/0.[0-9]* "$w"/log.vhSPHFoam
setEntry "$w/system/controlDict" endTime 100
setEntry "$w/system/controlDict" writeInterval 50
decomposition "$w" 2 simple "(2 1 1)"
(cd "$w" && runApplication decomposePar) || fail "writeNow: decomposePar"
# OpenFOAM takes a file as modified when it is newer than
# fileModificationSkew (10 s) past the time it was read: date it back first
touch -d '-1 minute' "$w/system/controlDict"
(cd "$w" && exec mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.vhSPHFoam 2>&1) &
pid=$!          # mpirun itself
waitSteps()
{
    local k
    for k in $(seq 1 120)
    do
        [ "$(grep -c '^Time = ' "$w/log.vhSPHFoam" 2>/dev/null)" -ge "$1" ] && return 0
        sleep 0.5
    done
}
# SIGUSR1 (writeNowSignal) to mpirun, which forwards it: a write, and on
waitSteps 30
kill -USR1 $pid 2>/dev/null
for k in $(seq 1 40)
do
    tUsr0=$(lastTime "$w/processor0"); tUsr1=$(lastTime "$w/processor1")
    [ "$tUsr0" != 0 ] && [ "$tUsr0" = "$tUsr1" ] && break
    sleep 0.5
done
if [ "$tUsr0" = "$tUsr1" ] && [ "$tUsr0" != 0 ] && kill -0 $pid 2>/dev/null
then
    pass "SIGUSR1 to mpirun (writeNowSignal): both processors wrote t = $tUsr0 and the run went on"
else
    fail "SIGUSR1: last times '$tUsr0' and '$tUsr1'"
fi
setEntry "$w/system/controlDict" stopAt writeNow
wait $pid
rc=$?
t0=$(lastTime "$w/processor0"); t1=$(lastTime "$w/processor1")
if [ $rc -eq 0 ] && [ "$t0" = "$t1" ] && [ "$t0" != 0 ] && [ -s "$w/processor0/$t0/uniform/vhSPHState" ]
then
    pass "stopAt writeNow set during a parallel run: exit 0, both processors wrote t = $t0"
else
    fail "stopAt writeNow: exit $rc, last times '$t0' and '$t1'"
fi
# the remains of an interrupted write: a later time in processor0 only
fake=$(/usr/bin/python3 -c "print(float('$t0') + 0.01)")
cp -r "$w/processor0/$t0" "$w/processor0/$fake"
setEntry "$w/system/controlDict" stopAt endTime
setEntry "$w/system/controlDict" startFrom latestTime
setEntry "$w/system/controlDict" endTime "$(/usr/bin/python3 -c "print(float('$t0') + 0.05)")"
(cd "$w" && timeout 300 mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.restart 2>&1)
rc=$?
if [ $rc -eq 0 ] && grep -q "an interrupted write" "$w/log.restart" \
    && grep -q "Restart from the written state at time $t0" "$w/log.restart" \
    && [ ! -d "$w/processor0/$fake" ]
then
    pass "a time only one processor holds (t = $fake) is removed at the start, and the run goes on from t = $t0 that all hold"
else
    fail "interrupted parallel write: exit $rc (see $w/log.restart)"
fi
# One write time, one directory: writing every step at irregular times
# after t = 1 (OpenFOAM raises the time precision), controlDict modified
# three times during the run, then stopAt writeNow (as tests/21-stops)
n="$runDir/names"
rm -rf "$n"; cp -r "$runDir/wet/serial" "$n"
rm -rf "$n"/[1-9]* "$n"/0.[0-9]* "$n"/log.* "$n"/processor*
mv "$n/0" "$n/1"
setEntry "$n/system/controlDict" startTime 1
setEntry "$n/system/controlDict" endTime 100
setEntry "$n/system/controlDict" maxDeltaT 1
setEntry "$n/system/controlDict" writeControl timeStep
setEntry "$n/system/controlDict" writeInterval 1
setEntry "$n/system/controlDict" OptimisationSwitches/fileModificationSkew 0
decomposition "$n" 2 simple "(2 1 1)"
(cd "$n" && runApplication decomposePar) || fail "names: decomposePar"
(cd "$n" && exec mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.vhSPHFoam 2>&1) &
pid=$!
# waitTimes N: until processor0 holds N written times (or the run ended, or
# 300 s): the edits come between writes however loaded the machine is
waitTimes()
{
    local k=0
    while [ "$(cd "$n/processor0" 2>/dev/null && ls -d [0-9]* 2>/dev/null | wc -l)" -lt "$1" ] \
        && kill -0 $pid 2> /dev/null && [ $k -lt 1500 ]
    do
        sleep 0.2; k=$((k + 1))
    done
}
w=1
for maxCo in 0.29 0.3 0.29
do
    w=$((w + 3)); waitTimes $w
    setEntry "$n/system/controlDict" maxCo $maxCo
done
waitTimes 13
setEntry "$n/system/controlDict" stopAt writeNow
wait $pid
rc=$?
nTimes=$(cd "$n/processor0" && ls -d [0-9]* | wc -l)
nRaised=$(grep -c "Increased the timePrecision" "$n/log.vhSPHFoam")
orphans=$(cd "$n" && for d in processor*/[0-9]*; do [ -e "$d/lagrangian" ] || [ -e "$d/uniform/vhSPHState" ] || echo "$d"; done)
if [ $rc -eq 0 ] && [ "$nTimes" -gt 10 ] && [ "$nRaised" -gt 0 ] && [ -z "$orphans" ]
then
    pass "2 ranks, controlDict modified 4 times during a run writing at irregular times ($nRaised precision raises): each of the $nTimes times in each processor directory holds its written state"
else
    fail "one write time, one directory in parallel: exit $rc, $nTimes times, $nRaised raises, directories without the state: $(echo $orphans)"
fi
