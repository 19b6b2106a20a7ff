#!/bin/bash
# The Okushiri tutorial's fast variant and the riemann boundary's total-depth
# mode (depthIs total) that it uses:
#   1. depthIs total, on the 1-D channel of tests/19 item 6 (still water
#      0.1 m deep in 0 < x < 10 m, dx 0.04, c = 0.990 m/s):
#      a. the hump d_b = 0.1 + a sin^2(pi t), a = 1 mm, as the total depth
#         at x = 0: into still water it is the incident wave, its crest at
#         x = 3 within 2% of a and its arrival within 2% of 0.5 + x/c
#      b. the hump leaving through x = 10, where the total depth 0.1 is
#         held: reflected with the opposite sign, the largest change at
#         x = 7 after the hump has passed (10.5 < t < 15.5) a trough below
#         -0.8 of the crest there (an incident-wave boundary: |R| < 0.2);
#         the far buffer's depth (uniform/vhSPHState) 0.1 at every write
#   2. tutorials/shallowWater/okushiri at dx 0.04 (./Allrun -fast) to
#      22.5 s: validate.py --fast, the gauges' RMS, peaks and lags, the
#      still lake and the mass account against its bars
#   3. the same on 2 ranks (decomposePar, mpirun -np 2 vhSPHFoam -parallel)
#      to 22.5 s: the serial run bit for bit (steps, particles, positions,
#      velocities, densities)
. "$(dirname "$0")/lib.sh" "$1"

bar() { /usr/bin/python3 -c "import sys; sys.exit(not ($1))"; }
waveCase="$VHSPH_TOP/tests/scripts/riemannCase.py"
wave="$VHSPH_TOP/tests/scripts/riemannWave.py"

# 1. depthIs total ------------------------------------------------------------
rt="$runDir/riemannTotal"
newCase shallowWater/channelFlow "$rt"
/usr/bin/python3 "$waveCase" "$rt" 0.1 0.001 1 total totalIn || fail "set-up of $rt"
setEntry "$rt/system/sphSetParticlesDict" dx 0.04
setEntry "$rt/system/controlDict" endTime 15.5
setEntry "$rt/system/controlDict" writeInterval 0.05
setEntry "$rt/system/controlDict" writeFormat binary
setEntry "$rt/system/controlDict" functions "{}"
if solve "$rt"
then
    read -r _ acc a3 t3 _ <<< "$(/usr/bin/python3 "$wave" "$rt" 0.1 3 0 8 15.5)"
    read -r ea et <<< "$(/usr/bin/python3 -c "
import math; c = math.sqrt(9.81*0.1)
print('%.4f %.4f' % ($a3/0.001 - 1, ($t3 - 0.5 - 3/c)/(3/c)))")"
    if bar "abs($ea) < 0.02 and abs($et) < 0.02"
    then
        pass "riemann depthIs total, a hump coming in: at x = 3 crest $a3 m (error $ea of a), arrival $t3 s (error $et of x/c)"
    else
        fail "riemann depthIs total, a hump coming in: at x = 3 crest error $ea, arrival error $et (bars 2%)"
    fi
    # the signed extreme of d - 0.1 at x = 7 over the crest's passage and
    # after it, and the far buffer's depth at every write
    read -r crest refl dmax <<< "$(/usr/bin/python3 - "$rt" <<'PY'
import os, re, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ["VHSPH_PROJECT_DIR"], "tutorials", "shallowWater", "scripts"))
import vhsphcase
case = sys.argv[1]
c = vhsphcase.Case(case)
ts, ds, dev = [], [], 0.0
for t in c.times():
    p = os.path.join(case, t, "uniform", "vhSPHState")
    if not os.path.isfile(os.path.join(case, t, "lagrangian", c.cloud_name, "bufferOf")):
        continue
    s = open(p).read()
    far = s[s.index("far"):]
    dev = max(dev, abs(float(re.search(r"bufferDepth\s+(\S+);", far).group(1)) - 0.1))
    q = c.cloud(t, ["bufferOf", "depth"])
    f = q["bufferOf"] < 0
    x = q["positions"][f, 0]
    o = np.argsort(x)
    ts.append(float(t))
    ds.append(np.interp(7.0, x[o], q["depth"][f][o]) - 0.1)
ts, ds = np.array(ts), np.array(ds)
crest = ds[ts < 10.5].max()
after = ds[(ts >= 10.5) & (ts <= 15.5)]
print("%.6e %.6e %.3e" % (crest, after[np.argmax(np.abs(after))], dev))
PY
)"
    R=$(/usr/bin/python3 -c "print('%.3f' % ($refl/$crest))")
    if bar "$R < -0.8 and $dmax < 1e-12"
    then
        pass "riemann depthIs total, the hump leaving at x = 10: reflected with coefficient $R (crest $crest m at x = 7), far buffer depth within $dmax of 0.1, account $acc"
    else
        fail "riemann depthIs total, the hump leaving: reflection coefficient $R (bar < -0.8), far buffer depth off by $dmax (bar 1e-12)"
    fi
fi

# 2. the Okushiri tutorial, fast ---------------------------------------------
ok="$runDir/okushiri"
rm -rf "$ok"
mkdir -p "$ok"
cp -r "$VHSPH_TOP/tutorials/shallowWater/okushiri/." "$ok/"
(cd "$ok" && ./Allclean > /dev/null 2>&1)
mkdir -p "$ok/../scripts"
cp "$VHSPH_TOP"/tutorials/shallowWater/scripts/*.py "$ok/../scripts/"
export VHSPH_PROJECT_DIR="$VHSPH_TOP"
if (cd "$ok" && ./Allrun -fast > log.Allrun 2>&1)
then
    pass "okushiri -fast runs and meets its bars ($(grep -c PASS "$ok/fast/log.python3.validate") checks)"
else
    fail "okushiri -fast (see $ok/log.Allrun)"
fi
# the validation's lines, counted by Alltest
[ -f "$ok/fast/log.python3.validate" ] && grep -E '^(PASS|FAIL) ' "$ok/fast/log.python3.validate" \
    | sed "s/^\(PASS\|FAIL\) okushiri/\1 $testName: okushiri/"
grep -v -E '^(PASS|FAIL) ' "$ok/fast/log.python3.validate" 2>/dev/null | sed "s/^/INFO $testName: /"

# 3. the fast variant on 2 ranks to 22.5 s, against the serial run of 2: bit
# for bit (the positions from exactPositions, which decomposePar carries as
# it is, and the riemann boundary's means summed in the order of the ids;
# before, round-off from the barycentric coordinates and the ranks' partial
# sums grew in the run-up to 5.5e-5 of the domain at 14 s)
if [ -f "$ok/fast/22.5/lagrangian/water/positions" ]
then
    if [ "$(id -u)" -eq 0 ]
    then
        export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    fi
    op="$runDir/okushiriParallel"
    rm -rf "$op"; mkdir -p "$op"
    cp -r "$ok/fast/system" "$ok/fast/constant" "$ok/fast/data" "$ok/fast/0" "$op/"
    setEntry "$op/system/controlDict" functions "{}"
    if (cd "$op" && runApplication decomposePar \
        && OMP_NUM_THREADS=1 timeout 900 mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.vhSPHFoam 2>&1)
    then
        worst=
        for t in 8 14 18 22.5
        do
            read -r ns np dup miss dx du drho dmass <<< \
                "$(/usr/bin/python3 "$VHSPH_TOP/tests/scripts/compareClouds.py" "$ok/fast" "$op" $t)"
            if ! { [ "$ns" = "$np" ] && [ "$dup" = 0 ] && [ "$miss" = 0 ] \
                && bar "$dx == 0 and $du == 0 and $drho == 0 and $dmass == 0"; }
            then
                worst="$worst t = $t: particles $ns/$np, twice $dup, lost $miss, |dx|/L $dx, |dU|/Umax $du, |drho|/rho $drho;"
            fi
        done
        ss=$(grep -c '^Time = ' "$ok/fast/log.vhSPHFoam")
        sp=$(grep -c '^Time = ' "$op/log.vhSPHFoam")
        made=$(grep "particles made" "$op/log.vhSPHFoam" | tail -1 | sed 's/.*(\(.*\))/\1/')
        if [ "$ss" = "$sp" ] && [ -z "$worst" ]
        then
            pass "okushiri -fast on 2 ranks to 22.5 s: bit for bit the serial run ($sp steps; at 8, 14, 18 and 22.5 s every particle's position, velocity and density; $np particles at the end, $made)"
        else
            fail "okushiri -fast on 2 ranks: steps $ss/$sp;$worst"
        fi
    else
        fail "okushiri -fast on 2 ranks (see $op/log.*)"
    fi
else
    fail "okushiri -fast on 2 ranks: no serial result at 22.5 s to compare with"
fi
