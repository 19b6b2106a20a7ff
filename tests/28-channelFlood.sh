#!/bin/bash
# A flood down a steep channel (tutorials/shallowWater/channelFlood): a DEM
# (raster bed, slope 0.015), Manning's n as a raster, a hydrograph (csvFile)
# at the inflow, a free outflow; writePrecision 17 (see 3.):
#   1. dx 0.04 and 0.02, to 40 s: Manning's uniform flow before the flood
#      (12 s) and after it (40 s) to 1e-3 of the normal depth and velocity,
#      the account of the mass to 1e-13 (validate.py); the flood's passage
#      against finite volumes (L1 at 16, 18, 20 s) converging: the error at
#      dx 0.04 more than 1.6 times that at 0.02 (first order; 1.92e-3 and
#      9.7e-4 measured), and within validate.py's bars at dx 0.02
#   2. the checks bite: without friction the uniform flow fails (the water
#      accelerates down the slope)
#   3. 2 ranks at dx 0.04: every particle (by origId) the serial run's, bit
#      for bit (exactPositions, U, rho); and at writePrecision 10 the
#      2-rank run warns that decomposePar rounded exactPositions
. "$(dirname "$0")/lib.sh" "$1"

if [ "$(id -u)" -eq 0 ]
then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

# prepare DIR DX: the tutorial at spacing DX, writePrecision 17
prepare()
{
    newCase shallowWater/channelFlood "$1"
    /usr/bin/python3 "$1/makeInputs.py" "$1" || fail "makeInputs.py in $1"
    setEntry "$1/system/sphSetParticlesDict" dx "$2"
    setEntry "$1/system/controlDict" writePrecision 17
}

# figure CASE KEY: a figure of CASE/validation.json (its key starting KEY)
figure()
{
    /usr/bin/python3 - "$1/validation.json" "$2" <<'PY'
import json, sys
f = json.load(open(sys.argv[1]))["figures"]
print("%.3e" % [v for k, v in f.items() if k.startswith(sys.argv[2])][0])
PY
}

# 1. Two spacings ------------------------------------------------------------
for dx in 0.04 0.02
do
    d="$runDir/dx$dx"
    prepare "$d" $dx
    solve "$d" || continue
    /usr/bin/python3 "$d/validate.py" "$d" > "$d/log.validate" 2>&1
    rc=$?
    for when in "before (t = 12 s)" "after (t = 40 s)"
    do
        for q in d u
        do
            v=$(figure "$d" "uniform flow $when: max |$q")
            check "dx $dx: uniform flow $when, max |$q - ${q}_n|/${q}_n $v (below 1e-3)" \
                /usr/bin/python3 -c "import sys; sys.exit(not $v < 1e-3)"
        done
    done
    v=$(figure "$d" "account")
    check "dx $dx: the account of the mass to 1e-13 ($v)" /usr/bin/python3 -c "import sys; sys.exit(not $v < 1e-13)"
    if [ $dx = 0.02 ]
    then
        check "dx 0.02: validate.py's bars (see $d/log.validate)" [ $rc = 0 ]
    fi
done
e04=$(figure "$runDir/dx0.04" "flood passage (t")
e02=$(figure "$runDir/dx0.02" "flood passage (t")
check "the flood's passage against finite volumes converges: L1 depth $e04 at dx 0.04, $e02 at 0.02 (ratio above 1.6)" \
    /usr/bin/python3 -c "import sys; sys.exit(not $e04/$e02 > 1.6)"

# 2. Without friction ----------------------------------------------------------
d="$runDir/noFriction"
prepare "$d" 0.04
setEntry "$d/constant/sphProperties" friction "{ type none; }"
if solve "$d"
then
    /usr/bin/python3 "$d/validate.py" "$d" > "$d/log.validate" 2>&1
    v=$(figure "$d" "uniform flow after (t = 40 s): max |u")
    check "without friction the uniform flow fails: max |u - u_n|/u_n $v at 40 s" \
        /usr/bin/python3 -c "import sys; sys.exit(not $v > 1e-2)"
fi

# 3. Two ranks -----------------------------------------------------------------
s="$runDir/dx0.04"
for prec in 17 10
do
    p="$runDir/np2-$prec"
    prepare "$p" 0.04
    setEntry "$p/system/controlDict" writePrecision $prec
    setEntry "$p/system/controlDict" endTime 20
    (cd "$p" && runApplication blockMesh && runApplication sphSetParticles \
        && runApplication decomposePar \
        && timeout 300 mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.vhSPHFoam 2>&1) \
        || { fail "2-rank run (see $p/log.*)"; continue; }
    if [ $prec = 17 ]
    then
        read -r verdict ns np <<< "$(sameAsSerial "$s" "$p" 20)"
        [ "$verdict" = equal ] && pass "2 ranks at t = 20 s: the $np particles the serial ones bit for bit" \
            || fail "2 ranks at t = 20 s: $verdict from the serial ($ns / $np particles)"
    else
        grep -q "decomposePar and reconstructPar write the particles' exactPositions with 10 digits" "$p/log.vhSPHFoam" \
            && pass "2 ranks at writePrecision 10: the warning that decomposePar rounded exactPositions" \
            || fail "2 ranks at writePrecision 10: no warning that decomposePar rounded exactPositions"
    fi
done
