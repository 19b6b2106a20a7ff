#!/bin/bash
# Readers of OpenFOAM cases see the cloud: foamListTimes, foamToVTK, VTK's
# OpenFOAM reader (what ParaView uses), decomposePar and reconstructPar
. "$(dirname "$0")/lib.sh" "$1"

c="$runDir/wet"
newCase shallowWater/circularDamWet "$c"
setEntry "$c/system/sphSetParticlesDict" dx 0.2
setEntry "$c/system/controlDict" endTime 0.2
setEntry "$c/system/controlDict" writeFormat ascii
solve "$c" || exit 1
n=$(sed -n 's/^Wrote \([0-9]*\) particles.*/\1/p' "$c/log.sphSetParticles")
info "wet dam, $n particles, written at 0.1 and 0.2"

# foamListTimes
times=$(cd "$c" && foamListTimes 2>/dev/null | tr '\n' ' ')
[ "$times" = "0.1 0.2 " ] && pass "foamListTimes lists 0.1 0.2" || fail "foamListTimes lists '$times'"

# foamToVTK: the cloud with all its particles and fields
(cd "$c" && runApplication foamToVTK) || fail "foamToVTK"
vtp=$(ls "$c"/VTK/lagrangian/water/*_*.vtp 2>/dev/null | sort -t_ -k2 -n | tail -1)
[ -z "$vtp" ] && vtp=$(ls "$c"/VTK/lagrangian/water/*.vtp 2>/dev/null | tail -1)
points=$(grep -o "NumberOfPoints=.[0-9]*" "$vtp" 2>/dev/null | head -1 | tr -dc 0-9)
[ "$points" = "$n" ] && pass "foamToVTK writes the cloud with $points of $n particles" \
    || fail "foamToVTK writes $points of $n particles ($vtp)"
grep -q "Name=.depth." "$vtp" && grep -q "Name=.U." "$vtp" && pass "foamToVTK writes the fields (depth, U)" \
    || fail "foamToVTK lacks the fields"

# VTK's OpenFOAM reader (ParaView's)
touch "$c/case.foam"
/usr/bin/python3 - "$c/case.foam" "$n" <<'PY'
import sys
import vtk
r = vtk.vtkOpenFOAMReader()
r.SetFileName(sys.argv[1])
r.UpdateInformation()
r.SetReadZones(0)
r.EnableAllLagrangianArrays()
r.CreateCellToPointOn()
times = r.GetTimeValues()
t = times.GetValue(times.GetNumberOfTuples() - 1)
r.UpdateTimeStep(t)
r.Update()
out = r.GetOutput()
found = None
it = out.NewIterator()
it.InitTraversal()
while not it.IsDoneWithTraversal():
    name = it.GetCurrentMetaData().Get(vtk.vtkCompositeDataSet.NAME())
    ds = it.GetCurrentDataObject()
    if name == "water":
        found = ds
    it.GoToNextItem()
n = int(sys.argv[2])
ok = found is not None and found.GetNumberOfPoints() == n
print("%s 22-readers: VTK's OpenFOAM reader sees the cloud at t = %g with %s of %d particles"
      % ("PASS" if ok else "FAIL", t, found.GetNumberOfPoints() if found else "none", n))
arrays = [found.GetPointData().GetArrayName(i) for i in range(found.GetPointData().GetNumberOfArrays())] if found else []
ok = "depth" in arrays and "U" in arrays
print("%s 22-readers: and its fields (%s)" % ("PASS" if ok else "FAIL", " ".join(sorted(arrays))))
# the mesh fields (meshFields of the tutorial) on the internal mesh
r.EnableAllCellArrays()
r.Update()
out = r.GetOutput()
mesh = None
it = out.NewIterator()
it.InitTraversal()
while not it.IsDoneWithTraversal():
    if it.GetCurrentMetaData().Get(vtk.vtkCompositeDataSet.NAME()) == "internalMesh":
        mesh = it.GetCurrentDataObject()
    it.GoToNextItem()
cells = mesh.GetCellData() if mesh else None
names = [cells.GetArrayName(i) for i in range(cells.GetNumberOfArrays())] if cells else []
depth = cells.GetArray("depth") if cells else None
ok = depth is not None and mesh.GetNumberOfCells() == depth.GetNumberOfTuples() \
    and 0.4 < depth.GetRange()[1] < 1.2 and "U" in names and "volumeFraction" in names
print("%s 22-readers: and the mesh fields on the internal mesh (%s; depth %s)"
      % ("PASS" if ok else "FAIL", " ".join(sorted(names)),
         "%.3f..%.3f" % depth.GetRange() if depth else "missing"))
PY

# decomposePar / reconstructPar round trip
cat > "$c/system/decomposeParDict" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (2 1 1); }
DICT
(cd "$c" && runApplication decomposePar -time 0.2) || fail "decomposePar"
np=0
for p in "$c"/processor*/0.2/lagrangian/water
do
    k=$(sed -n '/^[0-9][0-9]*$/{p;q}' "$p/origId" 2>/dev/null)
    np=$((np + ${k:-0}))
done
[ "$np" = "$n" ] && pass "decomposePar sends all $n particles to the processors" \
    || fail "decomposePar: $np of $n particles in processor*/"
mv "$c/0.2" "$c/0.2.serial"
(cd "$c" && runApplication reconstructPar -time 0.2) || fail "reconstructPar"
/usr/bin/python3 - "$c" <<'PY'
import sys, numpy as np
sys.path.insert(0, sys.argv[1] + "/../scripts")
import vhsphcase
c = sys.argv[1]
def load(d):
    ids = vhsphcase.read_field(c + "/" + d + "/lagrangian/water/origId")
    o = np.argsort(ids)
    depth = vhsphcase.read_field(c + "/" + d + "/lagrangian/water/depth")[o]
    U = vhsphcase.read_field(c + "/" + d + "/lagrangian/water/U")[o]
    return ids[o], depth, U
a = load("0.2.serial")
b = load("0.2")
ok = len(a[0]) == len(b[0]) and (a[0] == b[0]).all() and np.allclose(a[1], b[1], rtol=0, atol=0) \
    and np.allclose(a[2], b[2], rtol=0, atol=0)
print("%s 22-readers: reconstructPar gives back the %d particles with their fields" % ("PASS" if ok else "FAIL", len(b[0])))
ds = vhsphcase.read_internal_field(c + "/0.2.serial/depth")
dr = vhsphcase.read_internal_field(c + "/0.2/depth")
ok = ds is not None and dr is not None and ds.shape == dr.shape and np.array_equal(ds, dr)
print("%s 22-readers: and the mesh field depth of its %d cells" % ("PASS" if ok else "FAIL", 0 if ds is None else ds.size))
PY
