#!/usr/bin/python3
"""damBreakWet1D: compare with Stoker's exact wet-bed dam break.

  validate.py [--case DIR] [--assert] [--plots] [--convergence DIR DIR ...]
              [--ratios DIR DIR ...]

Depth h0 for x < x0, h1 = r h0 for x > x0, at rest; the exact solution
(scripts/stoker.py: Stoker 1957 section 10.8, SWASHES section 4.1.1) is a
rarefaction, a middle state (h_m, u_m) and a bore of speed s.

Measures at the last write (the end time T): each particle's depth and
velocity against the exact ones at its position, as L1 errors over the
disturbed stretch x0 - c0 T - 0.25 < x < x0 + s T + 0.25 (each particle
weighs its length m/rho), relative to h0 and to c0 = sqrt(g h0); the bore's
position (where the depth crosses (h_m + h1)/2) against x0 + s T; the total
mass, the particles within the channel, and whether the run reached T.
--assert checks the bars below (the case's r and dx must have bars) and
prints PASS/FAIL lines.  --convergence prints the L1 table over resolutions,
--ratios the table over depth ratios (a run that stopped early is listed as
such).
"""
import argparse
import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("VHSPH_PROJECT_DIR", ""), "tutorials", "shallowWater", "scripts"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import vhsphcase  # noqa: E402
import stoker  # noqa: E402

g = 9.81
x0 = 4.0
channel = (0.0, 12.0)
margin = 0.25

# Bars, about 1.5 times the errors measured (README) with riemann
# dissipation and equal masses, by (r, dx): L1 of depth / h0, L1 of u / c0,
# and the bore's position in m (1.5 times its error, at least half a dx)
BARS = {
    (0.1, 0.02): {"depthL1": 9.3e-3, "velocityL1": 1.9e-2, "bore": 0.01},
    (0.1, 0.01): {"depthL1": 5.0e-3, "velocityL1": 8.4e-3, "bore": 0.0059},
    (0.1, 0.005): {"depthL1": 2.5e-3, "velocityL1": 4.3e-3, "bore": 0.0025},
    (0.01, 0.02): {"depthL1": 1.3e-2, "velocityL1": 6.0e-2, "bore": 0.23},
    (0.9, 0.02): {"depthL1": 2.0e-3, "velocityL1": 2.0e-3, "bore": 0.01},
    (0.01, 0.005): {"depthL1": 4.1e-3, "velocityL1": 1.6e-2, "bore": 0.027},
    (0.05, 0.005): {"depthL1": 3.0e-3, "velocityL1": 6.3e-3, "bore": 0.0039},
    (0.3, 0.005): {"depthL1": 1.5e-3, "velocityL1": 2.0e-3, "bore": 0.0025},
    (0.5, 0.005): {"depthL1": 1.2e-3, "velocityL1": 1.45e-3, "bore": 0.0025},
    (0.9, 0.005): {"depthL1": 7.3e-4, "velocityL1": 7.5e-4, "bore": 0.0025},
}
# The time step: its median over the run at least this part of the first
# CFL step (a particle whose h shrinks makes it fall: 0.037 with lattice
# masses at h1/h0 = 0.01)
MIN_MEDIAN_STEP = 0.5


def entry(path, key):
    with open(path) as f:
        text = re.sub(r"//.*", "", f.read())
    m = re.search(r"^\s*%s\s+([^;]+);" % key, text, re.M)
    return m.group(1).strip() if m else None


def region_depth(case_path, region):
    with open(os.path.join(case_path, "system", "sphSetParticlesDict")) as f:
        text = re.sub(r"//.*", "", f.read())
    m = re.search(r"\b%s\s*\{[^}]*?\bdepth\s+([0-9.eE+-]+)\s*;" % region, text, re.S)
    return float(m.group(1))


def setup(case_path):
    sp = os.path.join(case_path, "system", "sphSetParticlesDict")
    cd = os.path.join(case_path, "system", "controlDict")
    h0 = region_depth(case_path, "dam")
    h1 = region_depth(case_path, "downstream")
    return {
        "h0": h0, "h1": h1, "ratio": h1/h0,
        "dx": float(entry(sp, "dx")),
        "equalMass": (entry(sp, "equalMass") or "false") in ("true", "yes", "on"),
        "endTime": float(entry(cd, "endTime")),
    }


def measure(case_path):
    s = setup(case_path)
    h0, h1 = s["h0"], s["h1"]
    exact = stoker.Stoker(h0, h1, x0, g)
    c0 = exact.c0
    case = vhsphcase.Case(case_path)
    times = case.times()
    last = times[-1]
    T = float(last)
    res = dict(s)
    res.update({
        "case": os.path.abspath(case_path), "time": T,
        "reachedEnd": bool(abs(T - s["endTime"]) < 1e-9),
        "exact": {"hm": exact.hm, "um": exact.um, "boreSpeed": exact.s},
    })

    cloud = case.cloud(last, ["mass", "rho", "depth", "U"])
    x = cloud["positions"][:, 0]
    length = cloud["mass"]/cloud["rho"]
    d_ex, u_ex = exact.solution(x, T)
    lo, hi = exact.disturbed(T)
    inside = (x > lo - margin) & (x < hi + margin)
    w = length[inside]
    res["depthL1"] = float((w*np.abs(cloud["depth"][inside] - d_ex[inside])).sum()/w.sum()/h0)
    res["velocityL1"] = float((w*np.abs(cloud["U"][inside, 0] - u_ex[inside])).sum()/w.sum()/c0)
    res["particles"] = int(len(x))

    # The bore: the last crossing of the mid depth, from downstream
    order = np.argsort(x)
    xs, ds = x[order], cloud["depth"][order]
    mid = 0.5*(exact.hm + h1)
    above = np.nonzero(ds > mid)[0]
    bore = np.nan
    if len(above) and above[-1] + 1 < len(xs):
        k = above[-1]
        bore = xs[k] + (ds[k] - mid)/(ds[k] - ds[k + 1])*(xs[k + 1] - xs[k])
    res["bore"] = {"position": float(bore), "exact": float(x0 + exact.s*T),
                   "error": float(bore - (x0 + exact.s*T))}
    res["profile"] = {"x": xs.tolist(), "depth": ds.tolist(),
                      "u": cloud["U"][order, 0].tolist()}

    masses, counts, xmin, xmax = [], [], [], []
    for tn in times:
        c = case.cloud(tn, ["mass"])
        masses.append(float(c["mass"].sum()))
        counts.append(len(c["mass"]))
        xmin.append(float(c["positions"][:, 0].min()))
        xmax.append(float(c["positions"][:, 0].max()))
    m0 = case.cloud(times[0], ["mass"])["mass"]
    res["mass"] = {"initial": masses[0],
                   "maxRelChange": float(np.max(np.abs(np.array(masses)/masses[0] - 1))),
                   "particles": [min(counts), max(counts)],
                   "spreadOfParticleMasses": float((m0.max() - m0.min())/m0.mean())}
    res["withinChannel"] = bool(min(xmin) >= channel[0] and max(xmax) <= channel[1])
    res["timeStep"] = time_steps(case_path)
    return res


def time_steps(case_path):
    """The steps of the solver's log: their number, the first CFL step (the
    second deltaT: the first is controlDict's), the median and the smallest,
    and the execution time."""
    steps, seconds = [], float("nan")
    log = os.path.join(case_path, "log.vhSPHFoam")
    if os.path.isfile(log):
        with open(log) as f:
            for line in f:
                if line.startswith("deltaT = "):
                    steps.append(float(line.split()[2]))
                elif line.startswith("ExecutionTime = "):
                    seconds = float(line.split()[2])
    if len(steps) < 2:
        return {"steps": len(steps)}
    a = np.array(steps)
    return {"steps": len(a), "firstCFL": float(a[1]), "median": float(np.median(a)),
            "min": float(a.min()), "medianOverFirst": float(np.median(a)/a[1]),
            "executionTime": seconds}


def plots(res, outdir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    exact = stoker.Stoker(res["h0"], res["h1"], x0, g)
    xs = np.linspace(channel[0], channel[1], 2400)
    d, u = exact.solution(xs, res["time"])
    p = res["profile"]
    for field, ex, name, label in (("depth", d, "profile.png", "depth [m]"),
                                   ("u", u, "velocity.png", "u [m/s]")):
        fig, ax = plt.subplots(figsize=(6, 3.5))
        ax.plot(p["x"], p[field], ".", ms=2, label="vhSPHFoam particles")
        ax.plot(xs, ex, "k--", lw=1, label="Stoker")
        ax.set_xlabel("x [m]"); ax.set_ylabel(label)
        ax.set_title("h1/h0 = %g, t = %g s, L1 %.2e" % (res["ratio"], res["time"],
                     res["depthL1" if field == "depth" else "velocityL1"]))
        ax.legend(); fig.tight_layout(); fig.savefig(os.path.join(outdir, name), dpi=110)
        plt.close(fig)


def table(dirs):
    rows = []
    for d in dirs:
        try:
            rows.append(measure(d))
        except Exception as e:  # a run that wrote nothing
            rows.append({"case": d, "error": str(e)})
    return rows


def convergence(dirs, outdir):
    rows = sorted(table(dirs), key=lambda r: -r["dx"])
    out = []
    print("Convergence (h1/h0 = %g, t = %g s; L1 over the disturbed stretch):" % (rows[0]["ratio"], rows[0]["time"]))
    print("  %8s %9s %12s %8s %12s %8s %10s" % ("dx", "particles", "depth L1/h0", "order", "u L1/c0", "order", "bore [m]"))
    for i, r in enumerate(rows):
        od = np.log(rows[i - 1]["depthL1"]/r["depthL1"])/np.log(rows[i - 1]["dx"]/r["dx"]) if i else float("nan")
        ou = np.log(rows[i - 1]["velocityL1"]/r["velocityL1"])/np.log(rows[i - 1]["dx"]/r["dx"]) if i else float("nan")
        print("  %8.4f %9d %12.3e %8.2f %12.3e %8.2f %10.3e" % (r["dx"], r["particles"], r["depthL1"], od,
                                                             r["velocityL1"], ou, r["bore"]["error"]))
        out.append({"dx": r["dx"], "particles": r["particles"], "depthL1": r["depthL1"], "depthOrder": od,
                    "velocityL1": r["velocityL1"], "velocityOrder": ou, "boreError": r["bore"]["error"]})
    return out


def ratios(dirs):
    rows = sorted(table(dirs), key=lambda r: r.get("ratio", np.inf))
    print("Depth ratios (t = end time; L1 over the disturbed stretch):")
    print("  %6s %9s %10s %12s %12s %10s %7s %9s %6s" % (
        "h1/h0", "particles", "reached", "depth L1/h0", "u L1/c0", "bore [m]", "steps", "median dt", "CPU s"))
    for r in rows:
        if "error" in r:
            print("  %s: %s" % (r["case"], r["error"]))
            continue
        ts = r["timeStep"]
        print("  %6.3f %9d %10s %12.3e %12.3e %10.3e %7d %9.3f %6.1f" % (
            r["ratio"], r["particles"], "yes" if r["reachedEnd"] else "t=%g" % r["time"],
            r["depthL1"], r["velocityL1"], r["bore"]["error"], ts["steps"], ts.get("medianOverFirst", np.nan),
            ts.get("executionTime", np.nan)))
    return [{k: v for k, v in r.items() if k != "profile"} for r in rows]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", default=".")
    ap.add_argument("--assert", dest="check", action="store_true")
    ap.add_argument("--plots", action="store_true")
    ap.add_argument("--convergence", nargs="+")
    ap.add_argument("--ratios", nargs="+")
    a = ap.parse_args()

    if a.convergence:
        with open(os.path.join(a.case, "convergence.json"), "w") as f:
            json.dump(convergence(a.convergence, a.case), f, indent=1)
        return 0
    if a.ratios:
        with open(os.path.join(a.case, "ratios.json"), "w") as f:
            json.dump(ratios(a.ratios), f, indent=1)
        return 0

    r = measure(a.case)
    print("damBreakWet1D against Stoker (h1/h0 = %g, dx %g, %d particles, %s masses)"
          % (r["ratio"], r["dx"], r["particles"], "equal" if r["equalMass"] else "lattice"))
    print("  exact: h_m %.5f, u_m %.5f, bore speed %.5f" % (r["exact"]["hm"], r["exact"]["um"], r["exact"]["boreSpeed"]))
    print("  at t = %g s%s: depth L1 %.3e h0, velocity L1 %.3e c0" % (
        r["time"], "" if r["reachedEnd"] else " (NOT the end time %g)" % r["endTime"], r["depthL1"], r["velocityL1"]))
    print("  bore at %.4f m, exact %.4f m (error %.3e m)" % (r["bore"]["position"], r["bore"]["exact"], r["bore"]["error"]))
    ts = r["timeStep"]
    print("  %d steps, median step %.3f of the first CFL step, %.1f s" % (
        ts["steps"], ts.get("medianOverFirst", np.nan), ts.get("executionTime", np.nan)))
    print("  mass: max rel. change %.3e, particles %d..%d, spread of particle masses %.1e; within the channel: %s"
          % (r["mass"]["maxRelChange"], r["mass"]["particles"][0], r["mass"]["particles"][1],
             r["mass"]["spreadOfParticleMasses"], r["withinChannel"]))
    bars = BARS.get((round(r["ratio"], 6), r["dx"]))
    with open(os.path.join(a.case, "validation.json"), "w") as fh:
        json.dump({k: v for k, v in r.items() if k != "profile"}
                  | {"bars": bars, "minMedianStepOverFirst": MIN_MEDIAN_STEP}, fh, indent=1)
    if a.plots:
        plots(r, a.case)

    if a.check:
        checks = [
            ("ran to the end time %g s" % r["endTime"], r["reachedEnd"], r["time"]),
            ("mass exact (1e-14) and no particle lost", r["mass"]["maxRelChange"] < 1e-14
             and r["mass"]["particles"][0] == r["mass"]["particles"][1], r["mass"]["maxRelChange"]),
            ("every particle within the channel 0 <= x <= 12 m", r["withinChannel"], r["particles"]),
            ("median time step at least %g of the first CFL step" % MIN_MEDIAN_STEP,
             r["timeStep"].get("medianOverFirst", 0) >= MIN_MEDIAN_STEP, r["timeStep"].get("medianOverFirst", 0)),
        ]
        if r["equalMass"]:
            checks.append(("equal masses (spread below 1e-14)", r["mass"]["spreadOfParticleMasses"] < 1e-14,
                           r["mass"]["spreadOfParticleMasses"]))
        if bars:
            checks += [
                ("depth L1 below %.2e h0" % bars["depthL1"], r["depthL1"] < bars["depthL1"], r["depthL1"]),
                ("velocity L1 below %.2e c0" % bars["velocityL1"], r["velocityL1"] < bars["velocityL1"],
                 r["velocityL1"]),
                ("bore within %.2e m of Stoker's" % bars["bore"], abs(r["bore"]["error"]) < bars["bore"],
                 r["bore"]["error"]),
            ]
        return vhsphcase.report_checks("damBreakWet1D h1/h0 %g dx %g" % (r["ratio"], r["dx"]), checks)
    return 0


if __name__ == "__main__":
    sys.exit(main())
