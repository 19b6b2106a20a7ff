#!/bin/bash
# A flood onto a dry valley in 2-D (tutorials/shallowWater/valleyFlood): a
# DEM (a valley falling at 2% with a parabolic cross-section), Manning's n,
# a hydrograph at an inflow between two polygon wing walls (fluid outside:
# convex corners in the flow), a free outflow; dx 0.05, writePrecision 17:
#   1. to 40 s: the uniform flow it settles to against the exact uniform
#      flow of the shallow-water equations with Manning's friction in that
#      cross-section, the outflow's discharge against the inflow's, the
#      account of the mass (validate.py's figures, each against its bar);
#      the time step held (the contact barrier's step at the wing walls once
#      collapsed it to 5e-7 s, 1e-4 of the CFL step, and the run stopped;
#      a particle passing a wing wall's corner then took the corner twice,
#      its Gamma fell below zero and the run ended in NaN)
#   2. the checks bite: without friction the uniform flow fails
#   3. 2 ranks, to 12 s: every particle (by origId) the serial run's, bit
#      for bit (exactPositions, U, rho)
. "$(dirname "$0")/lib.sh" "$1"

if [ "$(id -u)" -eq 0 ]
then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

# prepare DIR ENDTIME: the tutorial at dx 0.05, writePrecision 17
prepare()
{
    newCase shallowWater/valleyFlood "$1"
    /usr/bin/python3 "$1/makeInputs.py" "$1" || fail "makeInputs.py in $1"
    setEntry "$1/system/sphSetParticlesDict" dx 0.05
    setEntry "$1/system/controlDict" writePrecision 17
    setEntry "$1/system/controlDict" endTime "$2"
}

# figures CASE: "name<TAB>value<TAB>bar" lines of CASE/validation.json
figures()
{
    /usr/bin/python3 - "$1/validation.json" <<'PY'
import json, sys
v = json.load(open(sys.argv[1]))
for k, x in v["figures"].items():
    print("%s\t%.3e\t%g" % (k, x, v["bars"][k]))
PY
}

# 1. The tutorial at dx 0.05 ----------------------------------------------------
d="$runDir/dx0.05"
prepare "$d" 40
if solve "$d"
then
    /usr/bin/python3 "$d/validate.py" "$d" > "$d/log.validate" 2>&1
    [ -f "$d/validation.json" ] || fail "validate.py wrote no validation.json (see $d/log.validate)"
    while IFS=$'\t' read -r name value bar
    do
        check "$name: $value (bar $bar)" /usr/bin/python3 -c "import sys; sys.exit(not $value <= $bar)"
    done < <(figures "$d")
    # the step: its smallest over the run against its median
    read -r smallest median <<< "$(awk '/^deltaT = /{print $3}' "$d/log.vhSPHFoam" \
        | /usr/bin/python3 -c "import sys, numpy as np; v = np.loadtxt(sys.stdin); print('%.3e %.3e' % (v.min(), np.median(v)))")"
    check "the time step held: smallest $smallest s, median $median s (above 1e-3 of it)" \
        /usr/bin/python3 -c "import sys; sys.exit(not $smallest > 1e-3*$median)"
fi

# 2. Without friction ----------------------------------------------------------
n="$runDir/noFriction"
prepare "$n" 30
setEntry "$n/constant/sphProperties" friction "{ type none; }"
if solve "$n"
then
    /usr/bin/python3 "$n/validate.py" "$n" > "$n/log.validate" 2>&1
    v=$(figures "$n" | grep -F "t = 30 s: L1 |d - d(y)|" | cut -f2)
    check "without friction the uniform flow fails: L1 |d - d(y)|/d0 ${v:-none} at 30 s (above 0.05)" \
        /usr/bin/python3 -c "import sys; sys.exit(not ${v:-0} > 0.05)"
fi

# 3. Two ranks -----------------------------------------------------------------
p="$runDir/np2"
prepare "$p" 12
(cd "$p" && runApplication blockMesh && runApplication sphSetParticles \
    && runApplication decomposePar \
    && timeout 600 mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.vhSPHFoam 2>&1) \
    || fail "2-rank run (see $p/log.*)"
if [ -d "$p/processor0/12" ]
then
    read -r verdict ns np <<< "$(sameAsSerial "$d" "$p" 12)"
    [ "$verdict" = equal ] && pass "2 ranks at t = 12 s: the $np particles the serial ones bit for bit" \
        || fail "2 ranks at t = 12 s: $verdict from the serial ($ns / $np particles)"
fi
