#!/bin/bash
# Bed friction (constant/sphProperties friction; sphFriction), against exact
# solutions, in a box 0.5 x 0.5 m periodic in x and y, depth 0.1 m, dx 0.05
# (100 particles, hRatio 1.2: at 1.3 the square lattice is unstable, see the
# README), where the flow stays uniform and du/dt = -k|u|u + g S exactly:
#   1. decay on a flat bed from u0 = (0.6 0.8) m/s over 2 s, Manning n 0.03
#      (k|u0| t = 4.4), Chezy C 20, and n from a raster linear in y (each row
#      its own n): |u| against u0/(1 + k|u0| t) at every write and particle,
#      the direction kept; with fixed steps dt = 0.02, 0.01, 0.005 the
#      exact-decay splitting is exact here (the Hamiltonian part is zero), so
#      the error is round-off at every dt, not an order; and a film 1e-4 m
#      deep at dt 0.02, where k|u0|dt = 38
#   2. uniform flow from rest down a plane slope S = 0.04 (plane bed, force
#      g S; the periodic images see the same gradient), Manning n 0.06:
#      u(t) = u_inf tanh(t/T), u_inf = d^(2/3) S^(1/2)/n = 0.718 m/s,
#      T = 1.83 s; the error at t = 2 s with dt = 0.02, 0.01, 0.005 and its
#      observed order (the splitting's, 2), and the velocity at 12 s against
#      Manning's u_inf
#   3. the energy budget of the 1-D dam break (damBreak1D, dx 0.04, 0.65 s)
#      onto a dry bed, with Manning n 0.03 and without: energy + dissipated
#      (which holds the friction work) closes to the level it does without
#      friction; the friction work is a real part of the energy; the time
#      step does not fall (steps with friction <= steps without)
#   4. the slope case on 2 ranks: the friction work and velocity of the
#      serial run
#   5. no friction section and "friction { type none; }" give the same
#      result, bit for bit
#   6. a restart with friction continues bit for bit
. "$(dirname "$0")/lib.sh" "$1"

if [ "$(id -u)" -eq 0 ]
then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
export OMP_NUM_THREADS=1

fr="$VHSPH_TOP/tests/scripts/friction.py"

# box DIR "U" "FRICTION" [BED]: the periodic box, set up (blockMesh,
# sphSetParticles), to endTime 2, a write each 0.5 s; $boxHook DIR (if set)
# runs before the set-up; the depth is $boxDepth (0.1 if unset)
box()
{
    local d="$1"
    newCase shallowWater/damBreak1D "$d"
    rm -f "$d/constant/sphWalls" "$d"/*.py
    sed -i 's/(-0\.1 0 /(0 0 /g; s/(12 0 /(0.5 0 /g; s/(12 1 /(0.5 0.5 /g; s/(-0\.1 1 /(0 0.5 /g; s/(121 10 1)/(5 5 1)/' \
        "$d/system/blockMeshDict"
    setEntry "$d/system/sphSetParticlesDict" dx 0.05
    setEntry "$d/system/sphSetParticlesDict" regions \
        "{ water { type box; min (0 0 0); max (0.5 0.5 0); depth ${boxDepth:-0.1}; U $2; } }"
    setEntry "$d/constant/sphProperties" hRatio 1.2
    setEntry "$d/constant/sphProperties" periodic "{ x (0 0.5); y (0 0.5); }"
    [ -n "$3" ] && foamDictionary -entry friction -add "$3" "$d/constant/sphProperties" > /dev/null
    [ -n "$4" ] && foamDictionary -entry bed -add "$4" "$d/constant/sphProperties" > /dev/null
    setEntry "$d/system/controlDict" functions "{}"
    setEntry "$d/system/controlDict" endTime 2
    setEntry "$d/system/controlDict" writeInterval 0.5
    setEntry "$d/system/controlDict" writePrecision 17
    [ -n "$boxHook" ] && $boxHook "$d"
    (cd "$d" && runApplication blockMesh && runApplication sphSetParticles) \
        || { fail "set-up of $d"; return 1; }
}

# fixedStep DIR DT: fixed time steps
fixedStep()
{
    setEntry "$1/system/controlDict" adjustTimeStep no
    setEntry "$1/system/controlDict" deltaT "$2"
    setEntry "$1/system/controlDict" maxCo 1
}

# value KEY OUTPUT: the figure after "KEY " in friction.py's output
value() { sed -n "s/^$1 //p" <<< "$2" | tail -1; }

# 1. Decay on a flat bed ------------------------------------------------------
u0="(0.6 0.8 0)"
declare -A coeff=([manning]=0.03 [chezy]=20)
for law in manning chezy
do
    key=n; [ $law = chezy ] && key=C
    c="$runDir/decay/$law"
    box "$c" "$u0" "{ type $law; $key ${coeff[$law]}; }" || continue
    (cd "$c" && runApplication vhSPHFoam) || { fail "decay run $law"; continue; }
    out=$(/usr/bin/python3 "$fr" decay "$c" $law ${coeff[$law]})
    e=$(value relError "$out"); a=$(value angle "$out"); s=$(value depthSpread "$out")
    ok=$(/usr/bin/python3 -c "print(int($e < 1e-11 and $a < 1e-12 and $s < 1e-12))")
    msg="$law $key ${coeff[$law]}: |u| against u0/(1 + k|u0|t) over $(value writes "$out") writes, largest relative error $e, direction $a, depth spread $s (bars 1e-11, 1e-12, 1e-12)"
    [ "$ok" = 1 ] && pass "$msg" || fail "$msg"
done

# Manning's n from a raster, n = 0.02 + 0.04 y (ESRI ASCII, nodes every
# 0.1 m over the box): each row of particles its own n.  The rows then slide
# past each other and the pressure couples them (the error grows as t^3), so
# only 5 steps of 0.02 s, against the spread of the rows' exact speeds
nRaster()
{
    /usr/bin/python3 - "$1/constant/n.asc" <<'PY'
import sys
nx, ny, dx = 7, 7, 0.1
with open(sys.argv[1], "w") as f:
    f.write("ncols %d\nnrows %d\nxllcenter -0.1\nyllcenter -0.1\ncellsize %g\n" % (nx, ny, dx))
    for j in reversed(range(ny)):
        y = -0.1 + j*dx
        f.write(" ".join("%.17g" % (0.02 + 0.04*y) for i in range(nx)) + "\n")
PY
}
c="$runDir/decay/raster"
boxHook=nRaster box "$c" "(1 0 0)" "{ type manning; n { type raster; file \"constant/n.asc\"; } }" \
    && fixedStep "$c" 0.02 && setEntry "$c/system/controlDict" endTime 0.1 \
    && setEntry "$c/system/controlDict" writeInterval 0.02 \
    && (cd "$c" && runApplication vhSPHFoam)
if [ $? -eq 0 ]
then
    out=$(/usr/bin/python3 "$fr" decay "$c" manning "y:0.02:0.04")
    e=$(value relError "$out"); eu=$(value uniformRelError "$out")
    ok=$(/usr/bin/python3 -c "print(int($e < 2e-4 and $eu > 20*$e))")
    grep -q "n from the raster" "$c/log.vhSPHFoam" || ok=0
    msg="Manning n = 0.02 + 0.04 y from a raster, 5 steps of 0.02 s: each particle's |u| against the exact decay of its own n within $e (bar 2e-4), against that of the mean n $eu (bar: 20 times more)"
    [ "$ok" = 1 ] && pass "$msg" || fail "$msg"
else
    fail "decay run with a raster n"
fi

# The error with fixed steps: round-off at every dt
errs=()
for dt in 0.02 0.01 0.005
do
    c="$runDir/decayDt/dt$dt"
    box "$c" "$u0" "{ type manning; n 0.03; }" || continue
    fixedStep "$c" $dt
    (cd "$c" && runApplication vhSPHFoam) || { fail "decay run dt $dt"; continue; }
    errs+=("$(value relError "$(/usr/bin/python3 "$fr" decay "$c" manning 0.03)")")
done
ok=$(/usr/bin/python3 -c "e=[${errs[0]:-1},${errs[1]:-1},${errs[2]:-1}]; print(int(len(e) == 3 and max(e) < 1e-11))")
msg="decay with fixed dt 0.02, 0.01, 0.005: relative errors ${errs[*]} (round-off at every dt: the split decay is exact for uniform flow; bar 1e-11)"
[ "$ok" = 1 ] && pass "$msg" || fail "$msg"

# A thin film, depth 1e-4 m, at the CFL step: k|u0| dt = 38 in the first
# step (an explicit friction would need k|u| dt < 1), still exact
c="$runDir/decayDt/film"
boxDepth=1e-4 box "$c" "$u0" "{ type manning; n 0.03; }" \
    && fixedStep "$c" 0.02 && (cd "$c" && runApplication vhSPHFoam)
if [ $? -eq 0 ]
then
    out=$(/usr/bin/python3 "$fr" decay "$c" manning 0.03)
    e=$(value relError "$out")
    kudt=$(/usr/bin/python3 -c "print('%.3g' % (9.81*0.03**2/1e-4**(4/3.)*1.0*0.02))")
    ok=$(/usr/bin/python3 -c "print(int($e < 1e-11))")
    msg="thin film (depth 1e-4 m, dt 0.02, k|u0|dt = $kudt): relative error $e of |u| (bar 1e-11)"
    [ "$ok" = 1 ] && pass "$msg" || fail "$msg"
else
    fail "thin-film decay run"
fi

# 2. Uniform flow down a slope ------------------------------------------------
slopeCase()
{
    box "$1" "(0 0 0)" "{ type manning; n 0.06; }" "{ type plane; gradient (-0.04 0 0); }" || return 1
    setEntry "$1/system/controlDict" endTime "$2"
    setEntry "$1/system/controlDict" writeInterval "$3"
}
errs=()
for dt in 0.02 0.01 0.005
do
    c="$runDir/slope/dt$dt"
    slopeCase "$c" 2 1 || continue
    fixedStep "$c" $dt
    (cd "$c" && runApplication vhSPHFoam) || { fail "slope run dt $dt"; continue; }
    errs+=("$(value lastRelError "$(/usr/bin/python3 "$fr" slope "$c" 0.04 0.06 2)")")
done
out=$(/usr/bin/python3 - "${errs[@]}" <<'PY'
import sys, math
e = [float(x) for x in sys.argv[1:]]
if len(e) < 3:
    print("0 - -"); sys.exit()
p1, p2 = math.log2(e[0]/e[1]), math.log2(e[1]/e[2])
print("%d %.2f %.2f" % (int(1.8 < p1 < 2.2 and 1.8 < p2 < 2.2 and e[0] < 1e-3), p1, p2))
PY
)
read ok p1 p2 <<< "$out"
msg="slope S 0.04, Manning n 0.06, u(2 s) against u_inf tanh(t/T): relative errors ${errs[*]} at dt 0.02, 0.01, 0.005, observed orders $p1 $p2 (bars: 1.8 to 2.2, error at 0.02 below 1e-3)"
[ "$ok" = 1 ] && pass "$msg" || fail "$msg"

c="$runDir/slope/steady"
if slopeCase "$c" 12 1 && (cd "$c" && runApplication vhSPHFoam)
then
    out=$(/usr/bin/python3 "$fr" slope "$c" 0.04 0.06)
    e=$(value lastRelError "$out"); m=$(value maxRelError "$out"); u=$(value uInf "$out")
    ok=$(/usr/bin/python3 -c "print(int($e < 2e-4 and $m < 2e-4))")
    msg="slope, adaptive step (maxCo 0.3), 12 s = 6.6 T: u(12 s) within $e of Manning's u_inf = d^(2/3) S^(1/2)/n = $u m/s, u(t) within $m of u_inf tanh(t/T) at every write (bar 2e-4)"
    [ "$ok" = 1 ] && pass "$msg" || fail "$msg"
else
    fail "steady slope run"
fi

# 4. The slope on 2 ranks: the serial run's friction work and velocity
p="$runDir/slope/parallel"
rm -rf "$p"
cp -r "$c" "$p"
rm -rf "$p"/[1-9]* "$p"/log.vhSPHFoam "$p"/processor*
if (cd "$p" && runApplication decomposePar \
    && timeout 300 mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.vhSPHFoam 2>&1)
then
    out=$(/usr/bin/python3 - "$c/log.vhSPHFoam" "$p/log.vhSPHFoam" <<'PY'
import re, sys
def last(log):
    text = open(log).read()
    w = re.findall(r"of it bed friction\s+(\S+)", text)
    m = re.findall(r"^\s+momentum\s+\((\S+)", text, re.M)
    return float(w[-1]), float(m[-1]), len(w)
ws, ms, ns = last(sys.argv[1])
wp, mp, np_ = last(sys.argv[2])
dw, dm = abs(wp - ws)/ws, abs(mp - ms)/ms
print("%d %.3e %.3e %.10g" % (int(ns == np_ and dw < 1e-10 and dm < 1e-10), dw, dm, ws))
PY
)
    read ok dw dm w <<< "$out"
    grep -q "Processors: particles" "$p/log.vhSPHFoam" || ok=0
    msg="slope on 2 ranks: friction work $w, relative difference from serial $dw, momentum $dm (bar 1e-10)"
    [ "$ok" = 1 ] && pass "$msg" || fail "$msg"
else
    fail "parallel slope run (see $p/log.*)"
fi

# 3. The energy budget of a dam break onto a dry bed --------------------------
dam()
{
    newCase shallowWater/damBreak1D "$1"
    setEntry "$1/system/sphSetParticlesDict" dx 0.04
    setEntry "$1/system/controlDict" endTime "${damEnd:-0.65}"
    setEntry "$1/system/controlDict" functions "{}"
    setEntry "$1/system/controlDict" writePrecision 17
    [ -n "$2" ] && foamDictionary -entry friction -add "$2" "$1/constant/sphProperties" > /dev/null
    solve "$1"
}
dam "$runDir/dam/none" "" && dam "$runDir/dam/manning" "{ type manning; n 0.03; }" \
 && out=$(/usr/bin/python3 - "$runDir/dam/none" "$runDir/dam/manning" "$VHSPH_TOP" <<'PY'
import re, sys, numpy as np
sys.path.insert(0, sys.argv[3] + "/tutorials/shallowWater/scripts")
import vhsphcase
def budget(case):
    text = open(case + "/log.vhSPHFoam").read()
    change = [abs(float(x)) for x in re.findall(r"relative change (\S+)\)", text)]
    w = re.findall(r"of it bed friction\s+(\S+)", text)
    e0 = float(re.search(r"energy \+ dissipated\s+(\S+)", text).group(1))
    dts = [float(x) for x in re.findall(r"^deltaT = (\S+)", text, re.M)]
    return max(change), (float(w[-1]) if w else 0.0), e0, len(dts), min(dts[1:])
cn, wn, e0, sn, dn = budget(sys.argv[1])
cf, wf, _, sf, df = budget(sys.argv[2])
ok = cf <= max(2*cn, 1e-6) and wf > 0.01*e0 and sf <= sn
print("%d %.3e %.3e %.4f %d %d %.3e %.3e" % (int(ok), cn, cf, wf/e0, sn, sf, df, dn))
PY
) || out="0 - - - - - - -"
read ok cn cf wfrac sn sf df dn <<< "$out"
msg="dam break to a dry bed (dx 0.04, 0.65 s), Manning n 0.03: largest |relative change| of energy + dissipated $cf (without friction $cn; bar twice that), friction work $wfrac of the energy (bar 0.01), steps $sf (without friction $sn; bar: no more), smallest step $df (without $dn)"
[ "$ok" = 1 ] && pass "$msg" || fail "$msg"

# 6. A restart with friction: stopped at 0.3 s and continued, the same as
# the run straight through (the friction work is in the written state)
r="$runDir/dam/restart"
damEnd=0.3 dam "$r" "{ type manning; n 0.03; }" \
    && setEntry "$r/system/controlDict" endTime 0.65 \
    && (cd "$r" && runApplication -s second vhSPHFoam)
if [ $? -eq 0 ]
then
    m="$runDir/dam/manning"
    differ=""
    for f in positions U acceleration rho smoothingLength
    do
        cmp -s "$m/0.65/lagrangian/water/$f" "$r/0.65/lagrangian/water/$f" || differ="$differ $f"
    done
    cmp -s <(grep -v '^ *\(name\|index\)' "$m/0.65/uniform/vhSPHState") \
           <(grep -v '^ *\(name\|index\)' "$r/0.65/uniform/vhSPHState") || differ="$differ vhSPHState"
    grep -q "^frictionWork" "$r/0.65/uniform/vhSPHState" || differ="$differ (no frictionWork in the state)"
    grep -q "Restart from the written state at time 0.3" "$r/log.vhSPHFoam.second" || differ="$differ (did not restart)"
    [ -z "$differ" ] && pass "restart with friction at 0.3 s: identical at 0.65 s to the run straight through (fields and state, friction work included)" \
        || fail "restart with friction differs:$differ"
else
    fail "restart run with friction (see $r/log.*)"
fi

# 5. friction none: the same as no friction entry, bit for bit ---------------
c="$runDir/dam/typeNone"
dam "$c" "{ type none; }" \
 && if diff -q "$runDir/dam/none/0.65/lagrangian/water/positions" "$c/0.65/lagrangian/water/positions" > /dev/null \
     && diff -q "$runDir/dam/none/0.65/lagrangian/water/U" "$c/0.65/lagrangian/water/U" > /dev/null \
     && ! grep -q "bed friction" "$c/log.vhSPHFoam"
    then
        pass "friction { type none; }: positions and velocities at 0.65 s identical to a case without the entry, no friction line in the log"
    else
        fail "friction { type none; } differs from no friction entry"
    fi
