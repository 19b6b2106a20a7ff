#!/bin/bash
# damBreakWet1D, fast variant: Stoker's wet-bed dam break at dx = 0.02 to
# t = 1 s with equal masses and riemann dissipation.  h1/h0 = 0.1 (240
# particles): depth and velocity L1 and the bore against Stoker, with bars
# about 1.5 times the errors measured; h1/h0 = 0.01 and 0.9 to the end with
# their bars; for all three the mass, the channel's ends and a time step that
# does not fall (median at least half the first CFL step).  The equal-mass
# set-up: one mass for all, spacing dx in the dam and dx h0/h1 downstream;
# in 2-D dx sqrt(h0/h1).  Bad equalMass input stops sphSetParticles with the
# file and entry.
. "$(dirname "$0")/lib.sh" "$1"

base="$runDir/shallowWater/damBreakWet1D"
newCase shallowWater/damBreakWet1D "$base"
setEntry "$base/system/sphSetParticlesDict" dx 0.02

for r in 0.1 0.01 0.9
do
    c="$runDir/shallowWater/r$r"
    rm -rf "$c"
    cp -r "$base" "$c"
    setEntry "$c/system/sphSetParticlesDict" regions.downstream.depth $r
    solve "$c" || continue
    /usr/bin/python3 "$c/validate.py" --case "$c" --assert
    # budget closes to 4.5e-6 (0.1), 1.5e-5 (0.01) measured
    /usr/bin/python3 "$VHSPH_TOP/tests/scripts/energyBudget.py" "$c/log.vhSPHFoam" 2.2e-5 \
        "damBreakWet1D h1/h0 $r (riemann)"
done

# The equal-mass lattices: the masses are one value, the spacings dx in the
# dam and dx h0/h1 downstream (1-D, h1/h0 = 0.1), dx and dx sqrt(h0/h1) in
# 2-D (the strip of damBreak1D with a pond of depth 0.25 beside the dam)
c2="$runDir/shallowWater/equalMass2D"
newCase shallowWater/damBreak1D "$c2"
setEntry "$c2/system/sphSetParticlesDict" dx 0.04
foamDictionary -entry equalMass -add true "$c2/system/sphSetParticlesDict" > /dev/null
foamDictionary -entry regions.pond -add "{ type box; min (2 0 0); max (4 1 0); depth 0.25; }" \
    "$c2/system/sphSetParticlesDict" > /dev/null
(cd "$c2" && runApplication blockMesh && runApplication sphSetParticles) \
    || fail "sphSetParticles in $c2 (see its log.*)"

/usr/bin/python3 - "$runDir/shallowWater/r0.1" "$c2" "$testName" <<'EOF'
import sys
sys.path.insert(0, sys.argv[1] + "/../scripts")
import numpy as np
import vhsphcase

line, strip, name = sys.argv[1:4]
checks = []
for path, dim, expect in ((line, 1, [(0, 4, 0.02), (4, 12, 0.2)]),
                          (strip, 2, [(0, 2, 0.04), (2, 4, 0.08)])):
    cloud = vhsphcase.Case(path).cloud("0", ["mass"])
    m, x = cloud["mass"], cloud["positions"]
    spread = (m.max() - m.min())/m.mean()
    checks.append(("%d-D equal masses: one value to round-off (spread 1e-14)" % dim, spread < 1e-14, spread))
    for lo, hi, dx in expect:
        inside = x[(x[:, 0] > lo) & (x[:, 0] < hi)]
        xs = np.unique(np.round(inside[:, 0], 9))
        err = np.abs(np.diff(xs)/dx - 1).max()
        if dim == 2:
            ys = np.unique(np.round(inside[:, 1], 9))
            err = max(err, np.abs(np.diff(ys)/dx - 1).max())
        checks.append(("%d-D spacing %g over %g < x < %g (to 1e-9)" % (dim, dx, lo, hi), err < 1e-9, err))
for text, ok, value in checks:
    print("%s %s: %s (%.3e)" % ("PASS" if ok else "FAIL", name, text, value))
EOF

# Bad equalMass input: exits non-zero, "FOAM FATAL" naming the file and entry
badSet()
{
    local what="$1" case="$2" entry="$3"; shift 3
    local c="$runDir/bad/$(echo "$what" | tr -c 'A-Za-z0-9\n' '_')"
    rm -rf "$c"
    mkdir -p "$runDir/bad"
    cp -r "$case" "$c"
    rm -rf "$c"/0/lagrangian "$c"/log.sphSetParticles
    "$@" "$c/system/sphSetParticlesDict"
    local out rc
    out=$(cd "$c" && sphSetParticles 2>&1)
    rc=$?
    local msg="${out#*FOAM FATAL}"
    if [ $rc -ne 0 ] && [ "$msg" != "$out" ] && echo "$msg" | grep -q "sphSetParticlesDict" \
        && echo "$msg" | grep -q -i -E "$entry" && [ ! -d "$c/0/lagrangian" ]
    then
        pass "bad input stops with the file and entry: $what"
    else
        fail "bad input stops with the file and entry: $what (exit $rc)"
    fi
}
set1() { foamDictionary -entry "$1" -set "$2" "$3" > /dev/null; }
etaPond()
{
    foamDictionary -entry regions.pond.depth -remove "$1" > /dev/null
    foamDictionary -entry regions.pond.eta -add 0.25 "$1" > /dev/null
}
badSet "equalMass maybe" "$runDir/shallowWater/r0.1" equalMass set1 equalMass maybe
badSet "equalMass with depth 0" "$runDir/shallowWater/r0.1" depth set1 regions.downstream.depth 0
badSet "equalMass with lattice polar (2-D)" "$c2" lattice set1 lattice polar
badSet "equalMass with an eta region in 2-D" "$c2" "pond.*eta|eta.*pond" etaPond
