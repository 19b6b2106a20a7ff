#!/usr/bin/python3
"""channelFlood: the inputs a flood modeller brings, written for this case.

    makeInputs.py [CASE]

- constant/bed.asc: the DEM, an ESRI ASCII grid (1-D: one row), a channel
  falling at slope S = 0.015 from b = 0.315 m at x = -1 m to -0.015 m at
  x = 21 m, nodes every 0.05 m;
- constant/n.asc: Manning's n on the same grid, 0.02 s m^-1/3 everywhere;
- constant/hydrograph.csv: the inflow at x = 0, "t,depth,velocity", the
  normal (uniform) flow of Manning's law at each depth,
  u = d^(2/3) S^(1/2)/n: 0.1 m until 12 s, rising to 0.15 m by 14 s (every
  0.25 s), held to 60 s.
"""
import os
import sys

S, N = 0.015, 0.02
D1, D2 = 0.10, 0.15
X0, DX, NX = -1.0, 0.05, 441     # nodes x = -1 .. 21


def normal_velocity(d):
    return d**(2.0/3.0)*S**0.5/N


def write_grid(path, f):
    with open(path, "w") as out:
        out.write("ncols %d\nnrows 1\nxllcenter %.10g\nyllcenter 0\ncellsize %.10g\nNODATA_value -9999\n"
                  % (NX, X0, DX))
        out.write(" ".join("%.10g" % f(X0 + k*DX) for k in range(NX)) + "\n")


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    c = os.path.join(case, "constant")
    write_grid(os.path.join(c, "bed.asc"), lambda x: S*(20.0 - x))
    write_grid(os.path.join(c, "n.asc"), lambda x: N)
    rows = [(0.0, D1)]
    for k in range(9):
        t = 12.0 + 0.25*k
        rows.append((t, D1 + (D2 - D1)*k/8.0))
    rows.append((60.0, D2))
    with open(os.path.join(c, "hydrograph.csv"), "w") as out:
        out.write("t,depth,velocity\n")
        for t, d in rows:
            out.write("%.10g,%.10g,%.10g\n" % (t, d, normal_velocity(d)))


main()
