#!/bin/bash
# Bed elevation, fast variants of lakeAtRest and thackerBasin: the 1-D bump,
# step and smoothed step relaxed to rest and run for 5 s, each also with the
# bed seen through the kernel (CASE/kernel: bed.sampling kernel) (the
# smoothed step's eta converging at order 2 with dx, the sharp step's not,
# its kernel's with the masses corrected below 1e-3, the bump's at order 1), the 2-D hill at dx = 0.2 for
# 5 s (max |u|/sqrt(g d), max |eta - eta0|/d against bars), the 2-D steps
# at 45 degrees to the lattice (step2D, smoothed over dx) for 5 s, its
# kernel's below issue 14's 1e-3 and a tenth of the point bed's, Thacker's lens
# for one period (depth L1, shoreline, centre, energy drift), massIterations
# (the density solution reproduces the prescribed depth); the still lake
# over the Okushiri bed (lakeAtRest/okushiri, relaxed to rest, the shoreline
# too); massMinDepth on the 1-D lake at rest in the parabolic basin; and
# that the checks bite: the same set-ups run over a flat bed (the
# bed term gone) must move and fail them, and the Okushiri lake relaxed as
# the tutorial (10 s, no quench), without its floor on h, or for 100 s
. "$(dirname "$0")/lib.sh" "$1"

tut="$VHSPH_TOP/tutorials/shallowWater"
lake="$runDir/shallowWater/lakeAtRest"
for c in bump step stepSmoothed hill step2D
do
    newCase shallowWater/lakeAtRest/$c "$lake/$c"
    /usr/bin/python3 "$tut/lakeAtRest/makeBed.py" "$lake/$c" ${c%Smoothed}
done
cp "$tut"/lakeAtRest/*.py "$lake/"
setEntry "$lake/bump/system/controlDict" endTime 5
setEntry "$lake/step/system/controlDict" endTime 5
setEntry "$lake/stepSmoothed/system/controlDict" endTime 5
setEntry "$lake/hill/system/sphSetParticlesDict" dx 0.2
setEntry "$lake/hill/system/controlDict" endTime 5
setEntry "$lake/step2D/system/controlDict" endTime 5
# each also with the bed seen through the kernel (CASE/kernel, as the
# tutorial's Allrun makes it, the masses corrected until the rest is flat:
# relaxation.correctMasses)
kernelCase()
{
    mkdir -p "$1/kernel/0"
    cp -r "$1/system" "$1/constant" "$1/kernel/"
    foamDictionary -entry bed.sampling -add kernel "$1/kernel/constant/sphProperties" > /dev/null
    foamDictionary -entry relaxation.correctMasses -add yes "$1/kernel/system/sphSetParticlesDict" > /dev/null
    foamDictionary -entry relaxation.time -set 60 "$1/kernel/system/sphSetParticlesDict" > /dev/null
}
kernelCase "$lake/hill"
foamDictionary -entry bed.samplingTables -add no "$lake/hill/kernel/constant/sphProperties" > /dev/null
for c in bump step stepSmoothed hill step2D
do
    [ $c = hill ] || kernelCase "$lake/$c"
    solve "$lake/$c" || exit 1
    solve "$lake/$c/kernel" || exit 1
done
# correctMasses changes the lake's mass, by little (the step: -5.8e-5 of it)
dm=$(sed -n 's/.*the masses corrected (correctMasses): total .* (\(.*\) of it).*/\1/p' "$lake/step/kernel/log.sphSetParticles")
/usr/bin/python3 -c "import sys; sys.exit(0 if abs(float('$dm')) < 1e-3 else 1)" 2>/dev/null \
    && pass "step/kernel: correctMasses changed the lake's mass by $dm of it (below 1e-3)" \
    || fail "step/kernel: correctMasses changed the lake's mass by '$dm' of it (bar 1e-3; see $lake/step/kernel/log.sphSetParticles)"
grep -q "(converged)" "$lake/bump/log.sphSetParticles" \
    && pass "the bump's relaxation converges" || fail "the bump's relaxation does not converge"
/usr/bin/python3 "$lake/validate.py" --dir "$lake" bump step stepSmoothed step2D
# The 2-D steps (step2D: smoothed over sigma = dx, at 45 degrees to the
# lattice) seen through the kernel, the masses corrected: at rest to issue
# 14's 1e-3 and eta below a tenth of the point bed's (10 s: 2.6e-4 and
# 3.2e-4, against 5.4e-4 and 7.6e-3)
/usr/bin/python3 - "$lake/validation.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
p, k = r.get("step2D", {}), r.get("step2D/kernel", {})
nan = float("nan")
ks, ke, pe = k.get("max_speed", nan), k.get("max_eta", nan), p.get("max_eta", nan)
ok = ks < 1e-3 and ke < 1e-3 and ke < pe/10
print("%s 15-bed: step2D/kernel (5 s): max speed %.3e and eta %.3e below 1e-3, eta below a tenth of the point bed's %.3e"
      % ("PASS" if ok else "FAIL", ks, ke, pe))
PY

# A smoothed bed step is balanced to O(h^2): eta at dx 0.05 and 0.025 (2 s)
# falls by more than 3 (1.59e-3, 4.3e-4 measured: order 1.9), where the
# sharp step's stays (0.175, 0.165); the bump's, first order at its kinks
# (b' jumps at x = 8, 12), falls by more than 1.5 and below issue 14's
# 1e-3 at dx 0.025 (over 10 s: 1.05e-3, 5.0e-4, and 2.9e-4 at dx 0.0125)
conv="$runDir/stepConvergence"
for c in stepSmoothed step bump
do
    for dx in 0.05 0.025
    do
        d="$conv/$c-$dx/lake"
        newCase shallowWater/lakeAtRest/$c "$d/$c"
        /usr/bin/python3 "$tut/lakeAtRest/makeBed.py" "$d/$c" ${c%Smoothed}
        cp "$tut"/lakeAtRest/*.py "$d/"
        setEntry "$d/$c/system/controlDict" endTime 2
        setEntry "$d/$c/system/sphSetParticlesDict" dx $dx
        if [ $c = step ]
        then
            kernelCase "$d/$c"
            solve "$d/$c/kernel"
        fi
        solve "$d/$c" && /usr/bin/python3 "$d/validate.py" --dir "$d" $c > "$d/log.validate" 2>&1
    done
done
/usr/bin/python3 - "$conv" <<'PY'
import json, math, sys
e = {}
for c in ("stepSmoothed", "step", "step/kernel", "bump"):
    for dx in ("0.05", "0.025"):
        try:
            r = json.load(open("%s/%s-%s/lake/validation.json" % (sys.argv[1], c.split("/")[0], dx)))[c]
            e[c, dx] = r["max_eta"]
            e[c + "Away", dx] = r.get("max_etaAway", float("nan"))
        except (OSError, KeyError, ValueError):
            e[c, dx] = e[c + "Away", dx] = float("nan")
for c, want in (("stepSmoothed", True), ("step", False)):
    r = e[c, "0.05"]/e[c, "0.025"]
    ok = (r > 3) == want if math.isfinite(r) else False
    print("%s 15-bed: %s, max |eta - eta0|/d at dx 0.05 and 0.025 (2 s): %.3e, %.3e, ratio %.2f (%s 3)"
          % ("PASS" if ok else "FAIL", c, e[c, "0.05"], e[c, "0.025"], r, "above" if want else "not above"))
# The sharp step seen through the kernel, the masses corrected at each rest
# (step/kernel: bed.sampling kernel, relaxation.correctMasses, 60 s): at dx
# 0.05 (relaxed to rest in 37 s) below issue 14's 1e-3 (3.9e-4 measured
# over 10 s), the point bed's 0.175 and its lattice masses' 1.67e-2; at dx
# 0.025 (not at rest in 60 s) below a third of the point bed's 0.165
# (6.7e-4 over 10 s after 193 s of relaxation); and to 1e-3 away from it
for dx, bar in (("0.05", 1e-3), ("0.025", e["step", "0.025"]/3)):
    k, a = e["step/kernel", dx], e["step/kernelAway", dx]
    ok = k < bar and a < 1e-3
    print("%s 15-bed: step/kernel at dx %s (2 s): max |eta - eta0|/d %.3e at the step (below %.3e; the point bed's %.3e), %.3e away from it (below 1e-3)"
          % ("PASS" if ok else "FAIL", dx, k, bar, e["step", dx], a))
r = e["bump", "0.05"]/e["bump", "0.025"]
ok = math.isfinite(r) and r > 1.5 and e["bump", "0.025"] < 1e-3
print("%s 15-bed: bump, max |eta - eta0|/d at dx 0.05 and 0.025 (2 s): %.3e, %.3e, ratio %.2f (above 1.5, below 1e-3 at 0.025)"
      % ("PASS" if ok else "FAIL", e["bump", "0.05"], e["bump", "0.025"], r))
PY
# the hill at dx = 0.2: its own bars (the tutorial's dx = 0.1 halves eta);
# hill/kernel, by the rule: 1.19e-4 and 9.5e-5 measured
/usr/bin/python3 "$lake/validate.py" --dir "$lake" hill > "$lake/log.hill" 2>&1
/usr/bin/python3 - "$lake" <<'PY'
import json, sys
res = json.load(open(sys.argv[1] + "/validation.json"))
for name, bars in (("hill", (("speed", 9e-5), ("eta", 4.7e-3))),
                   ("hill/kernel", (("speed", 1.8e-4), ("eta", 1.5e-4)))):
    r = res.get(name, {})
    for key, bar in bars:
        v = r.get("max_" + key, float("nan"))
        print("%s 15-bed: %s (dx 0.2, 5 s): max %s below %g (%.3e)" % ("PASS" if v < bar else "FAIL", name, key, bar, v))
PY

# A smoothed bed grid in a periodic domain is warned about (the smoothing
# clamps the grid at its edges, it does not wrap), naming the entry; the
# hill, unsmoothed, is not
w="$runDir/smoothedPeriodic/hill"
newCase shallowWater/lakeAtRest/hill "$w"
/usr/bin/python3 "$tut/lakeAtRest/makeBed.py" "$w" hill
foamDictionary -entry bed.smoothing -add 0.1 "$w/constant/sphProperties" > /dev/null
foamDictionary -entry relaxation -remove "$w/system/sphSetParticlesDict" > /dev/null
if (cd "$w" && runApplication blockMesh && runApplication sphSetParticles)
then
    n=$(sed -n '/FOAM Warning/,/^$/p' "$w/log.sphSetParticles" | grep -c "Entry 'smoothing' of .*sphProperties.bed.* = 0.1 in a periodic domain")
    [ "${n:-0}" -eq 1 ] && ! grep -q "in a periodic domain" "$lake/hill/log.sphSetParticles" \
        && pass "bed.smoothing 0.1 in the periodic hill: warned, naming sphProperties.bed and 'smoothing'; the unsmoothed hill not" \
        || fail "bed.smoothing in a periodic domain: ${n:-0} warnings (see $w/log.sphSetParticles), or the unsmoothed hill warned"
else
    fail "the smoothed periodic hill's set-up (see $w/log.*)"
fi

# The still lake over the Okushiri bed (lakeAtRest/okushiri, dx 0.04, 10 s,
# relaxed to rest in 235 s): all of it, the shoreline too, still to 1e-3
# sqrt(g d) (4.2e-4), the deep water (depth > 3 cm) over 5 s and 10 s, and
# eta against the bars of validate.py; and that the checks bite: the
# tutorial's relaxation (10 s, no quench) must fail them, and so must the
# case without its floor on h (minH, minHBlend) and the case relaxed 100 s
# (2 s each)
ok="$lake/okushiri"
newCase shallowWater/lakeAtRest/okushiri "$ok"
/usr/bin/python3 "$tut/okushiri/makeBed.py" "$ok" > /dev/null || fail "the Okushiri bed"
if solve "$ok"
then
    /usr/bin/python3 "$lake/validate.py" --dir "$lake" okushiri
fi
# lakeMustFail NAME WHAT EDIT...: the Okushiri lake in $runDir/NAME, changed
# by the command EDIT... (run in the case), to 2 s: its checks must fail
lakeMustFail()
{
    local base="$runDir/$1/lakeAtRest" what="$2"
    shift 2
    newCase shallowWater/lakeAtRest/okushiri "$base/okushiri"
    cp "$tut"/lakeAtRest/*.py "$base/"
    cp "$ok/constant/bed.xyz" "$base/okushiri/constant/"
    setEntry "$base/okushiri/system/controlDict" endTime 2
    (cd "$base/okushiri" && "$@" > /dev/null) || { fail "set-up $what"; return; }
    solve "$base/okushiri" || return
    if /usr/bin/python3 "$base/validate.py" --dir "$base" okushiri > "$base/log.validate" 2>&1
    then
        fail "the Okushiri still-lake checks pass $what"
    else
        pass "the Okushiri still-lake checks fail $what: $(grep -c FAIL "$base/log.validate") FAIL lines, the first: $(grep FAIL "$base/log.validate" | head -1)"
    fi
}
noQuench()
{
    foamDictionary -entry relaxation.quenchTime -remove system/sphSetParticlesDict \
        && setEntry system/sphSetParticlesDict relaxation.time 10
}
# (relaxed 100 s: the floor sets eta, not the relaxation)
noFloor()
{
    foamDictionary -entry density.minH -remove constant/sphProperties \
        && foamDictionary -entry density.minHBlend -remove constant/sphProperties \
        && setEntry system/sphSetParticlesDict relaxation.time 100
}
# relaxed 100 s (the damping's tau 10 s), as until 2026-12-25: not at rest,
# the shoreline moving at 2.7e-2 sqrt(g d) (5.5e-3 at 1 s)
shortRelaxation()
{
    setEntry system/sphSetParticlesDict relaxation.time 100
}
lakeMustFail noQuench "with the tutorial's relaxation (10 s, no quench)" noQuench
lakeMustFail noFloor "without the floor on h (minH, minHBlend)" noFloor
lakeMustFail shortRelaxation "relaxed for 100 s instead of 300 s" shortRelaxation

# massIterations: the masses make the density solution the prescribed depth
m="$runDir/massIterations/bump"
newCase shallowWater/lakeAtRest/bump "$m"
/usr/bin/python3 "$tut/lakeAtRest/makeBed.py" "$m" bump
foamDictionary -entry relaxation -remove "$m/system/sphSetParticlesDict" > /dev/null
setEntry "$m/system/sphSetParticlesDict" massIterations 20
(cd "$m" && runApplication blockMesh && runApplication sphSetParticles) \
    || { fail "massIterations set-up"; exit 1; }
/usr/bin/python3 - "$m/log.sphSetParticles" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
before = float(re.search(r"lattice masses (\S+)", text).group(1))
after = float(re.search(r"iteration 20: (\S+)", text).group(1))
ok = before > 1e-3 and after < 2e-5
print("%s 15-bed: massIterations 20 on the bump: max |d_SPH - d|/d_max from %.2e (lattice masses) to %.2e"
      % ("PASS" if ok else "FAIL", before, after))
PY

# The checks bite: the bump's set-up (depth = eta - b) run over a flat bed
flat="$runDir/flatBed/lakeAtRest"
newCase shallowWater/lakeAtRest/bump "$flat/bump"
/usr/bin/python3 "$tut/lakeAtRest/makeBed.py" "$flat/bump" bump
cp "$tut"/lakeAtRest/*.py "$flat/"
setEntry "$flat/bump/system/controlDict" endTime 2
(cd "$flat/bump" && runApplication blockMesh && runApplication sphSetParticles) \
    || { fail "flat-bed set-up"; exit 1; }
foamDictionary -entry bed -remove "$flat/bump/constant/sphProperties" > /dev/null
(cd "$flat/bump" && runApplication vhSPHFoam) || { fail "flat-bed run"; exit 1; }
if /usr/bin/python3 "$flat/validate.py" --dir "$flat" bump > "$flat/log.validate" 2>&1
then
    fail "the lake-at-rest checks pass without the bed term"
else
    pass "the lake-at-rest checks fail without the bed term ($(grep -c FAIL "$flat/log.validate") FAIL lines)"
fi

# Thacker's lens, one period
t="$runDir/shallowWater/thackerBasin"
newCase shallowWater/thackerBasin "$t"
/usr/bin/python3 "$t/thacker.py" bed "$t"
setEntry "$t/system/controlDict" endTime 2.0061
solve "$t" || exit 1
/usr/bin/python3 "$t/validate.py" --case "$t"

# ... and over a flat bed: the lens spreads as a dam break
tf="$runDir/flatBed/thackerBasin"
newCase shallowWater/thackerBasin "$tf"
/usr/bin/python3 "$tf/thacker.py" bed "$tf"
setEntry "$tf/system/controlDict" endTime 0.3
(cd "$tf" && runApplication blockMesh && runApplication sphSetParticles) \
    || { fail "flat-bed Thacker set-up"; exit 1; }
foamDictionary -entry bed -remove "$tf/constant/sphProperties" > /dev/null
(cd "$tf" && runApplication vhSPHFoam) || { fail "flat-bed Thacker run"; exit 1; }
if /usr/bin/python3 "$tf/validate.py" --case "$tf" > "$tf/log.validate" 2>&1
then
    fail "the Thacker checks pass without the bed term"
else
    pass "the Thacker checks fail without the bed term ($(grep -c FAIL "$tf/log.validate") FAIL lines)"
fi

# massMinDepth: the masses corrected only where the prescribed depth is at
# least it. The 1-D lake at rest in the parabolic basin (thackerBasin
# curved1D's set-up bed, two shorelines, bed seen through the kernel, 20 s
# of relaxation, run 5 s): with massMinDepth 0.3 (of 0.68 m) the relaxation
# comes to rest (in 1.9 s, measured) and eta deeper than 0.3 m stays flat to
# 1e-5 d_max (2.5e-6); the particles shallower keep the lattice's masses bit
# for bit; and the check bites: correcting every mass (no massMinDepth) the
# relaxation is not at rest in 20 s and the deep eta fails the bar, as it
# does with the lattice's masses (3.7e-5); massMinDepth without
# correctMasses is warned about, naming the entry
p="$runDir/massMinDepth"
export OMP_NUM_THREADS=1    # 172 particles: threads cost more than they give
parabolicLake()
{
    local d="$p/$1"; shift
    newCase shallowWater/thackerBasin/curved1D "$d"
    cp "$tut/thackerBasin/thacker.py" "$d/"
    foamDictionary -entry bed.sampling -add kernel "$d/constant/sphProperties" > /dev/null
    setEntry "$d/system/controlDict" endTime 5
    setEntry "$d/system/controlDict" writeInterval 1
    local e
    for e in "$@"
    do
        foamDictionary -entry "relaxation.${e%%=*}" -add "${e#*=}" "$d/system/sphSetParticlesDict" > /dev/null
    done
    (cd "$d" && /usr/bin/python3 thacker.py bed . --dim 1 --setup > /dev/null) \
        || { fail "massMinDepth: the set-up bed of $d"; return 1; }
    solve "$d"
}
parabolicLake lattice massMinDepth=0.3 || exit 1     # (warned and ignored)
parabolicLake deep correctMasses=yes massMinDepth=0.3 || exit 1
parabolicLake all correctMasses=yes || exit 1
/usr/bin/python3 - "$p" "$tut/scripts" <<'PY'
import sys, numpy as np
sys.path.insert(0, sys.argv[2])
import vhsphcase
def report(ok, what):
    print("%s 15-bed: massMinDepth: %s" % ("PASS" if ok else "FAIL", what))
def load(name):
    c = vhsphcase.Case(sys.argv[1] + "/" + name)
    out = []
    for t in c.times()[1:]:
        d = c.cloud(t, ["mass", "eta", "depth", "origId"])
        o = np.argsort(d["origId"])
        out.append({k: v[o] for k, v in d.items()})
    return out
def deepEta(states, dmin):
    worst = 0
    for d in states:
        dmax = d["depth"].max()
        # the prescribed depth, eta0 - b_I = depth - eta (eta0 = 0)
        deep = d["depth"] - d["eta"] >= dmin
        worst = max(worst, np.abs(d["eta"][deep]).max()/dmax)
    return worst
lat, deep, every = load("lattice"), load("deep"), load("all")
for name, states, expect in (("massMinDepth 0.3", deep, True),
                             ("every mass corrected", every, False),
                             ("the lattice's masses", lat, False)):
    e = deepEta(states, 0.3)
    report((e < 1e-5) == expect, "%s: eta deeper than 0.3 m %.2e d_max over 5 s (bar 1e-5: %s)"
           % (name, e, "must pass" if expect else "must fail"))
d1, l1 = deep[0], lat[0]
pres = d1["depth"] - d1["eta"]
same = d1["mass"] == l1["mass"]
nS, nD = int((pres < 0.28).sum()), int((pres > 0.32).sum())
report(nS > 0 and bool(same[pres < 0.28].all()),
       "the %d particles shallower than 0.28 m keep the lattice's masses bit for bit" % nS)
report(nD > 0 and bool((~same[pres > 0.32]).all()),
       "the %d deeper than 0.32 m are corrected" % nD)
PY
grep -q "(converged)" "$p/deep/log.sphSetParticles" \
    && pass "massMinDepth: massMinDepth 0.3 comes to rest ($(sed -n 's/.*after \([^ ]*\) s (.*/\1/p' "$p/deep/log.sphSetParticles") s)" \
    || fail "massMinDepth: massMinDepth 0.3 does not come to rest in 20 s (see $p/deep/log.sphSetParticles)"
grep -q "(converged)" "$p/all/log.sphSetParticles" \
    && fail "massMinDepth: every mass corrected comes to rest in 20 s (the check would not bite)" \
    || pass "massMinDepth: every mass corrected is not at rest in 20 s"
grep -q "particles in water shallower than massMinDepth 0.3 kept theirs" "$p/deep/log.sphSetParticles" \
    && pass "massMinDepth: the log says how many particles kept their masses" \
    || fail "massMinDepth: no count of the particles kept in $p/deep/log.sphSetParticles"
sed -n '/FOAM Warning/,/^$/p' "$p/lattice/log.sphSetParticles" | grep -q "massMinDepth in .*sphSetParticlesDict.* is used only with correctMasses yes" \
    && pass "massMinDepth: without correctMasses it is warned about" \
    || fail "massMinDepth: without correctMasses no warning naming it in $p/lattice/log.sphSetParticles"
