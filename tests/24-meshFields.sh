#!/bin/bash
# Fields on the background mesh (meshFields): written with the cloud at the
# write times, read by OpenFOAM's own tools and foamToVTK; the interpolated
# depth holds the water volume of the particles and the undisturbed depth,
# and the volume fraction sees the images of a symmetry plane and of
# periodic sides (about 1 up to them, 0 behind the plane)
. "$(dirname "$0")/lib.sh" "$1"

# 1. The wet dam: depth, U and volumeFraction on the tutorial's mesh
c="$runDir/wet"
newCase shallowWater/circularDamWet "$c"
setEntry "$c/system/sphSetParticlesDict" dx 0.05
setEntry "$c/system/controlDict" endTime 0.2
setEntry "$c/system/controlDict" writeFormat ascii
setEntry "$c/constant/sphProperties" meshFields "(depth U volumeFraction)"
solve "$c" || exit 1

got=$(cd "$c/0.2" && ls -p | grep -v / | tr '\n' ' ')
[ "$got" = "U depth volumeFraction " ] && pass "wet dam: 0.2 holds the mesh fields asked for ($got)" \
    || fail "wet dam: 0.2 holds '$got'"

(cd "$c" && runApplication postProcess -func writeCellVolumes -time 0.2 \
    && runApplication -s magU postProcess -func 'mag(U)' -time 0.2) \
    && [ -f "$c/0.2/mag(U)" ] && pass "wet dam: postProcess reads the mesh fields (writeCellVolumes, mag(U))" \
    || fail "wet dam: postProcess on the mesh fields (see $c/log.postProcess*)"

(cd "$c" && runApplication foamToVTK -time 0.2) \
    && grep -q -E "volScalar *:.* depth .*volumeFraction" "$c/log.foamToVTK" \
    && grep -q "volVector *: U" "$c/log.foamToVTK" \
    && pass "wet dam: foamToVTK converts depth, volumeFraction and U" \
    || fail "wet dam: foamToVTK (see $c/log.foamToVTK)"

/usr/bin/python3 - "$c" "$VHSPH_TOP" <<'PY'
import sys
import numpy as np
sys.path.insert(0, sys.argv[2] + "/tutorials/shallowWater/scripts")
import vhsphcase as v
c = sys.argv[1]
t = c + "/0.2/"
depth = v.read_internal_field(t + "depth")
frac = v.read_internal_field(t + "volumeFraction")
vol = v.read_internal_field(t + "V")
cloud = c + "/0.2/lagrangian/water/"
mass = v.read_field(cloud + "mass")
# the mesh: one block over [-5.2, 5.2]^2, 0.1 thick (blockMeshDict)
centres, n = v.block_cell_centres(c)
r = np.hypot(centres[:, 0], centres[:, 1])
thickness = 0.1
water = mass.sum()/1000.0          # m^3: sum m / rhoW
onMesh = (depth*vol/thickness).sum()
err = abs(onMesh - water)/water
print("%s 24-meshFields: wet dam: the depth on the mesh holds the particles' water volume: %.6g m^3 against %.6g (relative %.2e, bar 1e-2)"
      % ("PASS" if err < 1e-2 else "FAIL", onMesh, water, err))
far = (r > 2.0) & (r < 4.0)
e = np.abs(depth[far] - 0.5).max()/0.5
print("%s 24-meshFields: wet dam: undisturbed depth 0.5 m in the %d cells at 2 < r < 4 m to %.2e (bar 5e-3)"
      % ("PASS" if e < 5e-3 else "FAIL", far.sum(), e))
outside = r > 5.3
ok = outside.sum() > 0 and np.all(depth[outside] == 0) and np.all(frac[outside] == 0)
print("%s 24-meshFields: wet dam: depth and volumeFraction are 0 in the %d cells beyond the pond wall"
      % ("PASS" if ok else "FAIL", outside.sum()))
PY

# 2. The dam break strip: a symmetry plane at x = 0 and periodic sides in y;
# the first cell column (centres at x = -0.05) is behind the plane
c="$runDir/strip"
newCase shallowWater/damBreak1D "$c"
setEntry "$c/system/sphSetParticlesDict" dx 0.02
setEntry "$c/system/controlDict" endTime 0.1
setEntry "$c/system/controlDict" writeInterval 0.1
setEntry "$c/system/controlDict" writeFormat binary
setEntry "$c/system/controlDict" functions "{}"
setEntry "$c/constant/sphProperties" meshFields "(depth volumeFraction)"
solve "$c" || exit 1
/usr/bin/python3 - "$c" "$VHSPH_TOP" <<'PY'
import sys
import numpy as np
sys.path.insert(0, sys.argv[2] + "/tutorials/shallowWater/scripts")
import vhsphcase as v
c = sys.argv[1]
depth = v.read_internal_field(c + "/0.1/depth").reshape(10, 121)
frac = v.read_internal_field(c + "/0.1/volumeFraction").reshape(10, 121)
# columns: centre x = -0.05 + 0.1 k; the reservoir x < 1.5 is undisturbed at 0.1 s
behind = frac[:, 0]
wall = frac[:, 1]              # x = 0.05, the first column in the fluid
inside = frac[:, 1:15]
ok = np.all(behind == 0) and np.all(depth[:, 0] == 0)
print("%s 24-meshFields: strip: nothing behind the symmetry plane (x = -0.05)" % ("PASS" if ok else "FAIL"))
e = np.abs(wall - 1).max()
print("%s 24-meshFields: strip: volumeFraction beside the symmetry plane, top and bottom rows included (periodic), within %.2e of 1 (bar 2e-2)"
      % ("PASS" if e < 2e-2 else "FAIL", e))
e = np.abs(depth[:, 1:15] - 1).max()
print("%s 24-meshFields: strip: depth 1 m in the reservoir (0 < x < 1.4) to %.2e (bar 1e-2)"
      % ("PASS" if e < 1e-2 else "FAIL", e))
dry = frac[:, 50:]             # x > 4.95: ahead of the front at 0.1 s
print("%s 24-meshFields: strip: dry bed ahead of the front (volumeFraction 0)" % ("PASS" if np.all(dry == 0) else "FAIL"))
PY
