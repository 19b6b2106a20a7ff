#!/bin/bash
# Wet and dry (constant/sphProperties density { minH maxH }): the shoreline
# of Thacker's lens in the paraboloid (thackerBasin/basin2D at dx 0.04,
# 1976 particles, half a period, 1.003 s), where the outermost particles are
# light (their mass is their site's depth, 1e-3 m or less) and, next to
# heavier ones, shrink their h far below the spacing (0.002 m against h0 =
# 0.026 m at dx 0.02): alone in their support they carry spurious velocities
# of s0 omega.  A floor minH on h, the same for every particle, holds them at
# a constant h (the Hamiltonian of a constant-h particle):
#   1. minH 0.04 (dx): the largest spurious velocity at most 0.4 of the
#      run without it and below its bar, the depth L1 no larger, particles
#      at the bound, fewer steps (the CFL step is no longer the collapsed
#      particles')
#   2. the energy with particles at the floor: the drift below its bars,
#      second order in dt (maxCo 0.3 and 0.15)
#   3. minH on 2 ranks: the serial run's steps and positions (1e-9)
#   4. minH 0 and maxH 1e6 (no bound reached): the 1-D basin bit for bit as
#      without the entries
#   5. the tutorial's set-up (the lens at rest relaxed to the discrete
#      equilibrium, then moved: over the quadratic bed that equilibrium
#      moved as a whole is an exact solution of the discrete equations):
#      no spurious velocity at the shoreline (to the relaxation's
#      tolerance), and sphSetParticles does not stop on a floating-point
#      trap (FOAM_SIGFPE, on by default: a SIMD lane's division by zero
#      that the result discards stopped this relaxation on 2026-12-25)
#   6. Thacker's curved lens (thackerBasin/curved1D, curved2D), which runs
#      up the paraboloid and thins: the exact discrete solution, and that its
#      checks fail with the default cap on h (1-D) or the floor (2-D)
# Checks 1-3 start from the unrelaxed lattice, as the tutorial did before.
. "$(dirname "$0")/lib.sh" "$1"

if [ "$(id -u)" -eq 0 ]
then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
export OMP_NUM_THREADS=1

# basin DIR DENSITY-ENTRIES [relaxed]: basin2D at dx 0.04 to 1.003 s, set
# up from the lattice (maxCo 0.3) or, with "relaxed", as the tutorial's
basin()
{
    local d="$1"
    newCase shallowWater/thackerBasin "$d"
    rm -rf "$d/system" "$d/constant"
    cp -r "$VHSPH_TOP/tutorials/shallowWater/thackerBasin/basin2D/system" \
          "$VHSPH_TOP/tutorials/shallowWater/thackerBasin/basin2D/constant" "$d/"
    setEntry "$d/system/sphSetParticlesDict" dx 0.04
    if [ "$3" != relaxed ]
    then
        foamDictionary -entry relaxation -remove "$d/system/sphSetParticlesDict" > /dev/null
        setEntry "$d/system/controlDict" maxCo 0.3
    fi
    setEntry "$d/system/controlDict" endTime 1.003
    setEntry "$d/system/controlDict" writePrecision 17
    setEntry "$d/constant/sphProperties" density "{ tolerance 1e-12; maxIterations 25; $2 }"
    (cd "$d" && mkdir -p 0 && /usr/bin/python3 thacker.py bed . --dim 2 > /dev/null \
        && runApplication blockMesh && runApplication sphSetParticles) \
        || { fail "set-up of $d"; return 1; }
}

# figures DIR: spurious velocity, L1, energy drift, steps, most particles at
# a bound, from validate.py (its own bars are for dx 0.02, one period)
figures()
{
    (cd "$1" && /usr/bin/python3 validate.py --case . > log.validate 2>&1)
    /usr/bin/python3 - "$1" <<'PY'
import json, re, sys
r = json.load(open(sys.argv[1] + "/validation.json"))
log = open(sys.argv[1] + "/log.vhSPHFoam").read()
steps = len(re.findall(r"^Time = ", log, re.M))
bound = max([int(x) for x in re.findall(r"at an h bound (\d+)", log)] or [0])
print("%.4g %.4g %.4g %d %d" % (max(r["spuriousVelocity"]), max(r["L1"]), r["energyDrift"], steps, bound))
PY
}

base="$runDir/basin/default"
floor="$runDir/basin/minH"
basin "$base" "" && (cd "$base" && runApplication vhSPHFoam) || fail "default run (see $base/log.*)"
basin "$floor" "minH 0.04;" && (cd "$floor" && runApplication vhSPHFoam) || fail "minH run (see $floor/log.*)"
read svB l1B eB sB nB <<< "$(figures "$base")"
read svF l1F eF sF nF <<< "$(figures "$floor")"

# 1. The edge: measured 1.32 and 0.236 s0 omega (|u - u(t) e_x|, both components), L1 6.63e-3 and 5.23e-3,
# 849 and 220 steps, 124 particles at the floor
ok=$(/usr/bin/python3 -c "print(int($svF < 0.32 and $svF < 0.4*$svB and $l1F <= $l1B and $nF > 0 and $sF < $sB))")
msg="basin2D dx 0.04, 1.003 s, minH 0.04: largest spurious velocity $svF s0 omega (without minH $svB; bars 0.32 and 0.4 of that), depth L1 $l1F (without $l1B; bar: no larger), $nF particles at the floor, $sF steps (without $sB)"
[ "$ok" = 1 ] && pass "$msg" || fail "$msg"

# 2. The energy, the floored particles constant-h ones: the drift is the
# leap-frog's, second order in dt.  Measured 5.54e-5 and 1.45e-5 of the
# largest kinetic energy at maxCo 0.3 and 0.15 (ratio 3.8); with the
# variable-h beta kept at the floor, 6.5e-5 and 2.9e-5 (ratio 2.2)
half="$runDir/basin/minHCo015"
basin "$half" "minH 0.04;" && setEntry "$half/system/controlDict" maxCo 0.15 \
    && (cd "$half" && runApplication vhSPHFoam) || fail "minH run at maxCo 0.15 (see $half/log.*)"
read svH l1H eH sH nH <<< "$(figures "$half")"
ok=$(/usr/bin/python3 -c "print(int($eF < 8e-5 and $eH < 2.2e-5 and $eF > 3*$eH))")
msg="minH 0.04: energy drift $eF and $eH of the largest kinetic energy at maxCo 0.3 and 0.15 (bars 8e-5, 2.2e-5, ratio above 3: second order; without minH $eB)"
[ "$ok" = 1 ] && pass "$msg" || fail "$msg"

# 2b. The C1 floor (minHBlend 0.3): the same basin, the forces the exact
# derivative of the energy with h = minH g(h(rho)/minH) (no jump of beta at
# the floor): the spurious velocity below the bar of 1., the energy drift
# second order in dt
blend="$runDir/basin/minHBlend"
blendHalf="$runDir/basin/minHBlendCo015"
basin "$blend" "minH 0.04; minHBlend 0.3;" && (cd "$blend" && runApplication vhSPHFoam) \
    || fail "minHBlend run (see $blend/log.*)"
basin "$blendHalf" "minH 0.04; minHBlend 0.3;" && setEntry "$blendHalf/system/controlDict" maxCo 0.15 \
    && (cd "$blendHalf" && runApplication vhSPHFoam) || fail "minHBlend run at maxCo 0.15 (see $blendHalf/log.*)"
read svC l1C eC sC nC <<< "$(figures "$blend")"
read svD l1D eD sD nD <<< "$(figures "$blendHalf")"
ok=$(/usr/bin/python3 -c "print(int($svC < 0.32 and $l1C <= $l1B and $eC < 8e-5 and $eD < 2.2e-5 and $eC > 3*$eD and $nC > 0))")
msg="minH 0.04, minHBlend 0.3: largest spurious velocity $svC s0 omega (bar 0.32), depth L1 $l1C (without minH $l1B), energy drift $eC and $eD at maxCo 0.3 and 0.15 (bars 8e-5, 2.2e-5, ratio above 3), $nC particles in or below the blend, $sC steps"
[ "$ok" = 1 ] && pass "$msg" || fail "$msg"

# 3. On 2 ranks: the serial run's answer
p="$runDir/basin/minHParallel"
rm -rf "$p"
cp -r "$floor" "$p"
rm -rf "$p"/[1-9]* "$p"/0.[0-9]* "$p"/log.vhSPHFoam "$p"/processor*
if (cd "$p" && runApplication decomposePar \
    && timeout 300 mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.vhSPHFoam 2>&1)
then
    figs=$(/usr/bin/python3 "$VHSPH_TOP/tests/scripts/compareClouds.py" "$floor" "$p" 1.003)
    read -r ns np dup miss dx du drho dmass <<< "$figs"
    sp=$(grep -c '^Time = ' "$p/log.vhSPHFoam")
    ok=$(/usr/bin/python3 -c "print(int('$ns' == '$np' and '$dup' == '0' and '$miss' == '0' and $sp == $sF and $dx < 1e-9))" 2>/dev/null)
    grep -q "Processors: particles" "$p/log.vhSPHFoam" || ok=0
    msg="minH on 2 ranks: $sp steps (serial $sF), $np particles, at 1.003 s max |dx|/L $dx (bar 1e-9), max |dU|/Umax $du"
    [ "$ok" = 1 ] && pass "$msg" || fail "$msg"
else
    fail "parallel minH run (see $p/log.*)"
fi

# 5. The tutorial's set-up at dx 0.04 (minH 0.04): relaxed (84 s of damped
# dynamics, 12 061 steps), then half a period.  Measured: spurious velocity
# 4.1e-6 s0 omega (0.234 from the lattice with the same floor), depth L1
# 1.42e-2 (the relaxed lake's shape against the exact one: 5.1e-3 at dx
# 0.02), energy drift 1.4e-5 at maxCo 0.15, 418 steps
relaxed="$runDir/basin/relaxed"
if basin "$relaxed" "minH 0.04; minHBlend 0.3;" relaxed
then
    (cd "$relaxed" && runApplication vhSPHFoam) || fail "relaxed run (see $relaxed/log.*)"
    read svR l1R eR sR nR <<< "$(figures "$relaxed")"
    conv=$(grep -c "(converged)" "$relaxed/log.sphSetParticles")
    ok=$(/usr/bin/python3 -c "print(int($conv == 1 and $svR < 2e-5 and $svR < 1e-3*$svC and $l1R < 2e-2 and $eR < 2.5e-5))")
    msg="the tutorial's set-up at dx 0.04 (the lens relaxed, then moved): relaxation converged ($conv), largest spurious velocity $svR s0 omega (bars 2e-5 and 1e-3 of the lattice's $svC), depth L1 $l1R (bar 2e-2), energy drift $eR (bar 2.5e-5), $sR steps"
    [ "$ok" = 1 ] && pass "$msg" || fail "$msg"
else
    fail "the tutorial's relaxed set-up at dx 0.04 (see $relaxed/log.sphSetParticles)"
fi

# 4. Bounds that are never reached change nothing, bit for bit (1-D basin,
# half a period)
one()
{
    newCase shallowWater/thackerBasin "$1"
    setEntry "$1/system/controlDict" endTime 1.003
    setEntry "$1/system/controlDict" writePrecision 17
    [ -n "$2" ] && setEntry "$1/constant/sphProperties" density "{ tolerance 1e-12; maxIterations 25; $2 }"
    (cd "$1" && mkdir -p 0 && /usr/bin/python3 thacker.py bed . > /dev/null) && solve "$1"
}
one "$runDir/line/default" "" && one "$runDir/line/bounds" "minH 0; maxH 1e6;"
differ=""
for fld in positions U rho smoothingLength
do
    cmp -s "$runDir/line/default/1.003/lagrangian/water/$fld" "$runDir/line/bounds/1.003/lagrangian/water/$fld" \
        || differ="$differ $fld"
done
[ -z "$differ" ] && pass "1-D basin with minH 0, maxH 1e6: identical at 1.003 s to the run without them" \
    || fail "minH 0, maxH 1e6 change the 1-D basin:$differ"

# 6. Thacker's curved lens (thackerBasin/curved1D, curved2D; README,
# thackerBasin): water that runs up the paraboloid and thins as it goes, no
# bound on h.  Relaxed at rest over the set-up bed (C6), then over the
# basin the exact discrete solution x_I = c + l(t) (x_I(0) - c): 1-D at the
# tutorial's dx 0.01, three periods (its bars); 2-D at dx 0.04 (minDepth
# 0.032), one period (validateCurved.py's coarse bars).  And that the
# checks bite: the 1-D lens with the default cap on h (maxHRatio 100: it
# holds the outermost particle's h, spurious velocity 3.8e-3 measured), and
# the 2-D one with basin2D's floor on h (minH = dx, minHBlend 0.3)
curved()
{
    local d="$1" dim="$2"
    shift 2
    newCase shallowWater/thackerBasin/curved${dim}D "$d"
    cp "$VHSPH_TOP"/tutorials/shallowWater/thackerBasin/*.py "$d"/
    (cd "$d" && for edit in "$@"; do $edit || exit 1; done) || { fail "set-up edits of $d"; return 1; }
    (cd "$d" && /usr/bin/python3 thacker.py bed . --dim $dim --setup > /dev/null \
        && runApplication blockMesh && runApplication sphSetParticles \
        && /usr/bin/python3 thacker.py bed . --dim $dim > /dev/null \
        && runApplication vhSPHFoam) || { fail "run in $d (see its log.*)"; return 1; }
}
coarse2D()
{
    setEntry system/sphSetParticlesDict dx 0.04 \
        && setEntry system/sphSetParticlesDict regions.lens.minDepth 0.032 \
        && setEntry system/controlDict endTime 1.0031
}
defaultCap()
{
    setEntry constant/sphProperties density "{ tolerance 1e-12; maxIterations 25; }"
}
floorOnH()
{
    setEntry constant/sphProperties density "{ tolerance 1e-12; maxIterations 25; minH 0.04; minHBlend 0.3; }"
}
# mustFail DIR WHAT: its curved-lens checks fail, the spurious velocity's among them
mustFail()
{
    (cd "$1" && /usr/bin/python3 validateCurved.py --case . --bars "$3" > log.validate 2>&1) \
        && { fail "the curved-lens checks pass $2"; return; }
    grep -q "FAIL.*spuriousVelocity" "$1/log.validate" \
        && pass "the curved-lens checks fail $2: $(grep -c FAIL "$1/log.validate") FAIL lines, the first: $(grep FAIL "$1/log.validate" | head -1)" \
        || fail "the curved-lens checks $2: no FAIL of the spurious velocity (see $1/log.validate)"
}
c1="$runDir/curved/1D"
c2="$runDir/curved/2D"
curved "$c1" 1 && (cd "$c1" && /usr/bin/python3 validateCurved.py --case .)
curved "$c2" 2 coarse2D && (cd "$c2" && /usr/bin/python3 validateCurved.py --case . --bars coarse)
curved "$runDir/curved/1D-defaultCap" 1 defaultCap \
    && mustFail "$runDir/curved/1D-defaultCap" "with the default cap on h (1-D, maxHRatio 100)" tutorial
curved "$runDir/curved/2D-floor" 2 coarse2D floorOnH \
    && mustFail "$runDir/curved/2D-floor" "with the floor on h of basin2D (2-D, dx 0.04, minH = dx, minHBlend 0.3)" coarse

#------------------------------------------------------------------------------
