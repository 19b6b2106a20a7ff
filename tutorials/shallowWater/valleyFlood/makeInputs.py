#!/usr/bin/python3
"""valleyFlood: the inputs a flood modeller brings, written for this case.

    makeInputs.py [CASE]

- constant/dem.asc: the DEM, an ESRI ASCII grid of 0.05 m cells over
  -1 < x < 11 m, -2 < y < 2 m: a valley falling at S = 0.02 along x with a
  parabolic cross-section, b = S (10 - x) + C y^2, C = 0.05 m^-1;
- constant/hydrograph.csv: the inflow, "t,depth,velocity": 4 cm at 0.3 m/s
  until 5 s, rising to 8 cm at 0.5 m/s by 10 s, held to 60 s.
"""
import os
import sys

S, C = 0.02, 0.05
X0, Y0, DX, NX, NY = -1.0, -2.0, 0.05, 241, 81     # nodes x = -1 .. 11, y = -2 .. 2
HYDROGRAPH = [(0, 0.04, 0.3), (5, 0.04, 0.3), (10, 0.08, 0.5), (60, 0.08, 0.5)]


def bed(x, y):
    return S*(10.0 - x) + C*y*y


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    c = os.path.join(case, "constant")
    with open(os.path.join(c, "dem.asc"), "w") as out:
        out.write("ncols %d\nnrows %d\nxllcenter %.10g\nyllcenter %.10g\ncellsize %.10g\nNODATA_value -9999\n"
                  % (NX, NY, X0, Y0, DX))
        for j in reversed(range(NY)):       # the first row is the northernmost
            y = Y0 + j*DX
            out.write(" ".join("%.10g" % bed(X0 + k*DX, y) for k in range(NX)) + "\n")
    with open(os.path.join(c, "hydrograph.csv"), "w") as out:
        out.write("t,depth,velocity\n")
        for t, d, u in HYDROGRAPH:
            out.write("%.10g,%.10g,%.10g\n" % (t, d, u))


main()
