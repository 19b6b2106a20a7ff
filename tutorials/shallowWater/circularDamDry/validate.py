#!/usr/bin/python3
"""circularDamDry: the paper's 8.2.1, variable h against constant h, and
against a radial shallow-water solution.

  validate.py [--case DIR] [--assert] [--plots]

A column r < 0.5 m of depth 1 m on a dry bed, released at t = 0; Allrun runs
it with variable h (this case) and constant h (constantH/).  Measures, at
t = 0.1, 0.2, 0.3, 0.4, 0.6 s: each run's neighbour counts (the range the
variable-h run starts with, and how far each run leaves it), the depth L1
error of the particles against the radial reference (scripts/
radialShallowWater.py, 4000 cells on r < 6 m) weighted by the particles'
areas, relative to the initial depth, and the spread (largest radius).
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

R0, D0 = 0.5, 1.0
TIMES = [0.1, 0.2, 0.3, 0.4, 0.6]


def run_measures(case, r_ref, d_refs):
    out = {"L1": [], "max": [], "minNeighbours": [], "maxNeighbours": [], "radius": []}
    clouds = []
    for t, dref in zip(TIMES, d_refs):
        c = circularDam.cloud_at(case, t, ["mass", "rho", "depth", "nNeighbours", "smoothingLength"])
        clouds.append(c)
        e = circularDam.profile_errors(c, r_ref, dref, D0)
        out["L1"].append(e["L1"])
        out["max"].append(e["max"])
        out["minNeighbours"].append(int(c["nNeighbours"].min()))
        out["maxNeighbours"].append(int(c["nNeighbours"].max()))
        out["radius"].append(float(np.hypot(c["positions"][:, 0], c["positions"][:, 1]).max()))
    return out, clouds


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", default=".")
    ap.add_argument("--constant", default=None, help="the constant-h case (default CASE/constantH)")
    ap.add_argument("--assert", dest="check", action="store_true")
    ap.add_argument("--plots", action="store_true")
    a = ap.parse_args()
    const_dir = a.constant or os.path.join(a.case, "constantH")

    r_ref, d_refs = circularDam.reference(6.0, lambda r: np.where(r <= R0, D0, 0.0), TIMES, wall=True)

    var_case = vhsphcase.Case(a.case)
    # the range the variable-h run starts with: its initial density solution,
    # as the solver's log reports it (the start time holds only the input)
    import re
    start_range = None
    log = os.path.join(a.case, "log.vhSPHFoam")
    if os.path.isfile(log):
        with open(log) as f:
            m = re.search(r"Initial density solution\n.*neighbours min (\d+) mean \S+ max (\d+)", f.read())
        if m:
            start_range = (int(m.group(1)), int(m.group(2)))
    first = var_case.times()[1]
    c_first = var_case.cloud(first, ["nNeighbours"])
    if start_range is None:
        start_range = (int(c_first["nNeighbours"].min()), int(c_first["nNeighbours"].max()))

    var, var_clouds = run_measures(var_case, r_ref, d_refs)
    res = {"times": TIMES, "startRange": start_range, "variable": var}
    have_const = os.path.isdir(const_dir)
    if have_const:
        const, const_clouds = run_measures(vhsphcase.Case(const_dir), r_ref, d_refs)
        res["constant"] = const

    print("circularDamDry (%d particles); neighbours at the start: %d..%d"
          % (len(c_first["nNeighbours"]), start_range[0], start_range[1]))
    print("  %6s | %-34s | %-34s" % ("t [s]", "variable h: L1, neighbours, radius", "constant h: L1, neighbours, radius"))
    for i, t in enumerate(TIMES):
        line = "  %6.2f | %8.3e %3d..%-3d %6.3f m" % (t, var["L1"][i], var["minNeighbours"][i], var["maxNeighbours"][i], var["radius"][i])
        if have_const:
            line += "     | %8.3e %3d..%-3d %6.3f m" % (const["L1"][i], const["minNeighbours"][i], const["maxNeighbours"][i], const["radius"][i])
        print(line)
    # reference front: outermost radius with depth > 1e-3 m
    fronts = [float(r_ref[np.nonzero(d > 1e-3)[0].max()]) for d in d_refs]
    print("  reference front (depth > 1e-3 m): " + ", ".join("%.3f" % f for f in fronts) + " m")
    res["referenceFront"] = fronts
    with open(os.path.join(a.case, "validation.json"), "w") as f:
        json.dump(res, f, indent=1)

    if a.plots:
        sets = [[c] for c in var_clouds]
        labels = ["variable h"]
        if have_const:
            sets = [[cv, cc] for cv, cc in zip(var_clouds, const_clouds)]
            labels = ["variable h", "constant h"]
        circularDam.plot_profiles(sets, TIMES, r_ref, d_refs, os.path.join(a.case, "profiles.png"),
                                  "circularDamDry: depth against radius", 4.0, labels=labels)
        pick = [0, 3, 4]
        rows = [[var_clouds[i] for i in pick]]
        names = ["variable h"]
        if have_const:
            rows.append([const_clouds[i] for i in pick])
            names.append("constant h")
        circularDam.plot_top(rows, [TIMES[i] for i in pick], os.path.join(a.case, "neighbours.png"),
                             "circularDamDry: neighbour counts (paper Figs. 10-11)", field="nNeighbours",
                             extent=4.0, vmax=max(start_range[1], 1), rows_labels=names)

    if a.check:
        # A neighbour count is a whole number of particles within 2h: as the
        # rings of the start deform it moves by a few either way, so the
        # check allows the start's range widened by 3
        lo, hi = start_range[0] - 3, start_range[1] + 3
        var_ok = min(var["minNeighbours"]) >= lo and max(var["maxNeighbours"]) <= hi
        checks = [("variable h keeps every neighbour count in %d..%d (the start's %d..%d +/- 3) up to 0.6 s"
                   % (lo, hi, start_range[0], start_range[1]), var_ok, min(var["minNeighbours"]))]
        if have_const:
            const_out = min(const["minNeighbours"]) < lo
            checks.append(("constant h leaves that range (minimum %d)" % min(const["minNeighbours"]),
                           const_out, min(const["minNeighbours"])))
        return vhsphcase.report_checks("circularDamDry", checks, "%g")
    return 0


if __name__ == "__main__":
    sys.exit(main())
