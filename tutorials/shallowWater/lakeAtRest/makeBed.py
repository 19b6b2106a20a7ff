#!/usr/bin/python3
"""lakeAtRest: the beds, as ESRI ASCII grids for the raster bed of
constant/sphProperties.

  makeBed.py CASE {bump|step|hill|step2D} [--spacing DX]

  bump  b = max(0, 0.2 - 0.05 (x - 10)^2) on [0, 25] (the bump of the
        well-balanced tests of Goutal and Maurel 1997, and of SWASHES,
        Delestre et al. 2013, section 3.1.1: lake at rest with an immersed
        bump)
  step  b = 0.2 for x > 12.5, 0 before, on [0, 25]: a step of the bed,
        sharp on the grid (the raster's spline rounds it over one spacing)
  hill  b = 0.2 exp(-((x - 5)^2 + (y - 5)^2)/(2 s^2)), s = 1 m, on the
        periodic square [0, 10]^2: a fully submerged Gaussian hill (2-D)
  step2D  on the same periodic square, b = 0.2 on the band
        2.5 < (x - y) mod 10 < 7.5 (2-D): two steps at 45 degrees to the
        lattice, each smoothed by a Gaussian of sigma = 0.1 m across it (the
        lattice's dx; the erf profile), periodic images included

The grid has nodes every DX (default 0.01 m in 1-D, 0.05 m in 2-D) and
covers the background mesh (constant/polyMesh or blockMeshDict bounds)
with two nodes to spare.
"""
import argparse
import os

import math

import numpy as np


def bump(x, y):
    return np.maximum(0.0, 0.2 - 0.05*(x - 10)**2)


def step(x, y):
    return np.where(x > 12.5, 0.2, 0.0)


LY = 116*0.05*np.sqrt(3.0)   # 116 rows of the hexagonal lattice of dx 0.1 or 58 of 0.2


def hill(x, y):
    return 0.2*np.exp(-((x - 5)**2 + (y - 5)**2)/2.0)


STEP2D_SIGMA = 0.1


def step2D(x, y):
    # u = (x - y) mod 10: the distance across the steps is |du|/sqrt(2)
    u = np.mod(x - y, 10.0)
    s = STEP2D_SIGMA*np.sqrt(2.0)
    phi = np.vectorize(lambda z: 0.5*(1.0 + math.erf(z/math.sqrt(2.0))))
    return sum(0.2*(phi((u - 2.5 + 10*k)/s) - phi((u - 7.5 + 10*k)/s)) for k in (-1, 0, 1))


BEDS = {"bump": (bump, 1, (-0.1, 25.1), (0, 0)),
        "step": (step, 1, (-0.1, 25.1), (0, 0)),
        "hill": (hill, 2, (0, 10), (0, 10)),
        "step2D": (step2D, 2, (0, 10), (0, 10))}


def write_esri(path, f, dim, xr, yr, d):
    x0, x1 = xr[0] - 2*d, xr[1] + 2*d
    nx = int(np.ceil((x1 - x0)/d)) + 1
    x = x0 + d*np.arange(nx)
    if dim == 1:
        y = np.array([0.0])
        y0 = 0.0
    else:
        y0, y1 = yr[0] - 2*d, yr[1] + 2*d
        ny = int(np.ceil((y1 - y0)/d)) + 1
        y = y0 + d*np.arange(ny)
    X, Y = np.meshgrid(x, y)
    b = f(X, Y)
    with open(path, "w") as out:
        out.write("ncols %d\nnrows %d\nxllcenter %.10g\nyllcenter %.10g\ncellsize %.10g\n"
                  % (len(x), len(y), x0, y0, d))
        for row in b[::-1]:
            out.write(" ".join("%.12g" % v for v in row) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("bed", choices=sorted(BEDS))
    ap.add_argument("--spacing", type=float, default=None)
    a = ap.parse_args()
    f, dim, xr, yr = BEDS[a.bed]
    d = a.spacing or (0.01 if dim == 1 else 0.05)
    os.makedirs(os.path.join(a.case, "constant"), exist_ok=True)
    write_esri(os.path.join(a.case, "constant", "bed.asc"), f, dim, xr, yr, d)


if __name__ == "__main__":
    main()
