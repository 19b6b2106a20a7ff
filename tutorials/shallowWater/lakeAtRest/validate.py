#!/usr/bin/python3
"""lakeAtRest: water at rest over a bed must stay at rest (well-balanced).

  validate.py [--dir DIR] [--assert] [--plots] [CASE ...]

The cases (sub-folders of DIR, default this one; those present are
measured): bump (1-D, b = max(0, 0.2 - 0.05 (x - 10)^2) on [0, 25]), step
(1-D, b = 0.2 beyond x = 12.5) and hill (2-D, a submerged Gaussian hill,
periodic), each with eta0 = 0.5 m and walls (mirrors) at the ends of the 1-D
lakes; CASE/lattice/, when there, is the same case started from the
lattice, without the relaxation of sphSetParticles.  At every written time
after the start, from the particles:

    speed = max |u_I| / sqrt(g d_max)
    eta   = max |eta_I - eta0| / d_max,   eta_I = b(x_I) + depth_I

(d_max the largest depth, 0.5 m), and for the step the same away from it
(|x - 12.5| > 0.2 m, 3 h).  The largest over the run go to validation.json;
--assert checks them against bars of about 1.5 times the measured figures
(README, Validation).
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("VHSPH_PROJECT_DIR", ""), "tutorials", "shallowWater", "scripts"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import vhsphcase  # noqa: E402

G, ETA0 = 9.81, 0.5

# bars on the relaxed cases (the tutorial's resolution, 10 s)
BARS = {
    "bump": {"speed": 3.5e-4, "eta": 1.6e-3},
    "step": {"speed": 5e-4, "eta": 0.27, "etaAway": 1.4e-2},
    "hill": {"speed": 1.2e-4, "eta": 1.6e-3},
}


def measure(path, kind):
    c = vhsphcase.Case(path)
    out = {"times": [], "speed": [], "eta": []}
    if kind == "step":
        out["etaAway"] = []
    for tn in c.times()[1:]:
        d = c.cloud(tn, ["U", "eta", "depth"])
        dmax = d["depth"].max()
        e = np.abs(d["eta"] - ETA0)/dmax
        out["times"].append(float(tn))
        out["speed"].append(float(np.sqrt((d["U"]**2).sum(axis=1)).max()/np.sqrt(G*dmax)))
        out["eta"].append(float(e.max()))
        if kind == "step":
            away = np.abs(d["positions"][:, 0] - 12.5) > 0.2
            out["etaAway"].append(float(e[away].max()))
    out["n"] = int(len(d["U"])) if out["times"] else 0
    for k in list(out):
        if isinstance(out[k], list) and k != "times" and out[k]:
            out["max_" + k] = max(out[k])
    return out


def plot(res, base):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for name, r in sorted(res.items()):
        if not r["times"]:
            continue
        ax[0].semilogy(r["times"], r["speed"], label=name)
        ax[1].semilogy(r["times"], r["eta"], label=name)
    ax[0].set_ylabel("max |u| / sqrt(g d_max)")
    ax[1].set_ylabel("max |eta - eta0| / d_max")
    for a in ax:
        a.set_xlabel("t [s]")
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle("lakeAtRest: water at rest over a bed")
    fig.tight_layout()
    fig.savefig(os.path.join(base, "lakeAtRest.png"), dpi=100)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", default=os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--assert", dest="check", action="store_true")
    ap.add_argument("--plots", action="store_true")
    ap.add_argument("cases", nargs="*", default=["bump", "step", "hill"])
    a = ap.parse_args()

    res, checks = {}, []
    for kind in a.cases:
        for sub, name in (("", kind), ("lattice", kind + "/lattice")):
            path = os.path.join(a.dir, kind, sub)
            if not os.path.isdir(os.path.join(path, "constant")):
                continue
            r = measure(path, kind)
            if not r["times"]:
                print("FAIL lakeAtRest: %s has no written time" % name)
                checks.append(("%s ran" % name, False, 0))
                continue
            res[name] = r
            line = "%-13s %6d particles to t = %g s: max speed/sqrt(g d) %.3e, max |eta - eta0|/d %.3e" \
                % (name, r["n"], r["times"][-1], r["max_speed"], r["max_eta"])
            if kind == "step":
                line += " (%.3e away from the step)" % r["max_etaAway"]
            print(line)
            if sub == "":
                for k, bar in BARS[kind].items():
                    checks.append(("%s: max %s below %.2g" % (name, k, bar), r["max_" + k] < bar, r["max_" + k]))
    with open(os.path.join(a.dir, "validation.json"), "w") as f:
        json.dump(res, f, indent=1)
    if a.plots and res:
        plot(res, a.dir)
    status = vhsphcase.report_checks("lakeAtRest", checks)
    return status


if __name__ == "__main__":
    sys.exit(main())
