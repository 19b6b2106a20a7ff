#!/bin/bash
# Guards during the run: a particle behind a wall, a particle leaving the
# mesh, a time step that collapses, a density that does not converge,
# non-finite values; each
# found the step it happens, reported with the particle's id and position,
# ending the run with a write of the state before it (or a warning when the
# checks dictionary says so); and the memory check at the start
. "$(dirname "$0")/lib.sh" "$1"

base="$runDir/base"
newCase shallowWater/damBreak1DLine "$base"
setEntry "$base/system/sphSetParticlesDict" dx 0.02
setEntry "$base/system/controlDict" endTime 0.2
setEntry "$base/system/controlDict" writeInterval 0.1
(cd "$base" && runApplication blockMesh && runApplication sphSetParticles) || { fail "set-up"; exit 1; }

# copyOf NAME: a copy of the base case with its initial cloud
copyOf()
{
    rm -rf "$runDir/$1"
    cp -r "$base" "$runDir/$1"
    rm -f "$runDir/$1"/log.*
    echo "$runDir/$1"
}

# setU CASE INDEX "(ux uy uz)": the velocity of one particle
setU()
{
    /usr/bin/python3 - "$1/0/lagrangian/water/U" "$2" "$3" "$VHSPH_TOP" <<'PY'
import sys
sys.path.insert(0, sys.argv[4] + "/tutorials/shallowWater/scripts")
import vhsphcase
path, idx, val = sys.argv[1], int(sys.argv[2]), sys.argv[3]
U = vhsphcase.read_field(path).reshape(-1, 3)
text = open(path).read()
head = text[:text.index("// * * * *")]
body = "\n".join("(%r %r %r)" % tuple(u) for u in U)
lines = body.split("\n")
lines[idx] = val
open(path, "w").write(head + "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n%d\n(\n%s\n)\n" % (len(U), "\n".join(lines)))
PY
}

# expectFault CASE LABEL PATTERN: the run fails with PATTERN in its message,
# naming a particle, and leaves the state before the fault as a time
# directory
expectFault()
{
    local c="$1" label="$2" pattern="$3" rc
    (cd "$c" && timeout 60 vhSPHFoam > log.vhSPHFoam 2>&1)
    rc=$?
    local last=$(cd "$c" && ls -d [0-9]* | sort -g | tail -1)
    if [ $rc -ne 0 ] && grep -q "FOAM FATAL" "$c/log.vhSPHFoam" \
        && grep -q -E "$pattern" "$c/log.vhSPHFoam" \
        && grep -q "Wrote the state before the fault at time $last" "$c/log.vhSPHFoam" \
        && [ -s "$c/$last/lagrangian/water/positions" ] && [ "$last" != 0 ]
    then
        pass "$label: fatal the step it happens, state before it written at t = $last"
    elif [ $rc -ne 0 ] && grep -q "FOAM FATAL" "$c/log.vhSPHFoam" \
        && grep -q -E "$pattern" "$c/log.vhSPHFoam" \
        && grep -q "The state before the fault is the start, time $last, already written" "$c/log.vhSPHFoam"
    then
        pass "$label: fatal in the first step, which started from the written t = $last"
    else
        fail "$label: exit $rc, last time $last (see $c/log.vhSPHFoam)"
    fi
}

# 1. A particle thrown at a gamma wall without its barrier
c=$(copyOf wallCrossing)
sed -i 's/type    symmetryPlane;/type    plane;/' "$c/constant/sphWalls"
setEntry "$c/constant/sphProperties" wallBarrier 0
setU "$c" 0 "(-40 0 0)"
expectFault "$c" "wall crossing" "particle\(s\) behind wall 'back'.*particle 0 at \("

# 2. The same as a warning: the run goes on and counts the crossings
c=$(copyOf wallCrossingWarn)
sed -i 's/type    symmetryPlane;/type    plane;/' "$c/constant/sphWalls"
setEntry "$c/constant/sphProperties" wallBarrier 0
setEntry "$c/constant/sphProperties" checks "{ wallCrossing warn; }"
setU "$c" 0 "(-8 0 0)"
(cd "$c" && timeout 60 vhSPHFoam > log.vhSPHFoam 2>&1)
rc=$?
crossings=$(grep "wall crossings" "$c/log.vhSPHFoam" | tail -1 | awk '{print $3}')
if [ $rc -eq 0 ] && grep -q "were behind a gamma wall.*put back" "$c/log.vhSPHFoam" && [ "${crossings:-0}" -gt 0 ]
then
    pass "wallCrossing warn: the run goes on, the particle put back and the crossings counted at the writes ($crossings)"
else
    fail "wallCrossing warn: exit $rc, crossings '$crossings'"
fi

# 3. A particle leaving the background mesh (a fixed time step, so the CFL
# does not stop it first)
c=$(copyOf outsideMesh)
setEntry "$c/system/controlDict" adjustTimeStep no
setEntry "$c/system/controlDict" deltaT 0.001
setEntry "$c/constant/sphProperties" checks "{ unstableDeltaT warn; }"
setU "$c" 50 "(2000 0 0)"
expectFault "$c" "particle outside the mesh" "Particle 50 at \(.*left the background mesh"

# 3b. The state before a fault is each particle's own, however the step
# stored the particles: re-sorted at every step (reorderInterval 1), the
# fast particle that passed all others in the first step moves to the end
# at the start of the second, which it leaves the mesh in.  Written by id,
# the state at t = 0.001 is that of the run that never re-sorts (before
# 2026-12-22 the positions went to the particles by place: 50 of them got
# their neighbour's)
for ri in 0 1
do
    c=$(copyOf outsideOrder$ri)
    setEntry "$c/system/controlDict" adjustTimeStep no
    setEntry "$c/system/controlDict" deltaT 0.001
    setEntry "$c/constant/sphProperties" checks "{ unstableDeltaT warn; }"
    setEntry "$c/constant/sphProperties" reorderInterval $ri
    setU "$c" 50 "(6000 0 0)"
    (cd "$c" && timeout 60 vhSPHFoam > log.vhSPHFoam 2>&1)
done
figs=$(/usr/bin/python3 - "$runDir/outsideOrder0" "$runDir/outsideOrder1" "$VHSPH_TOP" <<'PY'
import sys, os
import numpy as np
sys.path.insert(0, sys.argv[3] + "/tutorials/shallowWater/scripts")
import vhsphcase
out = []
for path in sys.argv[1:3]:
    case = vhsphcase.Case(path)
    t = [d for d in case.times() if d != "0"]
    if not t or "Wrote the state before the fault at time " + t[-1] not in open(os.path.join(path, "log.vhSPHFoam")).read():
        print("none"); sys.exit(0)
    c = case.cloud(t[-1], ["origId", "U"])
    order = np.argsort(np.asarray(c["origId"]))
    out.append((t[-1], np.asarray(c["positions"])[order], np.asarray(c["U"]).reshape(-1, 3)[order]))
(t0, x0, u0), (t1, x1, u1) = out
if t0 != t1 or x0.shape != x1.shape:
    print("times %s %s, particles %d %d" % (t0, t1, len(x0), len(x1))); sys.exit(0)
nx = int((np.abs(x0 - x1).max(axis=1) > 0).sum())
nu = int((np.abs(u0 - u1).max(axis=1) > 0).sum())
print(t0, len(x0), nx, nu)
PY
)
read -r tf nf nx nu <<< "$figs"
if [ "$nx" = 0 ] && [ "$nu" = 0 ] && grep -q "left the background mesh" "$runDir/outsideOrder1/log.vhSPHFoam"
then
    pass "state before a fault by particle: re-sorted every step or never, the $nf particles written at t = $tf have the same positions and velocities (0 differ)"
else
    fail "state before a fault by particle: $figs (time, particles, positions and velocities that differ between reorderInterval 0 and 1)"
fi

# 4. A time step that collapses (a particle a million times faster)
c=$(copyOf dtCollapse)
setU "$c" 50 "(1e9 0 0)"
expectFault "$c" "collapsing time step" "time step collapsed"

# 5. Density iterations that do not converge, made fatal: a run to 0.1 s,
# then a restart with one iteration allowed and a tolerance it cannot reach
c=$(copyOf density)
setEntry "$c/system/controlDict" endTime 0.1
(cd "$c" && vhSPHFoam > log.first 2>&1) || fail "unconverged density: first run"
setEntry "$c/system/controlDict" endTime 0.2
setEntry "$c/constant/sphProperties" density "{ tolerance 1e-16; maxIterations 1; }"
setEntry "$c/constant/sphProperties" checks "{ densityNotConverged fatal; }"
expectFault "$c" "unconverged density" "did not reach the density tolerance.*particle [0-9]+ at \("

# 6. ... and as the default warning
c=$(copyOf densityWarn)
setEntry "$c/constant/sphProperties" density "{ tolerance 1e-16; maxIterations 1; }"
(cd "$c" && timeout 60 vhSPHFoam > log.vhSPHFoam 2>&1)
rc=$?
[ $rc -eq 0 ] && grep -q "did not reach the density tolerance" "$c/log.vhSPHFoam" \
    && pass "densityNotConverged warns by default and the run goes on" \
    || fail "densityNotConverged warn: exit $rc"

# 7. Non-finite values during the run: a particle thrown at its neighbours
# at 1e200 m/s makes the quadratic artificial viscosity overflow to Inf (a
# fixed time step, so the CFL does not stop it first); before that, the
# finite 1e200 itself must not trip a check or a floating-point trap
c=$(copyOf nonFinite)
setEntry "$c/system/controlDict" adjustTimeStep no
setEntry "$c/system/controlDict" deltaT 0.001
setEntry "$c/constant/sphProperties" dissipation "{ type artificialViscosity; alpha 0.1; beta 1; }"
setEntry "$c/constant/sphProperties" checks "{ unstableDeltaT warn; }"
setU "$c" 50 "(-1e200 0 0)"
expectFault "$c" "non-finite values" "Particle [0-9]+ has a non-finite"

# 8. Memory: the start states what the cloud needs, before it is read, and
# stops cleanly when the address space is too small for it (a cloud of
# about 10^6 particles); the estimated peak is within 20% of the measured
c="$runDir/memory"
newCase shallowWater/circularDamWet "$c"
setEntry "$c/system/sphSetParticlesDict" dx 0.0089
setEntry "$c/system/controlDict" endTime 0.001
(cd "$c" && runApplication blockMesh && runApplication sphSetParticles) || fail "memory set-up"
n=$(sed -n 's/^Wrote \([0-9]*\) particles.*/\1/p' "$c/log.sphSetParticles")
(cd "$c" && ulimit -v 450000 && timeout 120 vhSPHFoam > log.vhSPHFoam 2>&1)
rc=$?
if [ $rc -ne 0 ] && grep -q "Not enough memory for the cloud of $n particles" "$c/log.vhSPHFoam" \
    && ! grep -q "^Reading cloud" "$c/log.vhSPHFoam" \
    && ! ls -d "$c"/0.0* > /dev/null 2>&1
then
    pass "memory: a cloud of $n particles in 0.45 GB of address space stops before it is read: $(grep -o 'needs about [0-9.]* MiB and [0-9.]* MiB' "$c/log.vhSPHFoam")"
else
    fail "memory: exit $rc (see $c/log.vhSPHFoam)"
fi
(cd "$c" && /usr/bin/time -f "%M" -o peak.kB timeout 300 vhSPHFoam > log.peak 2>&1)
est=$(sed -n 's/.*a peak of about \([0-9.]*\) MiB.*/\1/p' "$c/log.peak" | head -1)
peak=$(tail -1 "$c/peak.kB" 2>/dev/null)
if [ -n "$est" ] && [ -n "$peak" ] && awk -v e="$est" -v p="$peak" \
    'BEGIN { r = e/(p/1024); exit !(r > 0.8 && r < 1.2) }'
then
    pass "memory: estimated peak $est MiB for $n particles, measured $((peak/1024)) MiB (within 20%)"
else
    fail "memory: estimated peak '$est' MiB, measured '$peak' kB (see $c/log.peak)"
fi
