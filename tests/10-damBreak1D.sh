#!/bin/bash
# damBreak1D, fast variant: the d = 1 line (damBreak1DLine) at dx = 0.01 to
# t = 0.65 s, against Ritter: depth and velocity at the gate, profile at
# t = 0.6 s, mass, wall crossings
. "$(dirname "$0")/lib.sh" "$1"

c="$runDir/shallowWater/damBreak1DLine"
newCase shallowWater/damBreak1DLine "$c"
cp "$VHSPH_TOP"/tutorials/shallowWater/damBreak1D/validate.py "$c"/
setEntry "$c/system/sphSetParticlesDict" dx 0.01
setEntry "$c/system/controlDict" endTime 0.65
solve "$c" || exit 1
grep -q "wall crossings      0" "$c/log.vhSPHFoam" && pass "solver reports no wall crossing" \
    || fail "solver reports wall crossings"
/usr/bin/python3 "$c/validate.py" --case "$c" --assert --bars 0.009 0.009 0.0023
/usr/bin/python3 "$VHSPH_TOP/tests/scripts/energyBudget.py" "$c/log.vhSPHFoam" 2.4e-5 "damBreak1D"
