#------------------------------------------------------------------------------
# vhSPHFoam: helpers for the scripted tests (sourced by tests/NN-*.sh)
#
#     . "$(dirname "$0")/lib.sh" "$1"     # $1: the run directory
#
# pass NAME [VALUE]  /  fail NAME [VALUE]  print the lines ./Alltest counts;
# check NAME COMMAND...                    pass if COMMAND succeeds
# newCase TUTORIAL DIR                     a clean copy of a tutorial
# rectangleMesh DIR X0 Y0 X1 Y1 NX NY      a one-cell-thick 2-D blockMeshDict
# setEntry FILE KEY VALUE                  foamDictionary -set
#------------------------------------------------------------------------------

testName="$(basename "$0" .sh)"
runDir="${1:-$(pwd)/testRuns/$testName}"
VHSPH_TOP="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

. "$VHSPH_TOP/etc/bashrc" || { echo "FAIL $testName: no environment"; exit 1; }
. "$VHSPH_TOP/etc/RunFunctions"

rm -rf "$runDir"
mkdir -p "$runDir"

pass() { echo "PASS $testName: $*"; }
fail() { echo "FAIL $testName: $*"; }
info() { echo "INFO $testName: $*"; }

check()
{
    local name="$1"; shift
    if "$@" > /dev/null 2>&1; then pass "$name"; else fail "$name"; fi
}

newCase()
{
    local tut="$VHSPH_TOP/tutorials/$1" dst="$2"
    rm -rf "$dst"
    mkdir -p "$dst"
    cp -r "$tut"/system "$tut"/constant "$dst"/
    mkdir -p "$dst/0"
    local f
    for f in "$tut"/*.py; do [ -f "$f" ] && cp "$f" "$dst"/; done
    # the validation scripts find the shared ones beside the tutorials
    mkdir -p "$dst/../scripts"
    cp "$VHSPH_TOP"/tutorials/shallowWater/scripts/*.py "$dst/../scripts/"
}

setEntry()
{
    # Edited in a copy that is then renamed over the file: a solver running
    # on the case (runTimeModifiable) never reads a half-written dictionary,
    # which it would refuse with a fatal "problem while reading header"
    # (foamDictionary -set truncates and rewrites the file in place).
    local tmp="$1.setEntry.$$"
    cp -p "$1" "$tmp" && foamDictionary -entry "$2" -set "$3" "$tmp" > /dev/null \
        && mv -f "$tmp" "$1" || { rm -f "$tmp"; return 1; }
}

# sameAsSerial SERIAL PARALLEL TIME: "equal NS NP" when every particle of
# the parallel run's processor directories (by origId) has the serial run's
# position (exactPositions), U and rho bit for bit, else "differ NS NP"
# (tests/scripts/compareClouds.py: every difference exactly 0)
sameAsSerial()
{
    local ns np dup missing dx du drho mass
    read -r ns np dup missing dx du drho mass \
        <<< "$(/usr/bin/python3 "$VHSPH_TOP/tests/scripts/compareClouds.py" "$1" "$2" "$3")"
    if [ -n "$ns" ] && [ "$ns" = "$np" ] && [ "$dup" = 0 ] && [ "$missing" = 0 ] \
        && [ "$dx" = 0.000e+00 ] && [ "$du" = 0.000e+00 ] && [ "$drho" = 0.000e+00 ]
    then
        echo "equal $ns $np"
    else
        echo "differ ${ns:-0} ${np:-0}"
    fi
}

# rectangleMesh DIR XMIN YMIN XMAX YMAX NX NY: a 2-D background mesh (one
# cell thick in z, -0.05 to 0.05) in DIR/system/blockMeshDict, its four
# sides one patch 'sides' and frontAndBack empty
rectangleMesh()
{
    local c="$1" x0="$2" y0="$3" x1="$4" y1="$5"
    cat > "$c/system/blockMeshDict" <<B
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale 1;
vertices ( ($x0 $y0 -0.05) ($x1 $y0 -0.05) ($x1 $y1 -0.05) ($x0 $y1 -0.05) ($x0 $y0 0.05) ($x1 $y0 0.05) ($x1 $y1 0.05) ($x0 $y1 0.05) );
blocks ( hex (0 1 2 3 4 5 6 7) ($6 $7 1) simpleGrading (1 1 1) );
boundary ( sides { type patch; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); } frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); } );
B
}

# A solver run that must succeed
solve()
{
    (cd "$1" && runApplication blockMesh && runApplication sphSetParticles \
        && runApplication vhSPHFoam) || { fail "run in $1 (see its log.*)"; return 1; }
}
#------------------------------------------------------------------------------
