#!/bin/bash
#------------------------------------------------------------------------------
# vhSPHFoam: is what sphSetParticles writes the same after a change?
#
#     tests/scripts/setupIdentity.sh record STORE     before the change (built)
#     tests/scripts/setupIdentity.sh compare STORE    after it (built): STORE.after
#     tests/scripts/setupIdentity.sh check STORE      STORE against STORE.after again
#
# Runs blockMesh + sphSetParticles on every tutorial case (copies under
# STORE/runs, prepared as their Allrun does: beds, lakeAtRest's lattice
# starts) and the set-up tests (13-polygon 14-damBreakWet 15-bed 16-stillPond
# 30-badInput, through ./Alltest -only), with a shim on PATH that records
# for every sphSetParticles call its directory and arguments, exit status,
# the md5 of every file under 0/ after it, and its log without the banner.
# compare ends with IDENTICAL or DIFFERENT; the lines of a message that say
# where in the code it was raised ("From function", "in file ... at line")
# are compared apart, as a move of the code changes them.  Do not build
# while it runs (./Alltest builds what changed).  One thread: the relaxation
# sums in a fixed order.
#------------------------------------------------------------------------------
set -u
mode="$1"; store="$(mkdir -p "$(dirname "$2")" && cd "$(dirname "$2")" && pwd)/$(basename "$2")"
top="$(cd "$(dirname "$0")/../.." && pwd)"
[ "$mode" = record ] && out="$store" || out="$store.after"
if [ "$mode" != check ]
then
rm -rf "$out"; mkdir -p "$out/calls" "$out/runs" "$out/shim"
export OMP_NUM_THREADS=1
cd "$top" && . etc/bashrc || exit 1
real="$VHSPH_APPBIN/sphSetParticles"

cat > "$out/shim/sphSetParticles" <<EOF
#!/bin/bash
rec="$out/calls"
n=\$(ls "\$rec" | wc -l); n=\$(printf '%04d' \$n)
d="\$rec/\$n"; mkdir -p "\$d"
echo "\$PWD \$*" | sed "s|$top/testRuns/||; s|$out/runs/||" > "\$d/where"
"$real" "\$@" > "\$d/log.raw" 2>&1
rc=\$?
cat "\$d/log.raw"
echo \$rc > "\$d/rc"
grep -v -E '^(Build|Arch|Exec|Date|Time|Host|PID|I/O|Case|nProcs|trapFpe|fileModificationChecking|allowSystemOperations) *:|ExecutionTime|^ *(fileModificationSkew|maxFileModificationPolls|maxMasterFileBufferSize)' "\$d/log.raw" \
    | sed "s|$out/runs/|RUNS/|g" > "\$d/log"
rm "\$d/log.raw"
[ -d 0 ] && (cd 0 && find . -type f -exec md5sum {} + | sort -k2) > "\$d/md5" || : > "\$d/md5"
exit \$rc
EOF
chmod +x "$out/shim/sphSetParticles"
export PATH="$out/shim:$PATH"

# Tutorials (as their Allrun prepares them)
tut=$top/tutorials/shallowWater
run()   # run DIR: blockMesh + sphSetParticles in DIR
{
    (cd "$1" && mkdir -p 0 && blockMesh > log.blockMesh 2>&1 && sphSetParticles > log.sphSetParticles 2>&1)
    echo "$1: $? ($(grep -c . "$1/log.sphSetParticles") lines)"
}
copy()  # copy SRC DST
{
    rm -rf "$2"; mkdir -p "$2"; cp -r "$1"/system "$1"/constant "$2"/
}
R="$out/runs"
for c in circularDamDry circularDamWet damBreak1D damBreak1DLine damBreakWet1D
do
    copy "$tut/$c" "$R/$c"; run "$R/$c"
done
copy "$tut/circularDamDry/constantH" "$R/circularDamDry.constantH"; run "$R/circularDamDry.constantH"
cp "$tut/lakeAtRest/makeBed.py" "$R/"
for c in bump step hill
do
    copy "$tut/lakeAtRest/$c" "$R/lakeAtRest/$c"
    (cd "$R/lakeAtRest" && /usr/bin/python3 ../makeBed.py $c $c > /dev/null) || echo "makeBed $c failed"
    copy "$R/lakeAtRest/$c" "$R/lakeAtRest/$c.lattice"
    foamDictionary -entry relaxation -remove "$R/lakeAtRest/$c.lattice/system/sphSetParticlesDict" > /dev/null
    run "$R/lakeAtRest/$c"; run "$R/lakeAtRest/$c.lattice"
done
copy "$tut/thackerBasin" "$R/thackerBasin"
(cd "$R/thackerBasin" && /usr/bin/python3 "$tut/thackerBasin/thacker.py" bed . > /dev/null) || echo "thacker 1-D failed"
run "$R/thackerBasin"
copy "$tut/thackerBasin/basin2D" "$R/thackerBasin.basin2D"
(cd "$R/thackerBasin.basin2D" && /usr/bin/python3 "$tut/thackerBasin/thacker.py" bed . --dim 2 > /dev/null) || echo "thacker 2-D failed"
run "$R/thackerBasin.basin2D"

# The set-up tests
for t in 13-polygon 14-damBreakWet 15-bed 16-stillPond 30-badInput
do
    ./Alltest -only $t > "$out/Alltest.$t" 2>&1
    echo "$t: $(tail -1 "$out/Alltest.$t")"
done

echo "calls: $(ls "$out/calls" | wc -l), files under 0/: $(cat "$out"/calls/*/md5 | wc -l)"
fi
[ "$mode" = record ] && exit 0

# Where the code raised a message, apart from the rest
where='^ *(From function |in file .* at line [0-9]+\.?$)'
nDiff=0
for d in "$store"/calls/*
do
    n=$(basename "$d")
    for f in where rc md5 log
    do
        if [ "$f" = log ]
        then
            diff <(grep -v -E "$where" "$d/log") <(grep -v -E "$where" "$out/calls/$n/log" 2>/dev/null)
        else
            diff "$d/$f" "$out/calls/$n/$f"
        fi > /dev/null 2>&1 || { echo "differs: call $n ($(cat "$d/where")): $f"; nDiff=$((nDiff + 1)); }
    done
done
[ "$(ls "$store/calls" | wc -l)" -eq "$(ls "$out/calls" | wc -l)" ] \
    || { echo "differs: the number of calls"; nDiff=$((nDiff + 1)); }
nMoved=$(for d in "$store"/calls/*; do diff -q <(grep -E "$where" "$d/log") \
    <(grep -E "$where" "$out/calls/$(basename "$d")/log" 2>/dev/null) > /dev/null || echo; done | wc -l)
summary="$(ls "$store/calls" | wc -l) calls, $(cat "$store"/calls/*/md5 | wc -l) files under 0/, $(cat "$store"/calls/*/log | wc -l) log lines; $nMoved calls raise a message from another place in the code"
if [ "$nDiff" -eq 0 ]
then
    echo "IDENTICAL: $summary"
else
    echo "DIFFERENT ($nDiff): $summary"
    exit 1
fi
