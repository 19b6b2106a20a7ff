#!/bin/bash
# circularDamDry, fast variant: dx = 0.025 (1257 particles), variable and
# constant h, to t = 0.6 s: neighbour counts, depth against the radial solution
. "$(dirname "$0")/lib.sh" "$1"

c="$runDir/shallowWater/circularDamDry"
newCase shallowWater/circularDamDry "$c"
setEntry "$c/system/sphSetParticlesDict" dx 0.025
solve "$c" || exit 1
mkdir -p "$c/constantH"
cp -r "$c"/system "$c"/constant "$c"/0 "$c/constantH/"
setEntry "$c/constantH/constant/sphProperties" smoothingLength constant
(cd "$c/constantH" && runApplication vhSPHFoam) || { fail "constant-h run"; exit 1; }
/usr/bin/python3 "$c/validate.py" --case "$c" --assert
/usr/bin/python3 "$VHSPH_TOP/tests/scripts/energyBudget.py" "$c/log.vhSPHFoam" 4.4e-4 "circularDamDry"
# the variable-h depth against the radial solution
/usr/bin/python3 - "$c" <<'PY'
import json, sys
r = json.load(open(sys.argv[1] + "/validation.json"))
l1 = r["variable"]["L1"]
ok = all(e < b for e, b in zip(l1, (0.028, 0.0125, 0.0066, 0.0043, 0.0022)))
print("%s circularDamDry: variable-h depth L1 against the radial solution below 1.5 times the errors measured (2.8%%, 1.25%%, 0.66%%, 0.43%%, 0.22%% at 0.1-0.6 s): %s"
      % ("PASS" if ok else "FAIL", " ".join("%.2e" % e for e in l1)))
c = r["constant"]["L1"]
print("INFO circularDamDry: constant-h depth L1: " + " ".join("%.2e" % e for e in c))
PY
