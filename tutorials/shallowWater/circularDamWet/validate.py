#!/usr/bin/python3
"""circularDamWet: the paper's 8.2.2 against a radial shallow-water solution.

  validate.py [--case DIR] [--assert] [--plots]

A column r < 0.5 m of depth 1 m in a walled pond r < 5 m of depth 0.5 m,
released at t = 0.  Reference: the axisymmetric shallow-water equations by
finite volumes on annuli (scripts/radialShallowWater.py: HLL fluxes, MUSCL,
SSP-RK2, 4000 cells, wall at r = 5 m).  Measures, at t = 0.2, 0.4, 0.8 s:
the L1 error of the particles' depths against the reference at their radii,
weighted by the particles' areas, over the pond (and within the disturbed
region), relative to the initial outer depth; the total mass; particles
beyond the wall.
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("VHSPH_PROJECT_DIR", ""), "tutorials", "shallowWater", "scripts"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import circularDam  # noqa: E402
import vhsphcase  # noqa: E402

R1, R2, D1, D2 = 0.5, 5.0, 1.0, 0.5
TIMES = [0.2, 0.4, 0.8]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", default=".")
    ap.add_argument("--assert", dest="check", action="store_true")
    ap.add_argument("--bars", nargs="+", type=float, default=[0.03],
                    help="bars of the depth L1 (of the outer depth) at each time, or one for "
                         "all (the tutorial's 3%%; the fast variant of tests/12 passes about "
                         "1.5 times its own errors)")
    ap.add_argument("--plots", action="store_true")
    a = ap.parse_args()

    case = vhsphcase.Case(a.case)
    r_ref, d_refs = circularDam.reference(R2, lambda r: np.where(r <= R1, D1, D2), TIMES, wall=True)

    fields = ["mass", "rho", "depth"]
    res = {"times": TIMES, "L1": [], "L1disturbed": [], "max": []}
    clouds = []
    for t, dref in zip(TIMES, d_refs):
        c = circularDam.cloud_at(case, t, fields)
        clouds.append(c)
        e = circularDam.profile_errors(c, r_ref, dref, D2)
        # the disturbed region: out to where the reference departs from D2
        moved = r_ref[np.abs(dref - D2) > 1e-3]
        r_dist = (moved.max() if moved.size else R1) + 0.5
        ed = circularDam.profile_errors(c, r_ref, dref, D2, r_limit=r_dist)
        res["L1"].append(e["L1"])
        res["max"].append(e["max"])
        res["L1disturbed"].append(ed["L1"])

    # The depth on the background mesh (meshFields), where it was written:
    # L1 over the cells inside the pond, away from the wall's cells
    centres, _ = vhsphcase.block_cell_centres(a.case)
    rc = np.hypot(centres[:, 0], centres[:, 1])
    pond = rc < R2 - 0.2
    meshDepths = []
    for t, dref in zip(TIMES, d_refs):
        name = min(case.times(), key=lambda s: abs(float(s) - t))
        path = os.path.join(a.case, name, "depth")
        d = vhsphcase.read_internal_field(path) if os.path.isfile(path) else None
        meshDepths.append(d)
        if d is not None:
            ref = np.interp(rc[pond], r_ref, dref)
            res.setdefault("meshL1", []).append(float(np.mean(np.abs(d[pond] - ref))/D2))

    masses, counts, rmax = [], [], 0.0
    for tn in case.times():
        c = case.cloud(tn, ["mass"])
        masses.append(float(c["mass"].sum()))
        counts.append(len(c["mass"]))
        rmax = max(rmax, float(np.hypot(c["positions"][:, 0], c["positions"][:, 1]).max()))
    res["massRelChange"] = float(np.max(np.abs(np.array(masses)/masses[0] - 1)))
    res["particles"] = counts
    res["maxRadius"] = rmax

    print("circularDamWet against the radial reference (%d particles)" % counts[0])
    for t, l1, l1d, mx in zip(TIMES, res["L1"], res["L1disturbed"], res["max"]):
        print("  t = %.1f s: depth L1 %.3e of the outer depth (%.3e within the disturbed region), max %.3e"
              % (t, l1, l1d, mx))
    if "meshL1" in res:
        print("  depth on the mesh (%d cells in the pond): L1 %s of the outer depth at t = %s s"
              % (pond.sum(), " ".join("%.3e" % e for e in res["meshL1"]),
                 " ".join("%g" % t for t in TIMES)))
    print("  mass: max rel. change %.3e; particles %d..%d; largest radius %.6f m (wall at %g)"
          % (res["massRelChange"], min(counts), max(counts), rmax, R2))
    with open(os.path.join(a.case, "validation.json"), "w") as f:
        json.dump(res, f, indent=1)

    if a.plots:
        circularDam.plot_profiles([[c] for c in clouds], TIMES, r_ref, d_refs,
                                  os.path.join(a.case, "profiles.png"),
                                  "circularDamWet: depth against radius", 3.5)
        c0 = case.cloud(case.times()[0], fields)
        circularDam.plot_top([[c0] + clouds], [0.0] + TIMES, os.path.join(a.case, "topView.png"),
                             "circularDamWet: top view, depth (paper Figs. 12-13)", extent=3.5,
                             vmin=0.35, vmax=0.7)

        if all(d is not None for d in meshDepths):
            circularDam.plot_mesh_top(centres, meshDepths, TIMES, os.path.join(a.case, "meshDepth.png"),
                                      "circularDamWet: depth on the background mesh (meshFields)",
                                      extent=3.5, vmin=0.35, vmax=0.7)

    if a.check:
        bars = a.bars if len(a.bars) == len(TIMES) else [a.bars[0]]*len(TIMES)
        checks = [("depth L1 at t = %.1f s below %g%% of the outer depth" % (t, 100*b), l1 < b, l1)
                  for t, l1, b in zip(TIMES, res["L1"], bars)]
        checks.append(("mass exact (1e-14), no particle lost",
                       res["massRelChange"] < 1e-14 and len(set(counts)) == 1, res["massRelChange"]))
        checks.append(("no particle beyond the outer wall", rmax <= R2, rmax - R2))
        for t, l1, b in zip(TIMES, res.get("meshL1", []), bars):
            checks.append(("depth on the mesh: L1 at t = %.1f s below %g%% of the outer depth" % (t, 100*b),
                           l1 < b, l1))
        return vhsphcase.report_checks("circularDamWet", checks)
    return 0


if __name__ == "__main__":
    sys.exit(main())
