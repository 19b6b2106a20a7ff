#!/bin/bash
# A tutorial copied out of the source tree (as users copy them to $FOAM_RUN)
# runs end to end once etc/bashrc is sourced, and says what is missing when
# it is not
. "$(dirname "$0")/lib.sh" "$1"

c="$runDir/elsewhere/damBreak1DLine"
rm -rf "$runDir/elsewhere"
mkdir -p "$runDir/elsewhere"
cp -r "$VHSPH_TOP/tutorials/shallowWater/damBreak1DLine" "$c"
(cd "$c" && ./Allclean > /dev/null 2>&1)

(cd "$c" && env -u VHSPH_PROJECT_DIR bash ./Allrun > log.noEnv 2>&1)
rc=$?
[ $rc -ne 0 ] && grep -q "first source etc/bashrc of vhSPHFoam" "$c/log.noEnv" \
    && pass "a copied tutorial without etc/bashrc stops and says to source it (exit $rc)" \
    || fail "a copied tutorial without etc/bashrc: exit $rc (see $c/log.noEnv)"

(cd "$c" && ./Allrun > log.Allrun 2>&1)
rc=$?
[ $rc -eq 0 ] && [ -s "$c/validation.json" ] && [ -s "$c/profile.png" ] \
    && grep -q "profile at t = 0.60 s" "$c/log.Allrun" \
    && pass "a copied tutorial runs end to end: solver, foamToVTK, validation and plots" \
    || fail "a copied tutorial: exit $rc (see $c/log.Allrun)"
