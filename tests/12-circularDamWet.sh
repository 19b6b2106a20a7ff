#!/bin/bash
# circularDamWet, fast variant: dx = 0.1 (7854 particles) to t = 0.8 s: depth
# against the radial solution, mass, the outer wall
. "$(dirname "$0")/lib.sh" "$1"

c="$runDir/shallowWater/circularDamWet"
newCase shallowWater/circularDamWet "$c"
setEntry "$c/system/sphSetParticlesDict" dx 0.1
solve "$c" || exit 1
grep -q "wall crossings      0" "$c/log.vhSPHFoam" && pass "solver reports no wall crossing" \
    || fail "solver reports wall crossings"
/usr/bin/python3 "$c/validate.py" --case "$c" --assert --bars 0.0077 0.0105 0.016
/usr/bin/python3 "$VHSPH_TOP/tests/scripts/energyBudget.py" "$c/log.vhSPHFoam" 2.3e-5 "circularDamWet (artificial viscosity)"
