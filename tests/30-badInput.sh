#!/bin/bash
# Bad input: the mistakes a new user makes in a case, one at a time.
#
# A good base case (damBreak1DLine, and circularDamWet at dx 0.2 where a
# 2-D case is needed) is prepared once; each mistake is a copy of it with
# one thing broken, run through vhSPHFoam or sphSetParticles.  A mistake
# PASSes only when the program
#   1. exits non-zero (within 20 s: a timeout or a crash is a FAIL),
#   2. says "FOAM FATAL" and names the offending file and the entry or field
#      (case-insensitive, in the text from "FOAM FATAL" on); for a cloud
#      file the field is the file, and where a generic message would leave
#      the user guessing (a list shorter than its count, a value not shown)
#      the message must also say what is wrong,
#   3. writes nothing: the case's listing and the checksums of every file
#      under 0/ are as before, and no vhSPH-writing-* directory is left.
# The unmodified base runs too and must exit 0 and write its time
# directories, to show that the checks tell good from bad.
. "$(dirname "$0")/lib.sh" "$1"

maxSeconds=20
nMistakes=0
nGood=0

#------------------------------------------------------------------------------
# Helpers

# A FoamFile dictionary: foamFile FILE CLASS LOCATION OBJECT, body on stdin
foamFile()
{
    {
        printf 'FoamFile\n{\n    version     2.0;\n    format      ascii;\n'
        printf '    class       %s;\n    location    "%s";\n    object      %s;\n}\n\n' \
            "$2" "$3" "$4"
        cat
    } > "$1"
}

# The state a run must not touch: the entries of the case (without the
# logs) and the checksums of every file under 0/ (one find: the machine may
# be busy, and processes cost)
snapshot()
{
    find "$1" -mindepth 1 \
        \( -path "$1/0/*" -type f -exec md5sum {} + \) \
     -o \( -path "$1/*/*" ! -path "$1/0/*" -prune \) \
     -o \( -path "$1/*" ! -path "$1/*/*" ! -name 'log.*' -printf '%P\n' \)
}

# A fresh copy of base directory $1 as case $c (numbered: the names of the
# case and its files must not be what the checks look for in the messages)
newMistake()
{
    nMistakes=$((nMistakes + 1))
    c="$runDir/cases/$(printf 'm%03d' "$nMistakes")"
    rm -rf "$c"
    mkdir -p "$runDir/cases"
    cp -r "$1" "$c"
    mistakeBase="$1"
    props="$c/constant/sphProperties"
    ctrl="$c/system/controlDict"
    setd="$c/system/sphSetParticlesDict"
    cloud="$c/0/lagrangian/water"
}

# runIn DIR APP: run APP in DIR, log to DIR/log.APP; sets rc, seconds and
# timedOut (killed after maxSeconds)
runIn()
{
    local t0="$EPOCHREALTIME"
    (cd "$1" && timeout -k 5 "$maxSeconds" "$2" > "log.$2" 2>&1 < /dev/null)
    rc=$?
    local ms=$(( (${EPOCHREALTIME/./} - ${t0/./})/1000 ))
    seconds="$((ms/1000)).$(( (ms % 1000)/100 ))"
    timedOut=$(( rc == 124 || ms >= 1000*maxSeconds ))
}

# badRun NAME APP FILE ENTRY: run APP in $c and check the three conditions;
# FILE and ENTRY are extended regular expressions that the fatal message
# must match (case-insensitive)
badRun()
{
    local name="$1" app="$2" file="$3" key="$4"
    local before after msg
    local why=()
    if diff -rq -x 'log.*' "$mistakeBase" "$c" > /dev/null
    then
        fail "$name: the case is the same as its base (the script did not make the mistake)"
        return
    fi
    before=$(snapshot "$c")
    runIn "$c" "$app"
    after=$(snapshot "$c")
    msg=$(sed -n '/FOAM FATAL/,$p' "$c/log.$app")

    if [ "$timedOut" -eq 1 ]
    then
        why+=("timed out after $maxSeconds s (exit status $rc)")
    elif [ "$rc" -eq 0 ]
    then
        why+=("exit status 0")
    elif [ "$rc" -gt 128 ]
    then
        why+=("crashed (exit status $rc, signal $((rc - 128)))")
    fi
    if [ -z "$msg" ]
    then
        why+=("no FOAM FATAL message")
    else
        [[ ${msg,,} =~ ${file,,} ]] || why+=("message does not name the file /$file/")
        [[ ${msg,,} =~ ${key,,} ]] || why+=("message does not name the entry /$key/")
    fi
    if [ "$before" != "$after" ]
    then
        why+=("wrote files: $(diff <(echo "$before") <(echo "$after") \
            | sed -n 's/^> //p' | awk '{print $NF}' | tr '\n' ' ')")
    fi
    if [ -n "$(find "$c" -maxdepth 1 -name 'vhSPH-writing-*')" ]
    then
        why+=("left a vhSPH-writing-* directory")
    fi

    local where="$app in $(basename "$c"), ${seconds} s"
    if [ "${#why[@]}" -eq 0 ]
    then
        pass "$name ($where)"
    else
        local IFS=';'
        fail "$name ($where): ${why[*]}"
        unset IFS
        if [ -n "$msg" ]
        then
            echo "$msg" | grep -v '^ *$' | head -12 | sed 's/^/    | /'
        else
            tail -8 "$c/log.$app" | sed 's/^/    | /'
        fi
    fi
}

# goodRun NAME APP DIR [TIME...]: APP must exit 0 in DIR without a fatal
# message and write the given time directories (their cloud positions),
# and the write check of badRun must see that it wrote
goodRun()
{
    local name="$1" app="$2" dir="$3"
    shift 3
    local before after
    local why=()
    nGood=$((nGood + 1))
    before=$(snapshot "$dir")
    runIn "$dir" "$app"
    after=$(snapshot "$dir")
    [ "$rc" -eq 0 ] || why+=("exit status $rc")
    [ "$timedOut" -eq 0 ] || why+=("timed out after $maxSeconds s")
    grep -q "FOAM FATAL" "$dir/log.$app" && why+=("FOAM FATAL in the log")
    for t in "$@"
    do
        [ -f "$dir/$t/lagrangian/water/positions" ] || why+=("no $t/lagrangian/water/positions")
    done
    [ "$before" != "$after" ] || why+=("the write check saw nothing written")
    [ -z "$(find "$dir" -maxdepth 1 -name 'vhSPH-writing-*')" ] \
        || why+=("left a vhSPH-writing-* directory")
    if [ "${#why[@]}" -eq 0 ]
    then
        pass "good: $name ($app, ${seconds} s)"
    else
        local IFS=';'
        fail "good: $name ($app): ${why[*]}"
        unset IFS
        tail -15 "$dir/log.$app" | sed 's/^/    | /'
        return 1
    fi
}

rmEntry() { foamDictionary -entry "$2" -remove "$1" > /dev/null; }

walls() { foamFile "$c/constant/sphWalls" dictionary constant sphWalls; }
cloudFile() { foamFile "$cloud/$1" "$2" 0/lagrangian/water "$1"; }

# particleLine FILE K: the line number of particle K (from 0) of a
# positions file
particleLine()
{
    echo $(( $(grep -n '^($' "$1" | head -1 | cut -d: -f1) + 1 + $2 ))
}

# A scalar field of the 1-D base written out value by value
listOf()
{
    local n="$1" value="$2"
    echo "$n"
    echo "("
    for ((i = 0; i < n; ++i)); do echo "$value"; done
    echo ")"
}


#------------------------------------------------------------------------------
# The good base cases

b1="$runDir/base1D"
newCase shallowWater/damBreak1DLine "$b1"
setEntry "$b1/system/controlDict" endTime 0.01
setEntry "$b1/system/controlDict" writeInterval 0.005
(cd "$b1" && runApplication blockMesh) || { fail "blockMesh of the 1-D base"; exit 1; }
rm -rf "$b1/0"/*
goodRun "1-D base cloud" sphSetParticles "$b1" 0 || exit 1

b2="$runDir/base2D"
newCase shallowWater/circularDamWet "$b2"
setEntry "$b2/system/sphSetParticlesDict" dx 0.2
setEntry "$b2/system/controlDict" endTime 0.01
setEntry "$b2/system/controlDict" writeInterval 0.005
(cd "$b2" && runApplication blockMesh) || { fail "blockMesh of the 2-D base"; exit 1; }
rm -rf "$b2/0"/*
goodRun "2-D base cloud" sphSetParticles "$b2" 0 || exit 1

# Bases without a cloud, for sphSetParticles (a cloud must not appear)
b1e="$runDir/base1Dempty"
cp -r "$b1" "$b1e"
rm -rf "$b1e"/0/* "$b1e"/log.*
b2e="$runDir/base2Dempty"
cp -r "$b2" "$b2e"
rm -rf "$b2e"/0/* "$b2e"/log.*
rm -f "$b1"/log.* "$b2"/log.*

# The solver on the good bases (copies: the bases stay at time 0)
good="$runDir/good1D"
cp -r "$b1" "$good"
goodRun "unmodified 1-D base, two writes" vhSPHFoam "$good" 0.005 0.01
good="$runDir/good2D"
cp -r "$b2" "$good"
goodRun "unmodified 2-D base, two writes" vhSPHFoam "$good" 0.005 0.01

# positions edited after sphSetParticles wrote exactPositions beside them:
# the edit wins, with a warning naming exactPositions
good="$runDir/editedPositions"
cp -r "$b2" "$good"
/usr/bin/python3 - "$good/0/lagrangian/water/positions" <<'PY'
import re, sys
path = sys.argv[1]
text = open(path).read()
rows = list(re.finditer(r"^\((\S+) (\S+) (\S+)\) (\d+)$", text, re.M))
m = rows[5]
line = "(%r %s %s) %s" % (float(m.group(1)) + 0.01, m.group(2), m.group(3), m.group(4))
open(path, "w").write(text[:m.start()] + line + text[m.end():])
PY
if goodRun "positions edited after exactPositions was written" vhSPHFoam "$good" 0.005
then
    if grep -q "exactPositions.* are more than" "$good/log.vhSPHFoam" \
        && grep -q "1 of the" "$good/log.vhSPHFoam"
    then
        pass "edited positions: the warning names exactPositions and the one particle edited"
    else
        fail "edited positions: no warning naming exactPositions and 1 particle (see $good/log.vhSPHFoam)"
    fi
fi


#------------------------------------------------------------------------------
# constant/sphProperties (vhSPHFoam)

newMistake "$b1"; rmEntry "$props" nDimensions
badRun "sphProperties: nDimensions missing" vhSPHFoam sphProperties nDimensions

newMistake "$b1"; setEntry "$props" nDimensions 4
badRun "sphProperties: nDimensions 4" vhSPHFoam sphProperties nDimensions

newMistake "$b1"; setEntry "$props" nDimensions 2
badRun "sphProperties: nDimensions 2 on the 1-D mesh" vhSPHFoam sphProperties nDimensions

newMistake "$b1"; setEntry "$props" nDimensions 1.5
badRun "sphProperties: nDimensions 1.5" vhSPHFoam sphProperties nDimensions

newMistake "$b1"; rmEntry "$props" nDimensions; setEntry "$props" nDimension 1
badRun "sphProperties: nDimension (misspelt, required)" vhSPHFoam sphProperties nDimension

newMistake "$b1"; setEntry "$props" kernel cubicSplin
badRun "sphProperties: kernel cubicSplin (unknown)" vhSPHFoam sphProperties "kernel.*cubicSplin|cubicSplin.*kernel"

newMistake "$b1"; rmEntry "$props" kernel
badRun "sphProperties: kernel missing" vhSPHFoam sphProperties kernel

newMistake "$b1"; sed -i 's/^\(kernel *cubicSpline\);/\1/' "$props"
badRun "sphProperties: no ';' after 'kernel cubicSpline'" vhSPHFoam sphProperties kernel

newMistake "$b1"; rmEntry "$props" hRatio; setEntry "$props" hRatoi 1.3
badRun "sphProperties: hRatoi 1.3 (misspelt, optional)" vhSPHFoam sphProperties hRatoi

newMistake "$b1"; sed -i 's/^density$/densty/' "$props"
badRun "sphProperties: densty {...} (misspelt, optional)" vhSPHFoam sphProperties densty

newMistake "$b1"; setEntry "$props" gravity "(0 0 -9.81)"
badRun "sphProperties: unknown entry gravity" vhSPHFoam sphProperties gravity

newMistake "$b1"; setEntry "$props" hRatio 0
badRun "sphProperties: hRatio 0" vhSPHFoam sphProperties hRatio

newMistake "$b1"; setEntry "$props" hRatio -1
badRun "sphProperties: hRatio -1" vhSPHFoam sphProperties hRatio

newMistake "$b1"; setEntry "$props" hRatio large
badRun "sphProperties: hRatio large (a word)" vhSPHFoam sphProperties hRatio

newMistake "$b1"; setEntry "$props" smoothingLength varible
badRun "sphProperties: smoothingLength varible" vhSPHFoam sphProperties smoothingLength

newMistake "$b1"; setEntry "$props" wallCorrection exakt
badRun "sphProperties: wallCorrection exakt (unknown)" vhSPHFoam sphProperties wallCorrection

newMistake "$b1"; setEntry "$props" wallCorrection paperFit
badRun "sphProperties: wallCorrection paperFit in 1-D" vhSPHFoam sphProperties wallCorrection

newMistake "$b1"; setEntry "$props" meshFields "(depht U)"
badRun "sphProperties: meshFields (depht U) (unknown field)" vhSPHFoam sphProperties "meshFields.*depht|depht.*meshFields"

newMistake "$b1"; setEntry "$props" meshFields depth
badRun "sphProperties: meshFields depth (a word, not a list)" vhSPHFoam sphProperties meshFields

newMistake "$b1"; setEntry "$props" meshFields "(U U)"
badRun "sphProperties: meshFields (U U) (listed twice)" vhSPHFoam sphProperties meshFields

newMistake "$b1"; setEntry "$props" density/tolerance 0
badRun "sphProperties: density tolerance 0" vhSPHFoam sphProperties tolerance

newMistake "$b1"; setEntry "$props" density/tolerance -1e-12
badRun "sphProperties: density tolerance -1e-12" vhSPHFoam sphProperties tolerance

newMistake "$b1"; setEntry "$props" density/maxIterations 0
badRun "sphProperties: density maxIterations 0" vhSPHFoam sphProperties maxIterations

newMistake "$b1"; setEntry "$props" density/maxIterations 2.5
badRun "sphProperties: density maxIterations 2.5" vhSPHFoam sphProperties maxIterations

newMistake "$b1"; setEntry "$props" density/minH -0.01
badRun "sphProperties: density minH -0.01" vhSPHFoam sphProperties minH

newMistake "$b1"; setEntry "$props" density/minH small
badRun "sphProperties: density minH small (a word)" vhSPHFoam sphProperties minH

newMistake "$b1"; setEntry "$props" density/maxH 0
badRun "sphProperties: density maxH 0" vhSPHFoam sphProperties maxH

newMistake "$b1"; setEntry "$props" density/maxH -0.05
badRun "sphProperties: density maxH -0.05" vhSPHFoam sphProperties maxH

newMistake "$b1"; setEntry "$props" density/minH 0.05; setEntry "$props" density/maxH 0.02
badRun "sphProperties: density minH 0.05 above maxH 0.02" vhSPHFoam sphProperties minH
newMistake "$b1"; setEntry "$props" density/minHBlend 0.3
badRun "sphProperties: density minHBlend 0.3 without minH" vhSPHFoam sphProperties minHBlend
newMistake "$b1"; setEntry "$props" density/minH 0.02; setEntry "$props" density/minHBlend 1.5
badRun "sphProperties: density minHBlend 1.5 (above 0.9)" vhSPHFoam sphProperties minHBlend

newMistake "$b1"; setEntry "$props" density/minh 0.02
badRun "sphProperties: density minh 0.02 (misspelt)" vhSPHFoam sphProperties minh

newMistake "$b1"; setEntry "$props" density 1e-12
badRun "sphProperties: density 1e-12 (not a dictionary)" vhSPHFoam sphProperties density

newMistake "$b1"; setEntry "$props" neighbourMargin 2
badRun "sphProperties: neighbourMargin 2" vhSPHFoam sphProperties neighbourMargin

newMistake "$b1"; setEntry "$props" neighbourSkin -0.1
badRun "sphProperties: neighbourSkin -0.1" vhSPHFoam sphProperties neighbourSkin

newMistake "$b1"; setEntry "$props" neighbourSkin yes
badRun "sphProperties: neighbourSkin yes (not a number)" vhSPHFoam sphProperties neighbourSkin

newMistake "$b1"; setEntry "$props" wallBarrier -0.25
badRun "sphProperties: wallBarrier -0.25" vhSPHFoam sphProperties wallBarrier

newMistake "$b1"; rmEntry "$props" equationOfState
badRun "sphProperties: equationOfState missing" vhSPHFoam sphProperties equationOfState

newMistake "$b1"; setEntry "$props" equationOfState/type shallowWatr
badRun "sphProperties: equationOfState type shallowWatr" vhSPHFoam sphProperties "equationOfState|shallowWatr"

newMistake "$b1"; setEntry "$props" equationOfState/rhoW -1000
badRun "sphProperties: shallowWater rhoW -1000" vhSPHFoam sphProperties rhoW

newMistake "$b1"; rmEntry "$props" equationOfState/rhoW; setEntry "$props" equationOfState/rhow 1000
badRun "sphProperties: shallowWater rhow (misspelt)" vhSPHFoam sphProperties rhow

newMistake "$b1"; setEntry "$props" equationOfState "{ type tait; rho0 1000; }"
badRun "sphProperties: tait without c0" vhSPHFoam sphProperties c0

newMistake "$b1"; setEntry "$props" equationOfState "{ type tait; rho0 1000; c0 20; gamma 1; }"
badRun "sphProperties: tait gamma 1" vhSPHFoam sphProperties gamma

newMistake "$b1"; setEntry "$props" equationOfState "{ type idealGas; gamma 1.4; rho0 1; }"
badRun "sphProperties: idealGas without p0" vhSPHFoam sphProperties p0

newMistake "$b1"; setEntry "$props" dissipation/type viscous
badRun "sphProperties: dissipation type viscous (unknown)" vhSPHFoam sphProperties "dissipation|viscous"

newMistake "$b1"; setEntry "$props" dissipation "{ type newtonian; nu 0; }"
badRun "sphProperties: newtonian nu 0" vhSPHFoam sphProperties nu

newMistake "$b1"; setEntry "$props" dissipation "{ type newtonian; }"
badRun "sphProperties: newtonian without nu" vhSPHFoam sphProperties nu

newMistake "$b1"; setEntry "$props" dissipation "{ type artificialViscosity; }"
badRun "sphProperties: artificialViscosity without alpha" vhSPHFoam sphProperties alpha

newMistake "$b1"; setEntry "$props" dissipation "{ type artificialViscosity; alpha -0.1; }"
badRun "sphProperties: artificialViscosity alpha -0.1" vhSPHFoam sphProperties alpha

# Bed friction (sphFriction)
newMistake "$b1"; setEntry "$props" friction "{ type manninng; n 0.03; }"
badRun "sphProperties: friction type manninng (unknown)" vhSPHFoam sphProperties "friction.*manninng|manninng.*friction"

newMistake "$b1"; setEntry "$props" friction "{ type manning; n -0.03; }"
badRun "sphProperties: manning n -0.03" vhSPHFoam "sphProperties.friction" "'n'.*-0.03"

newMistake "$b1"; setEntry "$props" friction "{ type manning; }"
badRun "sphProperties: manning without n" vhSPHFoam "sphProperties.friction" "'n'"

newMistake "$b1"; setEntry "$props" friction "{ type manning; N 0.03; }"
badRun "sphProperties: manning N 0.03 (misspelt)" vhSPHFoam "sphProperties.friction" "'N'"

newMistake "$b1"; setEntry "$props" friction "{ type chezy; C -50; }"
badRun "sphProperties: chezy C -50" vhSPHFoam "sphProperties.friction" "'C'.*-50"

newMistake "$b1"; setEntry "$props" friction "{ type chezy; C 0; }"
badRun "sphProperties: chezy C 0" vhSPHFoam "sphProperties.friction" "'C'.*positive"

newMistake "$b1"; setEntry "$props" friction "{ type manning; n { type raster; file \"constant/n.asc\"; } }"
printf 'ncols 3\nnrows 2\nxllcorner -1\nyllcorner -1\ncellsize 7\n0.03 0.03 0.03\n0.03 -0.01 0.03\n' > "$c/constant/n.asc"
badRun "sphProperties: manning n raster with a node -0.01" vhSPHFoam "n\.asc" "'n'.*-0.01"

newMistake "$b1"; setEntry "$props" friction "{ type manning; n { type raster; file \"constant/n.asc\"; } }"
printf 'ncols 2\nnrows 2\nxllcorner -1\nyllcorner -1\ncellsize 2\n0.03 0.03\n0.03 0.03\n' > "$c/constant/n.asc"
badRun "sphProperties: manning n raster that does not cover the domain" vhSPHFoam "n\.asc" "'n'.*cover"

newMistake "$b1"; setEntry "$props" friction "{ type manning; n { type raster; file \"constant/nn.asc\"; } }"
badRun "sphProperties: manning n raster file missing" vhSPHFoam "nn\.asc" "'file'"

newMistake "$b1"; setEntry "$props" friction "{ type manning; n { type plane; gradient (0 0 0); } }"
badRun "sphProperties: manning n { type plane; } (only raster)" vhSPHFoam "sphProperties.friction.n" "'type'.*plane"

# Bed elevation (sphBed) from a raster: the mistakes a DEM brings (issue 14,
# item 8).  The 1-D base spans x in [-0.1, 12]; a good grid of 3 cells of 7
# m from x = -1 covers it (and runs, below), each mistake breaks one thing
bedFile()
{
    setEntry "$props" bed "{ type raster; file \"constant/$1\"; }"
    printf -- "$2" > "$c/constant/$1"
}
ascHeader='ncols 3\nnrows 1\nxllcorner -1\nyllcorner -1\ncellsize 7\n'

newMistake "$b1"; bedFile bed.asc "${ascHeader}NODATA_value -9999\n0 -9999 0\n"
badRun "bed raster: a missing value (NODATA_value) in the DEM" vhSPHFoam "bed\.asc" "NODATA_value.*missing value.*row 1, column 2"

newMistake "$b1"; bedFile bed.asc 'nrows 1\nxllcorner -1\nyllcorner -1\ncellsize 7\n0 0 0\n'
badRun "bed raster: ncols missing from the header" vhSPHFoam "bed\.asc" "ncols.*missing from the header"

newMistake "$b1"; bedFile bed.asc 'ncols 3\nnrows 1\nxllcentre -1\nyllcorner -1\ncellsize 7\n0 0 0\n'
badRun "bed raster: header entry xllcentre (misspelt)" vhSPHFoam "bed\.asc" "line 3.*xllcentre.*not an ESRI ASCII grid header entry"

newMistake "$b1"; bedFile bed.asc 'ncols 3\nnrows 1\nxllcorner -1\nyllcorner -1\ncellsize -7\n0 0 0\n'
badRun "bed raster: cellsize -7" vhSPHFoam "bed\.asc" "cellsize.*positive.*-7"

newMistake "$b1"; bedFile bed.asc "${ascHeader}0 0\n"
badRun "bed raster: 2 values for 3 x 1" vhSPHFoam "bed\.asc" "ncols and nrows.*2 values"

newMistake "$b1"; bedFile bed.asc "${ascHeader}0 0.0l 0\n"
badRun "bed raster: a value that is not a number" vhSPHFoam "bed\.asc" "value 2.*'0.0l' is not a number"

newMistake "$b1"; bedFile bed.asc 'ncols 2\nnrows 1\nxllcorner -1\nyllcorner -1\ncellsize 2\n0 0\n'
badRun "bed raster: a grid that does not cover the domain" vhSPHFoam "bed\.asc" "does not cover the domain.*x in \[-1, 3\]"

newMistake "$b1"; setEntry "$props" bed "{ type raster; file \"constant/dem.asc\"; }"
badRun "bed raster: the file is not there" vhSPHFoam "dem\.asc" "'file'.*no file"

newMistake "$b1"; bedFile bed.grd "${ascHeader}0 0 0\n"
badRun "bed raster: an extension that does not tell the format" vhSPHFoam "sphProperties" "format.*esriAscii or xyz"

newMistake "$b1"; bedFile bed.xyz '-1 0 0\n5 0 0\n14 0 0\n'
badRun "bed point list: points not on a regular grid" vhSPHFoam "bed\.xyz" "x.*not on a regular grid"

newMistake "$b1"; bedFile bed.xyz '-1 -1 0\n10 -1 0\n21 -1 0\n-1 1 0\n21 1 0\n'
badRun "bed point list: a grid node missing" vhSPHFoam "bed\.xyz" "x y b.*no point at the grid node \(10 1\)"

newMistake "$b1"; bedFile bed.xyz '-1 0 0\n10 0 0\n10 0 0.1\n21 0 0\n'
badRun "bed point list: a point given twice" vhSPHFoam "bed\.xyz" "line 3.*given twice.*line 2"

newMistake "$b1"; setEntry "$props" bed "{ type rastr; file \"constant/bed.asc\"; }"
badRun "sphProperties: bed type rastr (unknown)" vhSPHFoam sphProperties "rastr"

# How the particles see the bed (bedSampling): an unknown sampling, a
# quadrature spacing out of range
newMistake "$b1"; bedFile bed.asc "${ascHeader}0 0 0\n"
setEntry "$props" bed.sampling kernal
badRun "sphProperties: bed sampling kernal (unknown)" vhSPHFoam sphProperties "sampling.*kernal"
newMistake "$b1"; bedFile bed.asc "${ascHeader}0 0 0\n"
setEntry "$props" bed.sampling kernel
setEntry "$props" bed.samplingSpacing 0
badRun "sphProperties: bed samplingSpacing 0" vhSPHFoam sphProperties "samplingSpacing"

# A bed surface (triSurface, read by OpenFOAM's readers): facets over x in
# [x0, x1], y in [-1, 1] as an ASCII STL
stlStrip()
{
    local x0="$1" x1="$2"
    printf 'facet normal 0 0 1\n outer loop\n  vertex %s -1 0\n  vertex %s -1 0\n  vertex %s 1 0\n endloop\nendfacet\n' "$x0" "$x1" "$x1"
    printf 'facet normal 0 0 1\n outer loop\n  vertex %s -1 0\n  vertex %s 1 0\n  vertex %s 1 0\n endloop\nendfacet\n' "$x0" "$x1" "$x0"
}
bedSurface()
{
    local file="$1" options="$2"
    shift 2
    setEntry "$props" bed "{ type triSurface; file \"$file\"; $options }"
    mkdir -p "$c/constant/triSurface"
    {
        echo "solid bed"
        while [ $# -gt 0 ]; do stlStrip "$1" "$2"; shift 2; done
        echo "endsolid bed"
    } > "$c/constant/triSurface/$file"
}

newMistake "$b1"; bedSurface bed.stl "cellSize 0.1;" -1 5 6 20
badRun "bed surface: a gap between its facets over the domain" vhSPHFoam "bed\.stl" "'file'.*does not cover the domain.*no triangle lies over \(5\.[0-9]+ 0\)"

newMistake "$b1"; bedSurface bed.stl "" -1 20
badRun "bed surface: cellSize missing" vhSPHFoam "sphProperties" "cellSize"

newMistake "$b1"; bedSurface bed.stl "cellSize -0.1;" -1 20
badRun "bed surface: cellSize -0.1" vhSPHFoam "sphProperties" "cellSize.*-0.1"

newMistake "$b1"; setEntry "$props" bed "{ type triSurface; file \"dem.stl\"; cellSize 0.1; }"
badRun "bed surface: the file is not there" vhSPHFoam "dem\.stl" "'file'"

newMistake "$b1"; bedSurface bed.stk "cellSize 0.1;" -1 20
badRun "bed surface: an extension no surface reader knows" vhSPHFoam "bed\.stk" "'file' of the bed.*extension 'stk'.*they read.*stl"

newMistake "$b1"; bedSurface bed.stl "cellSize 0.1;" -1 20
sed -i '0,/vertex -1 -1 0/s//vertex -1 -1 zero/' "$c/constant/triSurface/bed.stl"
badRun "bed surface: an STL vertex that is not a number" vhSPHFoam "bed\.stl" "'file' of the bed.*line 4.*found 'zero'"

# and the good grid, as an ESRI grid and as a point list, runs
good="$runDir/goodBedAsc"
cp -r "$b1" "$good"
setEntry "$good/constant/sphProperties" bed "{ type raster; file \"constant/bed.asc\"; }"
printf "${ascHeader}NODATA_value -9999\n0 0.001 0\n" > "$good/constant/bed.asc"
goodRun "1-D base over a raster bed (ESRI grid)" vhSPHFoam "$good" 0.005 0.01
good="$runDir/goodBedXyz"
cp -r "$b1" "$good"
setEntry "$good/constant/sphProperties" bed "{ type raster; file \"constant/bed.xyz\"; }"
printf -- '-1 0 0\n10 0 0.001\n21 0 0\n' > "$good/constant/bed.xyz"
goodRun "1-D base over a raster bed (x y b points)" vhSPHFoam "$good" 0.005 0.01
good="$runDir/goodBedStl"
cp -r "$b1" "$good"
c="$good"; props="$good/constant/sphProperties"
bedSurface bed.stl "cellSize 0.1;" -1 5 5 20
goodRun "1-D base over a bed surface (STL of 4 facets)" vhSPHFoam "$good" 0.005 0.01

newMistake "$b1"; setEntry "$props" equationOfState "{ type tait; rho0 1000; c0 20; gamma 7; }"
setEntry "$props" friction "{ type manning; n 0.03; }"
badRun "sphProperties: manning friction with tait" vhSPHFoam sphProperties "friction.*tait"

newMistake "$b1"; setEntry "$props" periodic "{ y 1; }"
badRun "sphProperties: periodic y in 1-D" vhSPHFoam sphProperties periodic

newMistake "$b1"; setEntry "$props" periodic "{ x -5; }"
badRun "sphProperties: periodic length -5" vhSPHFoam sphProperties periodic

newMistake "$b1"; setEntry "$props" periodic "{ x (5 1); }"
badRun "sphProperties: periodic range (5 1)" vhSPHFoam sphProperties periodic

newMistake "$b1"; setEntry "$props" periodic "{ x 0.01; }"
badRun "sphProperties: periodic length 0.01 (shorter than the kernel)" vhSPHFoam sphProperties periodic

newMistake "$b1"; setEntry "$props" checks "{ wallCrossing ignore; }"
badRun "sphProperties: checks wallCrossing ignore" vhSPHFoam sphProperties wallCrossing

newMistake "$b1"; setEntry "$props" checks "{ wallCrosing warn; }"
badRun "sphProperties: checks wallCrosing (misspelt)" vhSPHFoam sphProperties wallCrosing

newMistake "$b1"; setEntry "$props" checks "{ minDeltaTRatio 2; }"
badRun "sphProperties: checks minDeltaTRatio 2" vhSPHFoam sphProperties minDeltaTRatio

newMistake "$b1"; setEntry "$props" cloudName waters
badRun "sphProperties: cloudName waters (no such cloud)" vhSPHFoam sphProperties cloudName

newMistake "$b1"; rm "$props"
badRun "sphProperties: file missing" vhSPHFoam sphProperties sphProperties


#------------------------------------------------------------------------------
# constant/g (vhSPHFoam)

newMistake "$b1"; setEntry "$c/constant/g" value "(0 0 0)"
badRun "g: zero gravity for shallow water" vhSPHFoam "constant/g|/g\b" "gravity"

newMistake "$b1"; setEntry "$c/constant/g" value "(0 -9.81)"
badRun "g: value with two components" vhSPHFoam "constant/g" value


#------------------------------------------------------------------------------
# system/controlDict (vhSPHFoam)

newMistake "$b1"; setEntry "$ctrl" maxCo 0
badRun "controlDict: maxCo 0" vhSPHFoam controlDict maxCo

newMistake "$b1"; setEntry "$ctrl" maxCo 2
badRun "controlDict: maxCo 2" vhSPHFoam controlDict maxCo

newMistake "$b1"; setEntry "$ctrl" maxDeltaT -0.01
badRun "controlDict: maxDeltaT -0.01" vhSPHFoam controlDict maxDeltaT

newMistake "$b1"; setEntry "$ctrl" deltaT 0
badRun "controlDict: deltaT 0" vhSPHFoam controlDict deltaT

newMistake "$b1"; setEntry "$ctrl" deltaT -1e-4
badRun "controlDict: deltaT -1e-4" vhSPHFoam controlDict deltaT

newMistake "$b1"; setEntry "$ctrl" writeInterval 0
badRun "controlDict: writeInterval 0" vhSPHFoam controlDict writeInterval

newMistake "$b1"; setEntry "$ctrl" writeInterval -0.005
badRun "controlDict: writeInterval -0.005" vhSPHFoam controlDict writeInterval

newMistake "$b1"; setEntry "$ctrl" writeControl timeStep
badRun "controlDict: writeControl timeStep, writeInterval 0.005" vhSPHFoam controlDict writeInterval

newMistake "$b1e"; setEntry "$ctrl" writeInterval 0
badRun "controlDict: writeInterval 0 (sphSetParticles)" sphSetParticles controlDict writeInterval

newMistake "$b1"; setEntry "$ctrl" adjustTimeStep perhaps
badRun "controlDict: adjustTimeStep perhaps" vhSPHFoam controlDict adjustTimeStep


#------------------------------------------------------------------------------
# constant/sphWalls (vhSPHFoam; the 1-D case unless said)

newMistake "$b1"; walls << 'EOF'
back { type plain; point (0 0 0); normal (1 0 0); }
EOF
badRun "sphWalls: type plain (unknown)" vhSPHFoam sphWalls plain

newMistake "$b1"; walls << 'EOF'
back { point (0 0 0); normal (1 0 0); }
EOF
badRun "sphWalls: wall without type" vhSPHFoam sphWalls type

newMistake "$b1"; walls << 'EOF'
back symmetryPlane;
EOF
badRun "sphWalls: non-dictionary entry" vhSPHFoam sphWalls back

newMistake "$b1"; walls << 'EOF'
back { type plane; point (0 0 0); normal (0 0 0); }
EOF
badRun "sphWalls: plane normal (0 0 0)" vhSPHFoam sphWalls normal

newMistake "$b1"; walls << 'EOF'
back { type plane; point (0 0 0); normal (0 1 0); }
EOF
badRun "sphWalls: plane normal (0 1 0), no motion along it" vhSPHFoam sphWalls normal

newMistake "$b1"; walls << 'EOF'
back { type plane; normal (1 0 0); }
EOF
badRun "sphWalls: plane without point" vhSPHFoam sphWalls point

newMistake "$b1"; walls << 'EOF'
back { type plane; point (0 0 0); normal (1 0 0); boundary reflect; }
EOF
badRun "sphWalls: plane boundary reflect" vhSPHFoam sphWalls boundary

newMistake "$b1"; walls << 'EOF'
back { type plane; point (0 0 0); normal (1 0 0); boundry mirror; }
EOF
badRun "sphWalls: plane boundry (misspelt)" vhSPHFoam sphWalls boundry

newMistake "$b1"; walls << 'EOF'
back { type symmetryPlane; point (0 0 0); normal (1 0 0); }
cut  { type plane; point (1 0 0); normal (1 0 0); }
EOF
badRun "sphWalls: plane at x = 1 cuts the initial cloud" vhSPHFoam sphWalls "'cut'"

newMistake "$b1"; walls << 'EOF'
back { type symmetryPlane; point (0 0 0); normal (1 1 0); }
EOF
badRun "sphWalls: symmetryPlane normal oblique to the line" vhSPHFoam sphWalls normal

newMistake "$b1"; walls << 'EOF'
back { type circle; centre (0 0 0); radius 5; fluid inside; }
EOF
badRun "sphWalls: circle in 1-D" vhSPHFoam sphWalls circle

newMistake "$b1"; walls << 'EOF'
back { type meshPatches; patches (gat); }
EOF
badRun "sphWalls: meshPatches, no such patch" vhSPHFoam sphWalls "gat|patches"

newMistake "$b1"; walls << 'EOF'
back { type meshPatches; patches (sides); }
EOF
badRun "sphWalls: meshPatches on the empty patch" vhSPHFoam sphWalls sides

newMistake "$b1"; walls << 'EOF'
back { type symmetryPlane; point (0 0 0); normal (1 0 0);
EOF
# (a syntax error: OpenFOAM's parser names the file and line, no entry)
badRun "sphWalls: missing closing brace" vhSPHFoam sphWalls "EOF|end of file|brace"

newMistake "$b2"; walls << 'EOF'
pond { type circle; centre (0 0 0); radius 0; fluid inside; boundary mirror; }
EOF
badRun "sphWalls (2-D): circle radius 0" vhSPHFoam sphWalls radius

newMistake "$b2"; walls << 'EOF'
pond { type circle; centre (0 0 0); radius 5; fluid sideways; boundary mirror; }
EOF
badRun "sphWalls (2-D): circle fluid sideways" vhSPHFoam sphWalls fluid

newMistake "$b2"; walls << 'EOF'
pond { type circle; centre (0 0 0); radius 3; fluid inside; boundary mirror; }
EOF
badRun "sphWalls (2-D): circle radius 3 cuts the cloud" vhSPHFoam sphWalls "'pond'"

newMistake "$b2"; walls << 'EOF'
pond { type polygon; points ((-5 -5 0) (5 -5 0)); fluid inside; }
EOF
badRun "sphWalls (2-D): polygon with 2 points" vhSPHFoam sphWalls points

newMistake "$b2"; walls << 'EOF'
pond { type polygon; points ((-5 -5 0) (5 -5 0) (5 -5 0) (5 5 0) (-5 5 0)); fluid inside; }
EOF
badRun "sphWalls (2-D): polygon with a repeated point" vhSPHFoam sphWalls points

newMistake "$b2"; walls << 'EOF'
bank { type polyline; points ((-5 -5 0)); fluid left; }
EOF
badRun "sphWalls (2-D): polyline with 1 point" vhSPHFoam sphWalls points

newMistake "$b2"; walls << 'EOF'
bank { type polyline; points ((-5 -5 0) (5 -5 0)); fluid inside; }
EOF
badRun "sphWalls (2-D): polyline fluid inside (left or right expected)" vhSPHFoam sphWalls fluid

newMistake "$b2"; walls << 'EOF'
bank { type polyline; points ((-5 -5 0) (5 -5 0)); fluid right; }
EOF
badRun "sphWalls (2-D): polyline with the fluid on its back" vhSPHFoam sphWalls "'bank'"


#------------------------------------------------------------------------------
# The cloud files 0/lagrangian/water/* (vhSPHFoam)

newMistake "$b1"; rm "$cloud/positions"
badRun "cloud: positions missing" vhSPHFoam "lagrangian/water" positions

newMistake "$b1"; rm "$cloud/mass"
badRun "cloud: mass missing" vhSPHFoam "lagrangian/water" mass

newMistake "$b1"; rm "$cloud/rho" "$cloud/depth"
badRun "cloud: rho and depth missing" vhSPHFoam "lagrangian/water" "rho|depth"

newMistake "$b1"; sed -i 's/^400{/399{/' "$cloud/mass"
badRun "cloud: mass of 399 values (count fixed)" vhSPHFoam "lagrangian/water" mass

newMistake "$b1"; rm "$cloud/rho"; listOf 400 1 | sed '20d' | cloudFile depth scalarField
badRun "cloud: depth list cut by one value (count 400 kept)" vhSPHFoam "lagrangian/water/depth" \
    "[0-9]+ values|particles|cut short|shorter|count"

newMistake "$b1"; p="$cloud/positions"; sed -i "$(particleLine "$p" 2)d; s/^400\$/399/" "$p"
badRun "cloud: positions of 399 particles, other fields 400" vhSPHFoam "lagrangian/water" positions

newMistake "$b1"; sed -i 's/^400$/401/' "$cloud/positions"
badRun "cloud: positions count 401, list of 400" vhSPHFoam "lagrangian/water/positions" \
    "particle|cut short|shorter|count"

newMistake "$b1"; p="$cloud/positions"; head -c $(( $(stat -c %s "$p") / 2 )) "$p" > "$p.cut"; mv "$p.cut" "$p"
badRun "cloud: positions cut short in the middle" vhSPHFoam "lagrangian/water/positions" \
    "particle|cut short|shorter|count"

newMistake "$b1"; p="$cloud/positions"; sed -i "$(particleLine "$p" 4)s/.*/(50 0 0) 1/" "$p"
badRun "cloud: a particle at x = 50, outside the mesh" vhSPHFoam "lagrangian/water" positions

newMistake "$b1"; p="$cloud/positions"; sed -i "$(particleLine "$p" 4)s/.*/(nan 0 0) 1/" "$p"
badRun "cloud: NaN in positions" vhSPHFoam "lagrangian/water" positions

newMistake "$b1"; rm "$cloud/rho"; listOf 400 1 | sed '20s/.*/nan/' | cloudFile depth scalarField
badRun "cloud: NaN in depth" vhSPHFoam "lagrangian/water" depth

newMistake "$b1"; sed -i 's/^400{\(.*\)}/400{-\1}/' "$cloud/mass"
badRun "cloud: negative mass" vhSPHFoam "lagrangian/water" mass

newMistake "$b1"; sed -i 's/^400{.*}/400{0}/' "$cloud/rho"
badRun "cloud: rho 0" vhSPHFoam "lagrangian/water" rho

newMistake "$b1"; sed -i 's/^400{.*}/399{(0 0 0)}/' "$cloud/U"
badRun "cloud: U of 399 values" vhSPHFoam "lagrangian/water" "/U\b"

newMistake "$b1"; sed -i 's/^400{.*}/400{0}/' "$cloud/U"
badRun "cloud: U of scalars" vhSPHFoam "lagrangian/water" "/U\b"

newMistake "$b1"; rm "$cloud/origId"
printf '\n0\n(\n)\n' | cloudFile positions "Cloud<passiveParticle>"
for f in mass rho depth; do echo "0()" | cloudFile $f scalarField; done
echo "0()" | cloudFile U vectorField
badRun "cloud: no particles" vhSPHFoam "lagrangian/water" "particles"

newMistake "$b1"; sed -i 's/format *ascii;/format      binary;/' "$cloud/positions"
badRun "cloud: positions header says binary" vhSPHFoam "lagrangian/water" positions

newMistake "$b1"; sed -i '1,/^}/d' "$cloud/positions"
badRun "cloud: positions without FoamFile header" vhSPHFoam "lagrangian/water" positions


#------------------------------------------------------------------------------
# system/sphSetParticlesDict (sphSetParticles; no cloud before: none may
# appear)

newMistake "$b1e"; setEntry "$setd" dx 0
badRun "sphSetParticlesDict: dx 0" sphSetParticles sphSetParticlesDict dx

newMistake "$b1e"; setEntry "$setd" dx -0.005
badRun "sphSetParticlesDict: dx -0.005" sphSetParticles sphSetParticlesDict dx

newMistake "$b1e"; rmEntry "$setd" dx
badRun "sphSetParticlesDict: dx missing" sphSetParticles sphSetParticlesDict dx

newMistake "$b1e"; setEntry "$setd" lattice triangular
badRun "sphSetParticlesDict: lattice triangular (unknown)" sphSetParticles sphSetParticlesDict lattice

newMistake "$b1e"; setEntry "$setd" lattice hexagonal
badRun "sphSetParticlesDict: lattice hexagonal in 1-D" sphSetParticles sphSetParticlesDict lattice

newMistake "$b1e"; rmEntry "$setd" lattice; setEntry "$setd" lattise square
badRun "sphSetParticlesDict: lattise (misspelt)" sphSetParticles sphSetParticlesDict lattise

newMistake "$b1e"; setEntry "$setd" relaxation "{ time 1; quenchTime 2; }"
badRun "sphSetParticlesDict: relaxation quenchTime 2 beyond its time 1" sphSetParticles sphSetParticlesDict quenchTime

newMistake "$b1e"; setEntry "$setd" relaxation "{ time 1; quenchTime 0.5; quenchDamping 0; }"
badRun "sphSetParticlesDict: relaxation quenchDamping 0" sphSetParticles sphSetParticlesDict quenchDamping

newMistake "$b1e"; setEntry "$setd" relaxation "{ time 1; correctMasses maybe; }"
badRun "sphSetParticlesDict: relaxation correctMasses maybe (not a switch)" sphSetParticles sphSetParticlesDict correctMasses

newMistake "$b1e"; setEntry "$setd" relaxation "{ time 1; correctMasses yes; massIterations 0; }"
badRun "sphSetParticlesDict: relaxation massIterations 0" sphSetParticles sphSetParticlesDict massIterations

newMistake "$b1e"; setEntry "$setd" relaxation "{ time 1; correctMasses yes; massInterval -1; }"
badRun "sphSetParticlesDict: relaxation massInterval -1" sphSetParticles sphSetParticlesDict massInterval

newMistake "$b1e"; setEntry "$setd" relaxation "{ time 1; correctMasses yes; massMinDepth -0.1; }"
badRun "sphSetParticlesDict: relaxation massMinDepth -0.1" sphSetParticles sphSetParticlesDict massMinDepth

newMistake "$b1e"; setEntry "$setd" relaxation "{ time 1; correctMasses yes; massUntil 2; }"
badRun "sphSetParticlesDict: relaxation massUntil 2 beyond its time 1" sphSetParticles sphSetParticlesDict massUntil

newMistake "$b1e"; setEntry "$setd" equalMass true; setEntry "$setd" relaxation "{ time 1; correctMasses yes; }"
badRun "sphSetParticlesDict: relaxation correctMasses yes with equalMass true" sphSetParticles sphSetParticlesDict correctMasses

newMistake "$b1e"; setEntry "$setd" massFrom volume
badRun "sphSetParticlesDict: massFrom volume (unknown)" sphSetParticles sphSetParticlesDict massFrom

newMistake "$b1e"; setEntry "$setd" massIterations -1
badRun "sphSetParticlesDict: massIterations -1" sphSetParticles sphSetParticlesDict massIterations

newMistake "$b1e"; setEntry "$setd" massIterations 2.5
badRun "sphSetParticlesDict: massIterations 2.5 (not a label)" sphSetParticles sphSetParticlesDict massIterations

newMistake "$b1e"; setEntry "$setd" wallClearance 20
badRun "sphSetParticlesDict: wallClearance 20" sphSetParticles sphSetParticlesDict wallClearance

newMistake "$b1e"; setEntry "$setd" origin 0
badRun "sphSetParticlesDict: origin 0 (not a point)" sphSetParticles sphSetParticlesDict origin

newMistake "$b1e"; setEntry "$setd" regions/dam/type rectangle
badRun "sphSetParticlesDict: region type rectangle (unknown)" sphSetParticles sphSetParticlesDict type

newMistake "$b1e"; rmEntry "$setd" regions/dam/depth
badRun "sphSetParticlesDict: region without depth or rho" sphSetParticles sphSetParticlesDict "depth|rho"

newMistake "$b1e"; setEntry "$setd" regions/dam/rho 1000
badRun "sphSetParticlesDict: region with depth and rho" sphSetParticles sphSetParticlesDict "depth|rho"

newMistake "$b1e"; setEntry "$setd" regions/dam/depth -1
badRun "sphSetParticlesDict: region depth -1" sphSetParticles sphSetParticlesDict depth

newMistake "$b1e"; rmEntry "$setd" regions/dam/depth; setEntry "$setd" regions/dam/dept 1
badRun "sphSetParticlesDict: region dept (misspelt)" sphSetParticles sphSetParticlesDict dept

newMistake "$b1e"; setEntry "$setd" regions/dam/max "(-1 0.05 0.05)"
badRun "sphSetParticlesDict: box max < min" sphSetParticles sphSetParticlesDict "'max'.*-1\b"

newMistake "$b1e"; setEntry "$setd" regions/dam/U 0
badRun "sphSetParticlesDict: region U 0 (not a vector)" sphSetParticles sphSetParticlesDict "\bU\b"

newMistake "$b1e"; setEntry "$setd" regions/dam "{ type circle; centre (1 0 0); radius 1; depth 1; }"
badRun "sphSetParticlesDict: circle region in 1-D" sphSetParticles sphSetParticlesDict circle

newMistake "$b1e"; setEntry "$setd" regions/dam/min "(20 -0.05 -0.05)"; setEntry "$setd" regions/dam/max "(22 0.05 0.05)"
badRun "sphSetParticlesDict: region outside the mesh" sphSetParticles sphSetParticlesDict dam

newMistake "$b1e"; setEntry "$setd" regions/dam/min "(1 -0.05 -0.05)"; setEntry "$setd" regions/dam/max "(1.001 0.05 0.05)"
badRun "sphSetParticlesDict: region holding no lattice site" sphSetParticles sphSetParticlesDict "regions|dam"

newMistake "$b1e"; setEntry "$setd" regions/dam/minDepth 0.1
badRun "sphSetParticlesDict: minDepth in a region given by depth (not eta)" sphSetParticles sphSetParticlesDict minDepth

newMistake "$b1e"; rmEntry "$setd" regions/dam/depth; setEntry "$setd" regions/dam/eta 1; setEntry "$setd" regions/dam/minDepth -0.1
badRun "sphSetParticlesDict: minDepth -0.1" sphSetParticles sphSetParticlesDict minDepth

newMistake "$b1e"; rmEntry "$setd" regions
badRun "sphSetParticlesDict: regions missing" sphSetParticles sphSetParticlesDict regions

newMistake "$b1e"; setEntry "$setd" regions "{}"
badRun "sphSetParticlesDict: regions empty" sphSetParticles sphSetParticlesDict regions

newMistake "$b1e"; setEntry "$setd" regions "{ dam box; }"
badRun "sphSetParticlesDict: region not a dictionary" sphSetParticles sphSetParticlesDict dam

newMistake "$b1e"; rm "$setd"
badRun "sphSetParticlesDict: file missing" sphSetParticles sphSetParticlesDict sphSetParticlesDict

newMistake "$b2e"; setEntry "$setd" regions/column "{ type polygon; points ((0 0 0) (1 0 0)); depth 1; }"
badRun "sphSetParticlesDict (2-D): polygon region with 2 points" sphSetParticles sphSetParticlesDict points

newMistake "$b2e"; setEntry "$setd" regions/pond/innerRadius 6
badRun "sphSetParticlesDict (2-D): annulus innerRadius > outerRadius" sphSetParticles sphSetParticlesDict "outerRadius|innerRadius"

# With the base cloud in place: it must be left as it was (checksums)
newMistake "$b1"; setEntry "$setd" regions/dam/max "(13 0.05 0.05)"
badRun "sphSetParticlesDict: region partly outside the mesh, over an existing cloud" \
    sphSetParticles sphSetParticlesDict dam

newMistake "$b1"; setEntry "$setd" dx 0
badRun "sphSetParticlesDict: dx 0, over an existing cloud" sphSetParticles sphSetParticlesDict dx

# What sphSetParticles reads of the other files
newMistake "$b1e"; setEntry "$props" nDimensions 2
badRun "sphSetParticles, sphProperties: nDimensions 2 on the 1-D mesh" sphSetParticles sphProperties nDimensions

newMistake "$b1e"; setEntry "$props" kernel cubicSplin
badRun "sphSetParticles, sphProperties: kernel cubicSplin" sphSetParticles sphProperties "kernel.*cubicSplin|cubicSplin.*kernel"

newMistake "$b1e"; setEntry "$props" hRatio 0
badRun "sphSetParticles, sphProperties: hRatio 0" sphSetParticles sphProperties hRatio

newMistake "$b1e"; setEntry "$props" equationOfState/rhoW -1000
badRun "sphSetParticles, sphProperties: rhoW -1000" sphSetParticles sphProperties rhoW

newMistake "$b1e"; walls << 'EOF'
back { type plain; point (0 0 0); normal (1 0 0); }
EOF
badRun "sphSetParticles, sphWalls: type plain" sphSetParticles sphWalls plain


#------------------------------------------------------------------------------
# The mistakes of a user's own case (issue 13): times, particles on walls,
# walls that do not close, clouds too large or too small, reruns over old
# results, an unstable fixed step

newMistake "$b1"; setEntry "$ctrl" endTime -0.01
badRun "controlDict: endTime before startTime" vhSPHFoam controlDict endTime

# a gauge of sphProbes outside the domain (it would record zeros all along)
newMistake "$b1"; sed -i 's/probeLocations .*;/probeLocations  ((2 0 0) (200 0 0));/' "$ctrl"
badRun "controlDict: an sphProbes location outside the domain" vhSPHFoam controlDict "probeLocations.*probe 1 at \(200"
newMistake "$b1"; sed -i 's/probeLocations .*;/probeLocations  ((2 0 0)); cloud waterr;/' "$ctrl"
badRun "controlDict: an sphProbes cloud that is not the run's" vhSPHFoam controlDict "'cloud'.*water, not waterr"

newMistake "$b1"; p="$cloud/positions"; sed -i "$(particleLine "$p" 0)s/.*/(0.0001 0 0) 1/" "$p"
badRun "cloud: a particle on the symmetry plane" vhSPHFoam "lagrangian/water/positions" "wall 'back'"

newMistake "$b1"; setEntry "$ctrl" adjustTimeStep no; setEntry "$ctrl" deltaT 0.0025
badRun "controlDict: fixed deltaT 4 times the stable step" vhSPHFoam controlDict "deltaT.*(stable|Courant)"

newMistake "$b1"; sed -i 's/^400$/2000000000/' "$cloud/positions"
badRun "cloud: 2e9 particles (more than the memory)" vhSPHFoam "lagrangian/water/positions" "memory"

newMistake "$b1"; rm "$cloud"/*
printf '\n1\n(\n(1 0 0) 1\n)\n' | cloudFile positions "Cloud<passiveParticle>"
echo "1(0.005)" | cloudFile mass scalarField
echo "1(1)" | cloudFile depth scalarField
echo "1((0 0 0))" | cloudFile U vectorField
badRun "cloud: one particle" vhSPHFoam "lagrangian/water" "neighbour"

newMistake "$b2"; walls << 'WALLS'
bank { type polyline; points ((-4 -4.5 0) (4 -4.5 0)); fluid left; }
WALLS
badRun "sphWalls (2-D): polyline with open ends inside the mesh (a gap)" vhSPHFoam sphWalls "'bank'.*open end"

newMistake "$b2"; walls << 'WALLS'
pond { type polygon; points ((-5 -5 0) (5 5 0) (5 -5 0) (-5 5 0)); fluid inside; }
WALLS
badRun "sphWalls (2-D): polygon crossing itself" vhSPHFoam sphWalls "points|cross|intersect"

newMistake "$b2"; walls << 'WALLS'
pond { type polygon; points ((-5 -5 0) (5 -5 0) (5 5 0) (-5 5 0)); fluid inside; boundary mirror; }
WALLS
badRun "sphWalls (2-D): polygon boundary mirror (only gamma)" vhSPHFoam sphWalls boundary

# Walls of boundary particles
newMistake "$b2"; walls << 'WALLS'
pond { type circle; centre (0 0 0); radius 5; fluid inside; boundary particles; }
WALLS
badRun "sphWalls (2-D): boundary particles, but the cloud was set up without them" vhSPHFoam sphWalls "'pond'.*boundary particles"

newMistake "$b2e"; walls << 'WALLS'
pond { type circle; centre (0 0 0); radius 5; fluid inside; boundary particles; }
WALLS
setEntry "$setd" wallLayers 0
badRun "sphSetParticlesDict: wallLayers 0" sphSetParticles sphSetParticlesDict wallLayers

newMistake "$b2e"; walls << 'WALLS'
box { type meshPatches; patches (west); boundary particles; }
WALLS
sed -i 's/sides *{ type patch; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }/west { type patch; faces ((0 4 7 3)); } others { type patch; faces ((1 2 6 5) (0 1 5 4) (3 7 6 2)); }/' "$c/system/blockMeshDict"
(cd "$c" && blockMesh > log.blockMesh 2>&1)
badRun "sphWalls (2-D): boundary particles behind the mesh's own patches (outside the mesh)" sphSetParticles sphSetParticlesDict "'box'.*mesh"

newMistake "$b2e"; walls << 'WALLS'
pond { type circle; centre (0 0 0); radius 5; fluid inside; boundary particlez; }
WALLS
badRun "sphWalls (2-D): boundary particlez (misspelt)" sphSetParticles sphWalls "boundary particlez"

# A mesh whose one wall patch holds several planes: each becomes a whole
# plane wall, so the domain must be convex and the planes well apart
newMistake "$b2e"; walls << 'WALLS'
box { type meshPatches; patches (walls); }
WALLS
cat > "$c/system/blockMeshDict" << 'MESH'
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale 1;
vertices ( (-5.2 -5.2 -0.05) (5.2 -5.2 -0.05) (7 -5.2 -0.05) (-5.2 0 -0.05) (5.2 0 -0.05) (7 0 -0.05) (-5.2 5.2 -0.05) (5.2 5.2 -0.05)
           (-5.2 -5.2 0.05) (5.2 -5.2 0.05) (7 -5.2 0.05) (-5.2 0 0.05) (5.2 0 0.05) (7 0 0.05) (-5.2 5.2 0.05) (5.2 5.2 0.05) );
blocks ( hex (0 1 4 3 8 9 12 11) (52 26 1) simpleGrading (1 1 1)
         hex (1 2 5 4 9 10 13 12) (9 26 1) simpleGrading (1 1 1)
         hex (3 4 7 6 11 12 15 14) (52 26 1) simpleGrading (1 1 1) );
defaultPatch { name walls; type wall; }
boundary ( frontAndBack { type empty; faces ((0 3 4 1) (8 9 12 11) (1 4 5 2) (9 10 13 12) (3 6 7 4) (11 12 15 14)); } );
MESH
(cd "$c" && blockMesh > log.blockMesh 2>&1)
badRun "sphWalls (2-D): meshPatches on an L-shaped mesh's one wall patch (a plane cuts the mesh)" sphSetParticles sphWalls "'box'|box.*walls.*convex"

newMistake "$b2e"; walls << 'WALLS'
box { type meshPatches; patches (walls); }
WALLS
cat > "$c/system/blockMeshDict" << 'MESH'
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale 1;
vertices ( (-5.2 -5.2 -0.05) (0 -5.2 -0.05) (5.2 -5.2 -0.05) (-5.2 5.2 -0.05) (0 6 -0.05) (5.2 5.2 -0.05)
           (-5.2 -5.2 0.05) (0 -5.2 0.05) (5.2 -5.2 0.05) (-5.2 5.2 0.05) (0 6 0.05) (5.2 5.2 0.05) );
blocks ( hex (0 1 4 3 6 7 10 9) (26 52 1) simpleGrading (1 1 1)
         hex (1 2 5 4 7 8 11 10) (26 52 1) simpleGrading (1 1 1) );
defaultPatch { name walls; type wall; }
boundary ( frontAndBack { type empty; faces ((0 3 4 1) (6 7 10 9) (1 4 5 2) (7 8 11 10)); } );
MESH
(cd "$c" && blockMesh > log.blockMesh 2>&1)
badRun "sphWalls (2-D): meshPatches on a wall patch with planes 17.5 degrees apart (a roof)" sphSetParticles sphWalls "'box'|box.*walls.*60"

# The relaxation has no open boundaries: water relaxed without a wall runs
# out of the mesh (named as the relaxation's doing, not the region's)
newMistake "$b2e"; walls << 'WALLS'
WALLS
setEntry "$setd" relaxation "{ time 3; }"
badRun "sphSetParticlesDict (2-D): relaxation of a pond without its wall (the water runs out of the mesh)" sphSetParticles sphSetParticlesDict "relaxation.*ran out.*walls"

newMistake "$b2e"; walls << 'WALLS'
WALLS
setEntry "$setd" relaxation "{ time 3; }"
setEntry "$props" openBoundaries "{ out { type outflow; start (5.1 -5 0); end (5.1 5 0); flowDirection (1 0 0); } }"
badRun "sphSetParticlesDict (2-D): relaxation across an open boundary (the water runs out of the mesh)" sphSetParticles sphSetParticlesDict "relaxation.*ran out.*open boundaries \\(out of.*mirror"

newMistake "$b1e"; setEntry "$setd" dx 1e-9
badRun "sphSetParticlesDict: dx 1e-9 (more sites than the memory)" sphSetParticles sphSetParticlesDict "\bdx\b"

newMistake "$b1"; cp -r "$runDir/good1D/0.005" "$runDir/good1D/0.01" "$c/"
badRun "sphSetParticles over the results of an earlier run" sphSetParticles controlDict "time director"

#------------------------------------------------------------------------------
# Open boundaries (openBoundaries of constant/sphProperties)

inflow1D='type inflow; point (0.5 0 0); flowDirection (1 0 0); depth constant 1; velocity constant 1;'
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { type inflow; point (0.5 0 0); flowDirection (1 0 0); depth table ((0 1) (0.005 1)); velocity constant 1; } }"
badRun "openBoundaries: an inflow's depth table ends before endTime" vhSPHFoam sphProperties "depth"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { type inflow; point (0.5 0 0); flowDirection (1 0 0); depth constant 1; velocity table ((0.001 1) (1 1)); } }"
badRun "openBoundaries: an inflow's velocity table starts after the start time" vhSPHFoam sphProperties "velocity"
# a hydrograph in a file (csvFile, tableFile): OpenFOAM's readers find the
# mistake, the message must name the entry and the file
csvCoeffs()
{
    echo "csvFile; $1Coeffs { file \"\$FOAM_CASE/constant/$2\"; nHeaderLine 1; refColumn 0; componentColumns ($3); separator \",\"; mergeSeparators no; }"
}
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { type inflow; point (0.5 0 0); flowDirection (1 0 0); depth $(csvCoeffs depth hydrograph.csv 1) velocity constant 1; } }"
badRun "openBoundaries: an inflow's depth csvFile that is not there" vhSPHFoam "hydrograph\.csv" "'depth'.*open boundary 'in'.*cannot open"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { type inflow; point (0.5 0 0); flowDirection (1 0 0); depth $(csvCoeffs depth hydrograph.csv 3) velocity constant 1; } }"
printf 't,depth\n0,1\n1,1\n' > "$c/constant/hydrograph.csv"
badRun "openBoundaries: an inflow's depth csvFile without its column 3" vhSPHFoam "hydrograph\.csv" "'depth'.*open boundary 'in'.*no column 3"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { type inflow; point (0.5 0 0); flowDirection (1 0 0); depth constant 1; velocity $(csvCoeffs velocity hydrograph.csv 1) } }"
printf 't,velocity\n0,1\n0.005,l\n1,1\n' > "$c/constant/hydrograph.csv"
badRun "openBoundaries: an inflow's velocity csvFile with a value not a number" vhSPHFoam "hydrograph\.csv" "'velocity'.*open boundary 'in'.*parsing 'l'"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { type inflow; point (0.5 0 0); flowDirection (1 0 0); depth $(csvCoeffs depth hydrograph.csv 1) velocity constant 1; } }"
printf 't,depth\n0,1\n0.005,1\n' > "$c/constant/hydrograph.csv"
badRun "openBoundaries: an inflow's depth csvFile that ends before endTime" vhSPHFoam "sphProperties" "'depth'.*csvFile.*0.005.*endTime"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { type inflow; point (0.5 0 0); flowDirection (1 0 0); depth tableFile; depthCoeffs { file \"\$FOAM_CASE/constant/depth.dat\"; } velocity constant 1; } }"
badRun "openBoundaries: an inflow's depth tableFile that is not there" vhSPHFoam "depth\.dat" "'depth'.*open boundary 'in'"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { type inflow; point (20 0 0); flowDirection (1 0 0); depth constant 1; velocity constant 1; } }"
badRun "openBoundaries: an inflow's point outside the mesh" vhSPHFoam sphProperties "point"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { type inflow; point (-0.09 0 0); flowDirection (1 0 0); depth constant 1; velocity constant 1; } }"
badRun "openBoundaries: an inflow whose buffer is not in the mesh" vhSPHFoam sphProperties "point"
newMistake "$b1"; setEntry "$props" openBoundaries "{ out { type outflow; point (-3 0 0); flowDirection (1 0 0); } }"
badRun "openBoundaries: an outflow's point outside the mesh" vhSPHFoam sphProperties "point"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { type inlet; point (0.5 0 0); flowDirection (1 0 0); } }"
badRun "openBoundaries: unknown type" vhSPHFoam sphProperties "inlet"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { $inflow1D velocty 1; } }"
badRun "openBoundaries: a misspelt entry" vhSPHFoam sphProperties "velocty"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { type inflow; point (0.5 0 0); flowDirection (1 0 0); depth constant 1; } }"
badRun "openBoundaries: an inflow without velocity" vhSPHFoam sphProperties "velocity"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { $inflow1D layers 2; } }"
badRun "openBoundaries: too few buffer layers for the kernel" vhSPHFoam sphProperties "layers"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { type inflow; point (0.5 0 0); flowDirection (0 1 0); depth constant 1; velocity constant 1; } }"
badRun "openBoundaries: a 1-D flowDirection without an x component" vhSPHFoam sphProperties "flowDirection"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in { type inflow; point (0.5 0 0); flowDirection (1 0 0); depth constant -1; velocity constant 1; } }"
badRun "openBoundaries: a negative inflow depth" vhSPHFoam sphProperties "depth"
riemann1D='type riemann; point (0.5 0 0); flowDirection (1 0 0);'
newMistake "$b1"; setEntry "$props" openBoundaries "{ off { $riemann1D depth constant 1; stillDepth -0.1; } }"
badRun "openBoundaries: a riemann boundary's negative stillDepth" vhSPHFoam sphProperties "stillDepth"
newMistake "$b1"; setEntry "$props" openBoundaries "{ off { $riemann1D depth constant -1; } }"
badRun "openBoundaries: a riemann boundary's negative depth" vhSPHFoam sphProperties "depth"
newMistake "$b1"; setEntry "$props" openBoundaries "{ off { $riemann1D depth table ((0 1) (0.005 1)); } }"
badRun "openBoundaries: a riemann boundary's depth table ends before endTime" vhSPHFoam sphProperties "depth"
newMistake "$b1"; setEntry "$props" openBoundaries "{ off { $riemann1D depth constant 1; stilDepth 1; } }"
badRun "openBoundaries: a riemann boundary's misspelt entry" vhSPHFoam sphProperties "stilDepth"
newMistake "$b1"; setEntry "$props" openBoundaries "{ off { $riemann1D stillDepth 1; } }"
badRun "openBoundaries: a riemann boundary without depth" vhSPHFoam sphProperties "depth"
newMistake "$b1"; setEntry "$props" openBoundaries "{ off { $riemann1D depth constant 1; depthIs totl; } }"
badRun "openBoundaries: a riemann boundary's depthIs totl (unknown)" vhSPHFoam sphProperties "depthIs|totl"
newMistake "$b1"; setEntry "$props" openBoundaries "{ in 1; }"
badRun "openBoundaries: an entry that is not a dictionary" vhSPHFoam sphProperties "openBoundaries"
newMistake "$b2"; setEntry "$props" openBoundaries "{ in { type inflow; start (0 -1 0); end (0 -1 0); flowDirection (1 0 0); depth constant 0.5; velocity constant 1; } }"
badRun "openBoundaries: a zero-length segment" vhSPHFoam sphProperties "start"
newMistake "$b2"; setEntry "$props" openBoundaries "{ out { type outflow; start (6 -1 0); end (6 1 0); flowDirection (1 0 0); } }"
badRun "openBoundaries: a segment outside the mesh" vhSPHFoam sphProperties "start"
newMistake "$b2"; setEntry "$props" openBoundaries "{ out { type outflow; start (4 -1 0); end (4 1 0); flowDirection (0 1 0); } }"
badRun "openBoundaries: flowDirection along the segment" vhSPHFoam sphProperties "flowDirection"

# A free outflow through the 1-D dam: particles removed, the account closed
good="$runDir/goodOutflow"
rm -rf "$good"; cp -r "$b1" "$good"
setEntry "$good/constant/sphProperties" openBoundaries "{ out { type outflow; point (1.999 0 0); flowDirection (1 0 0); } }"
if goodRun "a free outflow" vhSPHFoam "$good" 0.005 0.01
then
    removed=$(sed -n 's/^ *removed *\([0-9]*\);/\1/p' "$good/0.01/uniform/vhSPHState")
    if [ "${removed:-0}" -gt 0 ] && ! grep -q "is not the start's plus" "$good/log.vhSPHFoam"
    then
        pass "a free outflow: $removed particles removed, the account closed"
    else
        fail "a free outflow: ${removed:-no} particles removed, or the account open"
    fi
fi

# A polygon wall with boundary gamma (the default, written out) is accepted
good="$runDir/goodGammaPolygon"
rm -rf "$good"; cp -r "$b2" "$good"
foamFile "$good/constant/sphWalls" dictionary constant sphWalls << 'WALLS'
pond { type polygon; points ((-5.1 -5.1 0) (5.1 -5.1 0) (5.1 5.1 0) (-5.1 5.1 0)); fluid inside; boundary gamma; }
WALLS
goodRun "polygon wall with boundary gamma" vhSPHFoam "$good" 0.005 0.01

# wallCrossing warn with no barrier: the crossings are counted and named
good="$runDir/goodCrossings"
rm -rf "$good"; cp -r "$b2" "$good"
foamFile "$good/constant/sphWalls" dictionary constant sphWalls << 'WALLS'
pond { type polygon; points ((-5.1 -5.1 0) (5.1 -5.1 0) (5.1 5.1 0) (-5.1 5.1 0)); fluid inside; }
WALLS
setEntry "$good/system/sphSetParticlesDict" regions/pond/U "(3 0 0)"
(cd "$good" && rm -rf 0/* && sphSetParticles > log.sphSetParticles 2>&1)
setEntry "$good/constant/sphProperties" wallBarrier 0
setEntry "$good/constant/sphProperties" checks "{ wallCrossing warn; }"
setEntry "$good/system/controlDict" endTime 0.2
setEntry "$good/system/controlDict" writeInterval 0.1
if goodRun "wallBarrier 0, wallCrossing warn: the run goes on" vhSPHFoam "$good" 0.1 0.2
then
    n=$(grep -c "were put back" "$good/log.vhSPHFoam")
    named=$(grep -c "behind wall 'pond'" "$good/log.vhSPHFoam")
    if [ "${n:-0}" -gt 0 ] && [ "${named:-0}" -gt 0 ]
    then
        pass "wallCrossing warn: crossings reported ($n warnings) and named ($named)"
    else
        fail "wallCrossing warn: $n crossing warnings, $named naming the wall"
    fi
fi

# A friction coefficient in the wrong units: the run goes on, warned, the
# warning naming the file and the entry (Strickler's 1/n given for n,
# Manning's n given for Chezy's C); a usual n is not warned about
for f in "manning n 30 Strickler" "chezy C 0.03 Manning" "manning n 0.03 -"
do
    set -- $f
    good="$runDir/goodFriction$1$3"
    rm -rf "$good"; cp -r "$b1" "$good"
    setEntry "$good/constant/sphProperties" friction "{ type $1; $2 $3; }"
    if goodRun "friction $1 $2 $3: the run goes on" vhSPHFoam "$good" 0.005 0.01
    then
        warned=$(sed -n '/FOAM Warning/,/^$/p' "$good/log.vhSPHFoam" | grep -c "Entry '$2' of .*sphProperties.friction.*= $3 is outside the range of natural beds.*$4")
        if [ "$4" = - ] && ! grep -q "outside the range of natural beds" "$good/log.vhSPHFoam"
        then
            pass "friction $1 $2 $3: no warning (a usual value)"
        elif [ "$4" != - ] && [ "${warned:-0}" -eq 1 ]
        then
            pass "friction $1 $2 $3: warned, naming sphProperties.friction and '$2' ($4)"
        else
            fail "friction $1 $2 $3: warnings about the range: ${warned:-0} (see $good/log.vhSPHFoam)"
        fi
    fi
done

#------------------------------------------------------------------------------

info "$nMistakes mistakes tried, $nGood good runs"

#------------------------------------------------------------------------------
