#!/bin/bash
# Polygons: a polygon region fills exactly the lattice sites a box or a
# half-plane test picks; a square polygon wall, a polyline round three
# sides of it with a plane for the fourth, and the mesh's one patch of four
# sides (meshPatches) give the same motion as the four plane walls they
# stand for (a column collapsing in a square pond)
. "$(dirname "$0")/lib.sh" "$1"

base="$runDir/base"
newCase shallowWater/circularDamWet "$base"
setEntry "$base/system/controlDict" writeFormat ascii
setEntry "$base/system/controlDict" writePrecision 17
setEntry "$base/system/controlDict" endTime 0.3
setEntry "$base/system/controlDict" writeInterval 0.3
setEntry "$base/system/sphSetParticlesDict" lattice square
setEntry "$base/system/sphSetParticlesDict" dx 0.1
# sites at origin + (k + 1/2) dx = multiples of 0.1, on faces of the 0.1 m mesh
# on purpose (a point on a face belongs to a cell)
setEntry "$base/system/sphSetParticlesDict" origin "(0.05 0.05 0)"
rm -f "$base/constant/sphWalls"
(cd "$base" && runApplication blockMesh) || { fail "blockMesh"; exit 1; }

# caseFrom NAME REGIONS [WALLS]: a copy of the base with these regions/walls
caseFrom()
{
    local c="$runDir/$1"
    rm -rf "$c"
    cp -r "$base" "$c"
    rm -f "$c"/log.*
    foamDictionary -entry regions -set "$2" "$c/system/sphSetParticlesDict" > /dev/null
    if [ -n "${3:-}" ]
    then
        cat > "$c/constant/sphWalls" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object sphWalls; }
$3
EOF
    fi
    (cd "$c" && runApplication sphSetParticles) || { fail "sphSetParticles in $1"; return 1; }
}

square="((-2.02 -2.02 0) (2.02 -2.02 0) (2.02 2.02 0) (-2.02 2.02 0))"
caseFrom box "{ pond { type box; min (-2.02 -2.02 -1); max (2.02 2.02 1); depth 0.5; } }" || exit 1
caseFrom polygon "{ pond { type polygon; points $square; depth 0.5; } }" || exit 1
# a triangle of depth 1 over the square: sites with x, y > 0.05, x + y < 2.12
caseFrom triangle "{ pond { type polygon; points $square; depth 0.5; }
    wedge { type polygon; points ((0.05 0.05 0) (2.07 0.05 0) (0.05 2.07 0)); depth 1; } }" || exit 1

pond="((-2.5 -2.5 0) (2.5 -2.5 0) (2.5 2.5 0) (-2.5 2.5 0))"
fill="{ pond { type polygon; points $pond; depth 0.5; }
    column { type circle; centre (0.3 -0.2 0); radius 0.6; depth 1; } }"
caseFrom polygonWall "$fill" "pond { type polygon; points $pond; fluid inside; }" || exit 1
caseFrom planeWalls "$fill" "
west  { type plane; point (-2.5 0 0); normal (1 0 0); }
east  { type plane; point (2.5 0 0); normal (-1 0 0); }
south { type plane; point (0 -2.5 0); normal (0 1 0); }
north { type plane; point (0 2.5 0); normal (0 -1 0); }" || exit 1
caseFrom polylineWall "$fill" "
tank  { type polyline; points ((-2.5 2.5 0) (-2.5 -2.5 0) (2.5 -2.5 0) (2.5 2.5 0)); fluid left; }
north { type plane; point (0 2.5 0); normal (0 -1 0); }" || exit 1
# the mesh's own sides as the walls: one patch of four planes, each a whole
# plane wall (a mesh of the pond's size)
m="$runDir/meshBox"
rm -rf "$m"
cp -r "$base" "$m"
rm -f "$m"/log.*
rectangleMesh "$m" -2.5 -2.5 2.5 2.5 50 50
foamDictionary -entry functions -remove "$m/system/controlDict" > /dev/null   # (probes beyond the pond)
foamDictionary -entry regions -set "$fill" "$m/system/sphSetParticlesDict" > /dev/null
cat > "$m/constant/sphWalls" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object sphWalls; }
box { type meshPatches; patches (sides); }
EOF
(cd "$m" && runApplication blockMesh && runApplication sphSetParticles) || { fail "set-up of meshBox"; exit 1; }

for c in polygonWall planeWalls polylineWall meshBox
do
    (cd "$runDir/$c" && runApplication vhSPHFoam) || { fail "vhSPHFoam in $c"; exit 1; }
done

PYTHONPATH="$VHSPH_TOP/tutorials/shallowWater/scripts" /usr/bin/python3 - "$runDir" <<'PY'
import sys, os
import numpy as np
from vhsphcase import Case

run = sys.argv[1]
def cloud(name, time="0"):
    return Case(os.path.join(run, name)).cloud(time, ["mass"])

def report(name, ok, value):
    print("%s 13-polygon: %s (%s)" % ("PASS" if ok else "FAIL", name, value))

box, poly, tri = cloud("box"), cloud("polygon"), cloud("triangle")
key = lambda x: set(map(tuple, np.round(x[:, :2]/0.05).astype(int)))
report("a square polygon region fills the same sites as the box",
       key(box["positions"]) == key(poly["positions"]),
       "%d and %d particles" % (len(box["positions"]), len(poly["positions"])))
x = tri["positions"]
wedge = (x[:, 0] > 0.05) & (x[:, 1] > 0.05) & (x[:, 0] + x[:, 1] < 2.12)
deep = tri["mass"] > 1.5*tri["mass"].min()     # mass follows the region depth
report("a triangle region holds exactly the sites inside it",
       np.array_equal(wedge, deep), "%d sites, %d particles deeper" % (wedge.sum(), deep.sum()))

a, b = Case(os.path.join(run, "polygonWall")), Case(os.path.join(run, "planeWalls"))
ta, tb = a.times()[-1], b.times()[-1]
ca, cb = a.cloud(ta, ["origId"]), b.cloud(tb, ["origId"])
xa = ca["positions"][np.argsort(ca["origId"])]
xb = cb["positions"][np.argsort(cb["origId"])]
c0 = Case(os.path.join(run, "polygonWall")).cloud("0", ["origId"])
x0 = c0["positions"][np.argsort(c0["origId"])]
moved = np.abs(xa - x0).max() if xa.shape == x0.shape else 0
report("the column collapsed (largest displacement above 2 dx)", moved > 0.2, "%.3f m" % moved)
diff = np.abs(xa - xb).max() if xa.shape == xb.shape else np.inf
report("a square polygon wall moves the fluid as four plane walls do (t = %s, max difference / dx < 1e-6)" % ta,
       ta == tb and diff < 1e-7, "%.2e m" % diff)
cc = Case(os.path.join(run, "polylineWall"))
tc = cc.times()[-1]
ccl = cc.cloud(tc, ["origId"])
xc = ccl["positions"][np.argsort(ccl["origId"])]
diff = np.abs(xc - xb).max() if xc.shape == xb.shape else np.inf
report("a polyline round three sides and a plane move the fluid as four plane walls do (t = %s, max difference / dx < 1e-6)" % tc,
       tc == tb and diff < 1e-7, "%.2e m" % diff)
cm = Case(os.path.join(run, "meshBox"))
tm = cm.times()[-1]
cml = cm.cloud(tm, ["origId"])
xm = cml["positions"][np.argsort(cml["origId"])]
diff = np.abs(xm - xb).max() if xm.shape == xb.shape else np.inf
report("a mesh patch of four sides (meshPatches) moves the fluid as four plane walls do (t = %s, max difference / dx < 1e-6)" % tm,
       tm == tb and diff < 1e-7, "%.2e m" % diff)
inside = np.all(np.abs(xa[:, :2]) < 2.5)
report("no particle left the polygon", inside, "max |x|, |y| %.4f" % np.abs(xa[:, :2]).max())
PY

# A dam break round a building: a quadrilateral polygon (fluid outside, gamma)
# in a channel whose walls are the mesh's one patch (meshPatches).  The run
# must reach its end (the contact barrier's old step bound collapsed the
# step to 3e-7 s at 0.27 s as the front reached the building), no particle
# may be inside the building at a write, and the energy budget (riemann
# dissipation and Manning friction counted) must close to 1e-3
b="$runDir/building"
rm -rf "$b"
newCase shallowWater/valleyFlood "$b"
rm -rf "$b/0"
cat > "$b/system/blockMeshDict" <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale 1;
vertices ((0 0 -0.05) (6 0 -0.05) (6 2 -0.05) (0 2 -0.05) (0 0 0.05) (6 0 0.05) (6 2 0.05) (0 2 0.05));
blocks (hex (0 1 2 3 4 5 6 7) (60 20 1) simpleGrading (1 1 1));
defaultPatch { name walls; type wall; }
boundary ( frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); } );
EOF
cat > "$b/constant/sphWalls" <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object sphWalls; }
box { type meshPatches; patches (walls); }
building { type polygon; points ((3 0.8 0) (3.4 0.6 0) (3.6 1.0 0) (3.2 1.2 0)); fluid outside; }
EOF
cat > "$b/system/sphSetParticlesDict" <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object sphSetParticlesDict; }
lattice square; dx 0.04; massFrom latticeSum;
regions { reservoir { type box; min (0 0 0); max (2 2 0); depth 0.4; U (0 0 0); } }
EOF
foamDictionary -entry openBoundaries -remove "$b/constant/sphProperties" > /dev/null
setEntry "$b/constant/sphProperties" bed "{ type flat; }"
setEntry "$b/constant/sphProperties" friction "{ type manning; n 0.01; }"
setEntry "$b/system/controlDict" endTime 1.5
setEntry "$b/system/controlDict" writeInterval 0.25
foamDictionary -entry functions -remove "$b/system/controlDict" > /dev/null
if solve "$b"
then
    PYTHONPATH="$VHSPH_TOP/tutorials/shallowWater/scripts" /usr/bin/python3 - "$b" <<'PY'
import re, sys
import numpy as np
from matplotlib.path import Path
from vhsphcase import Case
case = sys.argv[1]
c = Case(case)
building = Path([(3, 0.8), (3.4, 0.6), (3.6, 1.0), (3.2, 1.2)])
inside = max(int(building.contains_points(c.cloud(t)["positions"][:, :2]).sum()) for t in c.times())
reached = max(c.cloud(c.times()[-1])["positions"][:, 0])
print("%s 13-polygon: a dam break round a polygon building reaches its end, %s s, no particle inside the building at any write (%d), the front past it (largest x %.2f m)"
      % ("PASS" if inside == 0 and reached > 3.6 and c.times()[-1] == "1.5" else "FAIL", c.times()[-1], inside, reached))
changes = [abs(float(m)) for m in re.findall(r"energy \+ dissipated\s+\S+ \(relative change (\S+)\)", open(case + "/log.vhSPHFoam").read())]
worst = max(changes) if changes else float("inf")
print("%s 13-polygon: its energy budget (riemann dissipation and friction counted) closes to 1e-3 (%.2e at worst over the writes)"
      % ("PASS" if worst < 1e-3 else "FAIL", worst))
PY
fi
