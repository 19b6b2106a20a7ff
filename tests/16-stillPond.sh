#!/bin/bash
# A still pond (radius 2 m, depth 0.5 m, polar lattice dx 0.1) inside a
# circle wall, with mirror ghosts and with the gamma wall: the lattice
# fills the pond up to its wall (the outer ring whole: a ring at dx/2 from
# the wall kept in part left holes at the edge, and the gamma pond then
# reached 12.5 m/s and collapsed its step), and the water stays near rest
# over 1 s.  The bars are about 1.5 times the speeds measured: this is not
# yet the lake at rest of 1e-3 sqrt(g d) (see the README's Limitations)
. "$(dirname "$0")/lib.sh" "$1"

pond()
{
    local c="$runDir/$1" boundary="$2"
    newCase shallowWater/circularDamWet "$c"
    sed -i 's/-5.2/-2.2/g; s/ 5.2/ 2.2/g; s/(104 104 1)/(22 22 1)/' "$c/system/blockMeshDict"
    setEntry "$c/constant/sphWalls" pond/radius 2
    setEntry "$c/constant/sphWalls" pond/boundary "$boundary"
    setEntry "$c/system/sphSetParticlesDict" dx 0.1
    setEntry "$c/system/sphSetParticlesDict" regions \
        "{ pond { type annulus; centre (0 0 0); innerRadius 0; outerRadius 2; depth 0.5; } }"
    setEntry "$c/system/controlDict" endTime 1
    setEntry "$c/system/controlDict" writeInterval 0.25
    setEntry "$c/system/controlDict" functions "{}"
    (cd "$c" && runApplication blockMesh && runApplication sphSetParticles \
        && runApplication vhSPHFoam)
}

# check CASE BOUNDARY BAR: the outer ring and the largest speed over the run
check()
{
    local c="$runDir/$1" out
    out=$(/usr/bin/python3 - "$c" "$VHSPH_TOP" "$3" <<'PY'
import sys, numpy as np
sys.path.insert(0, sys.argv[2] + "/tutorials/shallowWater/scripts")
import vhsphcase
c = vhsphcase.Case(sys.argv[1])
bar = float(sys.argv[3])
x = c.cloud("0", ["depth"])["positions"]
r = np.linalg.norm(x[:, :2], axis=1)
dx, R = 0.1, 2.0
outer = int(((r > R - dx) & (r < R)).sum())
ring = 2*np.pi*(R - dx/2)/dx
vmax, dmax = 0.0, 0.0
for t in c.times()[1:]:
    cl = c.cloud(t, ["U", "depth"])
    vmax = max(vmax, np.linalg.norm(cl["U"].reshape(-1, 3), axis=1).max())
    dmax = max(dmax, abs(cl["depth"] - 0.5).max()/0.5)
s = vmax/np.sqrt(9.81*0.5)
print("%d %.1f %.3e %.3e %d" % (outer, ring, s, dmax, int(abs(outer - ring) <= 1 and s < bar)))
PY
)
    read outer ring speed depthDev ok <<< "$out"
    if [ "${ok:-0}" = 1 ]
    then
        pass "$2 pond: outer ring $outer particles (2 pi r/dx = $ring), largest speed over 1 s $speed sqrt(g d) (bar $3), depth within $depthDev of d"
    else
        fail "$2 pond: outer ring '$outer' particles (2 pi r/dx = $ring), largest speed $speed sqrt(g d) (bar $3)"
    fi
}

if pond mirrorPond mirror
then
    check mirrorPond mirror 0.13
else
    fail "mirror pond: the run failed (see $runDir/mirrorPond/log.vhSPHFoam)"
fi
if pond gammaPond gamma
then
    check gammaPond gamma 0.37
else
    fail "gamma pond: the run failed (see $runDir/gammaPond/log.vhSPHFoam)"
fi
