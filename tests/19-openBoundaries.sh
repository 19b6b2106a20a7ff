#!/bin/bash
# Open boundaries (constant/sphProperties openBoundaries): the 1-D channel
# of tutorials/shallowWater/channelFlow, still water 0.1 m deep in 0 < x <
# 10 m, an inflow at x = 0 (depth 0.1 m, 2 m/s: Froude number 2) and a free
# outflow at x = 10 m, at dx 0.04 (the tutorial's 0.02 halved) for 10 s:
#   1. the steady state: in 1 < x < 9, depth and velocity within 0.1% of
#      the inflow's, and the mass fluxes in and out over t = 5-10 s (what
#      the boundaries counted) within 0.5% of rho_w d u and 0.2% of each
#      other (the mass per length of a lattice, m/dx, is rho/S with S the
#      kernel sum of the lattice, 1.0034 here: the fluxes are 1/S)
#   2. the account of the mass: at every write, the fluid mass summed from
#      the particles (mass, bufferOf) is the start's + in - out to 1e-13
#   3. a restart at t = 5 s (particles made and removed on either side of
#      it) ends bit for bit as the uninterrupted run (binary and ASCII 17)
#   4. 2 ranks against serial: the same particles (by origId), positions to
#      1e-9 of the channel's length, the same masses, the same counters and
#      next id on every rank
#      and a restart of the 2-rank run at t = 5 bit-exact on each rank
#   5. the 2-D channel (channelFlow/channel2D: 0.4 m wide, periodic across,
#      the boundaries segments) for 5 s: depth and velocity within 0.1% in
#      1 < x < 9, the account to 1e-13
. "$(dirname "$0")/lib.sh" "$1"

# Open MPI refuses root without these (CI runs as root)
if [ "$(id -u)" -eq 0 ]
then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

figures="$VHSPH_TOP/tests/scripts/openChannel.py"
compare="$VHSPH_TOP/tests/scripts/compareClouds.py"

# prepare DIR FORMAT END: the channel at dx 0.04 to END
prepare()
{
    newCase shallowWater/channelFlow "$1"
    setEntry "$1/system/sphSetParticlesDict" dx 0.04
    setEntry "$1/system/controlDict" endTime "$3"
    setEntry "$1/system/controlDict" writeInterval 1
    setEntry "$1/system/controlDict" writeFormat "$2"
    setEntry "$1/system/controlDict" writePrecision 17
    setEntry "$1/system/controlDict" functions "{}"
    (cd "$1" && runApplication blockMesh && runApplication sphSetParticles) \
        || { fail "set-up of $1"; return 1; }
}

# 1, 2. The steady state and the account -----------------------------------

s="$runDir/serial"
prepare "$s" binary 10 || exit 1
cp -r "$s" "$runDir/restarted"
cp -r "$s" "$runDir/np2"
cp -r "$s" "$runDir/np2restarted"
(cd "$s" && runApplication vhSPHFoam) || { fail "serial run"; exit 1; }

read -r tl nf ni derr uerr acc fin fout <<< "$(/usr/bin/python3 "$figures" "$s" 0.1 2 1 9 5)"
if /usr/bin/python3 -c "import sys; sys.exit(not ($derr < 1e-3 and $uerr < 1e-3))"
then
    pass "steady state at t = $tl: $ni fluid particles in 1 < x < 9 (of $nf), max |d - d_b|/d_b $derr, max |u - u_b|/u_b $uerr"
else
    fail "steady state at t = $tl: max |d - d_b|/d_b $derr, max |u - u_b|/u_b $uerr (bar 1e-3)"
fi
if /usr/bin/python3 -c "import sys; sys.exit(not (abs($fin - 1) < 0.005 and abs($fout - 1) < 0.005 and abs($fout - $fin) < 0.002))"
then
    pass "mass fluxes over t = 5-$tl: in $fin, out $fout of rho_w d u"
else
    fail "mass fluxes over t = 5-$tl: in $fin, out $fout of rho_w d u (bars 0.5%, in - out 0.2%)"
fi
created=$(sed -n 's/^ *created *\([0-9]*\);/\1/p' "$s/$tl/uniform/vhSPHState")
removed=$(sed -n 's/^ *removed *\([0-9]*\);/\1/p' "$s/$tl/uniform/vhSPHState")
if /usr/bin/python3 -c "import sys; sys.exit(not ($acc < 1e-13 and ${created:-0} > 0 and ${removed:-0} > 0))" \
    && ! grep -q "is not the start's plus" "$s/log.vhSPHFoam"
then
    pass "mass account: fluid = start + in - out to $acc (relative, every write; $created particles made, $removed removed)"
else
    fail "mass account: fluid - (start + in - out) $acc relative, $created made, $removed removed"
fi

# 3. Restart --------------------------------------------------------------

fields="positions U acceleration rho densityRate smoothingLength mass origId bufferOf"
restartPair()
{
    local label="$1" a="$2" b="$3" differ=""
    setEntry "$b/system/controlDict" endTime 5
    (cd "$b" && runApplication -s first vhSPHFoam) || { fail "$label first part"; return; }
    setEntry "$b/system/controlDict" endTime 10
    (cd "$b" && runApplication -s second vhSPHFoam) || { fail "$label second part"; return; }
    grep -q "Restart from the written state at time 5" "$b/log.vhSPHFoam.second" \
        || { fail "$label: the second part did not restart from t = 5"; return; }
    for f in $fields
    do
        cmp -s "$a/10/lagrangian/water/$f" "$b/10/lagrangian/water/$f" || differ="$differ $f"
    done
    cmp -s <(grep -v '^ *\(name\|index\)' "$a/10/uniform/vhSPHState") \
           <(grep -v '^ *\(name\|index\)' "$b/10/uniform/vhSPHState") || differ="$differ vhSPHState"
    local madeMid madeEnd
    madeMid=$(sed -n 's/^ *created *\([0-9]*\);/\1/p' "$b/5/uniform/vhSPHState")
    madeEnd=$(sed -n 's/^ *created *\([0-9]*\);/\1/p' "$b/10/uniform/vhSPHState")
    if [ -z "$differ" ] && [ "${madeEnd:-0}" -gt "${madeMid:-0}" ]
    then
        pass "$label: restarted at t = 5 (particles made by then $madeMid, by t = 10 $madeEnd), identical at t = 10 ($fields, vhSPHState)"
    else
        fail "$label: restarted run differs at t = 10 in:$differ (made $madeMid, $madeEnd)"
    fi
}
restartPair "restart, binary" "$s" "$runDir/restarted"

a="$runDir/ascii/full"
prepare "$a" ascii 10 || exit 1
cp -r "$a" "$runDir/ascii/restarted"
(cd "$a" && runApplication vhSPHFoam) || fail "ASCII run"
restartPair "restart, ASCII 17 digits" "$a" "$runDir/ascii/restarted"

# 4. Two ranks ------------------------------------------------------------

p="$runDir/np2"
cat > "$p/system/decomposeParDict" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method simple;
coeffs { n (2 1 1); order xyz; }
DICT
cp "$p/system/decomposeParDict" "$runDir/np2restarted/system/"
(cd "$p" && runApplication decomposePar \
    && timeout 300 mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.vhSPHFoam 2>&1) \
    || fail "2-rank run (see $p/log.*)"
read -r ns np dup miss dx du drho dmass <<< "$(/usr/bin/python3 "$compare" "$s" "$p" 10)"
pc=$(sed -n 's/^ *created *\([0-9]*\);/\1/p' "$p/processor0/10/uniform/vhSPHState")
pr=$(sed -n 's/^ *removed *\([0-9]*\);/\1/p' "$p/processor0/10/uniform/vhSPHState")
# every rank keeps the same account and next id (the serial run's)
accounts=$(for f in "$s/10/uniform/vhSPHState" "$p"/processor*/10/uniform/vhSPHState
do
    sed -n '/openBoundaries/,$p' "$f" | grep -E '^ *(created|removed|nextId) ' | tr -s ' ' | tr '\n' ' '
    echo
done | sort -u | wc -l)
if [ "$ns" = "$np" ] && [ "$dup" = 0 ] && [ "$miss" = 0 ] && [ "$pc" = "$created" ] && [ "$pr" = "$removed" ] \
    && [ "$accounts" = 1 ] \
    && /usr/bin/python3 -c "import sys; sys.exit(not ($dx < 1e-9 and $dmass < 1e-14))"
then
    pass "2 ranks vs serial at t = 10: $np particles, the same ids ($pc made, $pr removed on both; the counters and next id of each rank the serial run's), max |dx|/L $dx, max |dU|/Umax $du, max |drho|/rho $drho, mass $dmass"
else
    fail "2 ranks vs serial at t = 10: $accounts different accounts (serial, ranks), particles $ns/$np, twice $dup, missing $miss, made $created/$pc, removed $removed/$pr, |dx|/L $dx, mass $dmass"
fi

# A 2-rank restart at t = 5: each rank's files at t = 10 as the
# uninterrupted 2-rank run's
r="$runDir/np2restarted"
setEntry "$r/system/controlDict" endTime 5
(cd "$r" && runApplication decomposePar \
    && timeout 300 mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.vhSPHFoam.first 2>&1) \
    || fail "2-rank first part (see $r/log.*)"
setEntry "$r/system/controlDict" endTime 10
(cd "$r" && timeout 300 mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.vhSPHFoam.second 2>&1) \
    || fail "2-rank second part (see $r/log.*)"
differ=""
for proc in processor0 processor1
do
    for f in $fields
    do
        cmp -s "$p/$proc/10/lagrangian/water/$f" "$r/$proc/10/lagrangian/water/$f" || differ="$differ $proc/$f"
    done
    cmp -s <(grep -v '^ *\(name\|index\)' "$p/$proc/10/uniform/vhSPHState") \
           <(grep -v '^ *\(name\|index\)' "$r/$proc/10/uniform/vhSPHState") || differ="$differ $proc/vhSPHState"
done
if grep -q "Restart from the written state at time 5" "$r/log.vhSPHFoam.second" && [ -z "$differ" ]
then
    pass "2-rank restart at t = 5: each rank's files at t = 10 identical to the uninterrupted 2-rank run's"
else
    fail "2-rank restart at t = 5: differs in:${differ:- (no restart)}"
fi

# 5. The 2-D channel ---------------------------------------------------------

c="$runDir/channel2D"
rm -rf "$c"; mkdir -p "$c/0"
cp -r "$VHSPH_TOP/tutorials/shallowWater/channelFlow/channel2D/system" \
      "$VHSPH_TOP/tutorials/shallowWater/channelFlow/channel2D/constant" "$c/"
setEntry "$c/system/controlDict" endTime 5
setEntry "$c/system/controlDict" functions "{}"
if solve "$c"
then
    read -r tl nf ni derr uerr acc fin fout <<< "$(/usr/bin/python3 "$figures" "$c" 0.1 2 1 9 4)"
    if /usr/bin/python3 -c "import sys; sys.exit(not ($derr < 1e-3 and $uerr < 1e-3 and $acc < 1e-13))"
    then
        pass "2-D channel at t = $tl: $ni fluid particles in 1 < x < 9 (of $nf), max |d - d_b|/d_b $derr, max |u - u_b|/u_b $uerr, account $acc"
    else
        fail "2-D channel at t = $tl: max |d - d_b|/d_b $derr, max |u - u_b|/u_b $uerr (bars 1e-3), account $acc (1e-13)"
    fi
fi

# 6. The riemann boundary (incident wave in, outgoing waves out) -------------
#
# The 1-D channel with still water 0.1 m deep in 0 < x < 10 m (dx 0.04,
# c = sqrt(g d) = 0.990 m/s), a riemann boundary at x = 0 with the incident
# depth d_b(t) = 0.1 + a sin^2(pi t) for 0 < t < 1 s, and at x = 10 either
# a riemann boundary (d_b = 0.1) or a reflecting wall (symmetry plane):
#   a. still water (a = 0) stays still for 5 s: max |u| < 1e-3 c
#   b. a hump a = 1 mm entering: at x = 3 its crest within 2% of a and its
#      arrival within 2% of linear theory's 0.5 + x/c
#   c. the hump leaving at x = 10: the largest |d - 0.1| at x = 7 after it
#      has passed (10.5 < t < 15.5) over the incident crest there, the
#      reflection coefficient, below 0.2; with the wall above 0.8
#   d. a step to 0.11 m coming in (a mean flow 2 (c(0.11) - c(0.1)) =
#      0.048 m/s: particles join the fluid at x = 0 and leave into the
#      far buffer, which removes them): the account to 1e-13 at every
#      write, and a restart at t = 6 bit-exact at t = 12
waveCase="$VHSPH_TOP/tests/scripts/riemannCase.py"
wave="$VHSPH_TOP/tests/scripts/riemannWave.py"
# riemannPrepare DIR A FAR END WRITE [step]
riemannPrepare()
{
    newCase shallowWater/channelFlow "$1"
    /usr/bin/python3 "$waveCase" "$1" 0.1 "$2" 1 "$3" $6 || { fail "set-up of $1"; return 1; }
    setEntry "$1/system/sphSetParticlesDict" dx 0.04
    setEntry "$1/system/controlDict" endTime "$4"
    setEntry "$1/system/controlDict" writeInterval "$5"
    setEntry "$1/system/controlDict" writeFormat binary
    setEntry "$1/system/controlDict" writePrecision 17
    setEntry "$1/system/controlDict" functions "{}"
}
bar() { /usr/bin/python3 -c "import sys; sys.exit(not ($1))"; }

rs="$runDir/riemann/still"
riemannPrepare "$rs" 0 riemann 5 0.5 && solve "$rs" && {
    read -r umax acc _ <<< "$(/usr/bin/python3 "$wave" "$rs" 0.1 3 0 2 5)"
    if bar "$umax < 1e-3"
    then
        pass "riemann, still water for 5 s: max |u|/c $umax, account $acc"
    else
        fail "riemann, still water: max |u|/c $umax (bar 1e-3)"
    fi
}

rw="$runDir/riemann/wave"
rl="$runDir/riemann/wall"
riemannPrepare "$rw" 0.001 riemann 15.5 0.05 && solve "$rw"
riemannPrepare "$rl" 0.001 wall 15.5 0.05 && solve "$rl"
read -r _ _ a3 t3 _ <<< "$(/usr/bin/python3 "$wave" "$rw" 0.1 3 0 8 15.5)"
read -r _ _ a7 t7 r7 tr7 <<< "$(/usr/bin/python3 "$wave" "$rw" 0.1 7 0 10.5 15.5)"
read -r _ _ w7 _ rw7 trw7 <<< "$(/usr/bin/python3 "$wave" "$rl" 0.1 7 0 10.5 15.5)"
read -r ea et R Rw <<< "$(/usr/bin/python3 -c "
import math; c = math.sqrt(9.81*0.1)
print('%.4f %.4f %.3f %.3f' % ($a3/0.001 - 1, ($t3 - 0.5 - 3/c)/(3/c), $r7/$a7, $rw7/$w7))")"
if bar "abs($ea) < 0.02 and abs($et) < 0.02"
then
    pass "riemann, incoming hump at x = 3: crest $a3 m (error $ea of a), arrival $t3 s (error $et of x/c)"
else
    fail "riemann, incoming hump at x = 3: crest error $ea, arrival error $et (bars 2%)"
fi
if bar "$R < 0.2 and $Rw > 0.8"
then
    pass "riemann, the hump leaving: reflection coefficient $R (|d - d0| $r7 at t = $tr7 over the crest $a7), a wall's $Rw"
else
    fail "riemann, the hump leaving: reflection coefficient $R (bar 0.2), a wall's $Rw (bar 0.8)"
fi

rf="$runDir/riemann/step"
riemannPrepare "$rf" 0.01 riemann 12 1 step && {
    (cd "$rf" && runApplication blockMesh && runApplication sphSetParticles) || fail "set-up of $rf"
    cp -r "$rf" "$runDir/riemann/stepRestarted"
    (cd "$rf" && runApplication vhSPHFoam) || fail "riemann step run"
    read -r umax acc _ <<< "$(/usr/bin/python3 "$wave" "$rf" 0.1 3 0 2 12)"
    created=$(sed -n 's/^ *created *\([0-9]*\);/\1/p' "$rf/12/uniform/vhSPHState")
    removed=$(sed -n 's/^ *removed *\([0-9]*\);/\1/p' "$rf/12/uniform/vhSPHState")
    if bar "$acc < 1e-13 and ${created:-0} > 0 and ${removed:-0} > 0"
    then
        pass "riemann, a step coming in: account $acc at every write ($created particles made, $removed removed)"
    else
        fail "riemann, a step coming in: account $acc (bar 1e-13), $created made, $removed removed"
    fi
    b="$runDir/riemann/stepRestarted" differ=""
    setEntry "$b/system/controlDict" endTime 6
    (cd "$b" && runApplication -s first vhSPHFoam) || fail "riemann step first part"
    setEntry "$b/system/controlDict" endTime 12
    (cd "$b" && runApplication -s second vhSPHFoam) || fail "riemann step second part"
    for f in $fields
    do
        cmp -s "$rf/12/lagrangian/water/$f" "$b/12/lagrangian/water/$f" || differ="$differ $f"
    done
    cmp -s <(grep -v '^ *\(name\|index\)' "$rf/12/uniform/vhSPHState") \
           <(grep -v '^ *\(name\|index\)' "$b/12/uniform/vhSPHState") || differ="$differ vhSPHState"
    if grep -q "Restart from the written state at time 6" "$b/log.vhSPHFoam.second" && [ -z "$differ" ]
    then
        pass "riemann, restart at t = 6: identical at t = 12 ($fields, vhSPHState)"
    else
        fail "riemann, restart at t = 6: differs in:${differ:- (no restart)}"
    fi
}

# e. the step over 2 ranks against serial at t = 12 (the Shepard means are
#    sums over the ranks: every rank moves the buffer alike)
p="$runDir/riemann/stepNp2"
riemannPrepare "$p" 0.01 riemann 12 1 step && {
    cp "$runDir/np2/system/decomposeParDict" "$p/system/"
    (cd "$p" && runApplication blockMesh && runApplication sphSetParticles && runApplication decomposePar \
        && timeout 300 mpirun -np 2 --oversubscribe vhSPHFoam -parallel > log.vhSPHFoam 2>&1) \
        || fail "riemann 2-rank run (see $p/log.*)"
    read -r ns np dup miss dx du drho dmass <<< "$(/usr/bin/python3 "$compare" "$rf" "$p" 12)"
    if [ "$ns" = "$np" ] && [ "$dup" = 0 ] && [ "$miss" = 0 ] \
        && bar "$dx < 1e-9 and $dmass < 1e-14"
    then
        pass "riemann, 2 ranks vs serial at t = 12: $np particles, the same ids, max |dx|/L $dx, max |dU|/Umax $du, mass $dmass"
    else
        fail "riemann, 2 ranks vs serial at t = 12: particles $ns/$np, twice $dup, missing $miss, |dx|/L $dx, mass $dmass"
    fi
}
