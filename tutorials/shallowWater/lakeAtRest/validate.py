#!/usr/bin/python3
"""lakeAtRest: water at rest over a bed must stay at rest (well-balanced).

  validate.py [--dir DIR] [--assert] [--plots] [CASE ...]

The cases (sub-folders of DIR, default this one; those present are
measured): bump (1-D, b = max(0, 0.2 - 0.05 (x - 10)^2) on [0, 25]), step
(1-D, b = 0.2 beyond x = 12.5), stepSmoothed (the step, the bed smoothed
by a Gaussian of sigma 0.2 m: bed.smoothing), hill (2-D, a submerged Gaussian hill,
periodic) and step2D (2-D, periodic, a band 0.2 m high whose two steps run at
45 degrees to the lattice, each smoothed by a Gaussian of sigma 0.1 m = dx),
each with eta0 = 0.5 m and walls (mirrors) at the ends of the 1-D
lakes; CASE/lattice/, when there, is the same case started from the
lattice, without the relaxation of sphSetParticles, and CASE/kernel/ the
same relaxed, the bed seen through each particle's kernel (bed.sampling
kernel) and the masses corrected until that rest is flat (relaxation
correctMasses).  At every written time
after the start, from the particles:

    speed = max |u_I| / sqrt(g d_max)
    eta   = max |eta_I - eta0| / d_max,   eta_I = b_I + depth_I
    (b_I the bed as the particle sees it: b(x_I), or for CASE/kernel the bed
    averaged over its kernel; the eta the solver writes)

(d_max the largest depth, 0.5 m), and for the step the same away from it
(|x - 12.5| > 0.2 m, 3 h).  okushiri: the still lake of the Okushiri
tutorial (2-D, its bed, eta0 = 0.13535 m, d_max 0.134 m), the same figures
also over the water deeper than SHORE = 3 cm ("interior": the deep water
and its bed step at x = 1.98 m) and over the shallower ("shore"), and the interior's speed over the first
EARLY = 5 s.  The
largest over the run go to validation.json; --assert checks them against
bars of about 1.5 times the measured figures (README, Validation).
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("VHSPH_PROJECT_DIR", ""), "tutorials", "shallowWater", "scripts"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import vhsphcase  # noqa: E402

G = 9.81
ETA0 = {"bump": 0.5, "step": 0.5, "stepSmoothed": 0.5, "hill": 0.5, "step2D": 0.5, "okushiri": 0.13535}
SHORE = 0.03
EARLY = 5.0

# bars on the relaxed cases (the tutorial's resolution, 10 s)
BARS = {
    "bump": {"speed": 3.5e-4, "eta": 1.6e-3},
    "step": {"speed": 5e-4, "eta": 0.27, "etaAway": 1.4e-2},
    # the step smoothed over sigma = 0.2 m (bed.smoothing): eta 1.59e-3, speed
    # 8.8e-5 over 10 s; at dx 0.025 4.3e-4 and 0.0125 1.1e-4 (order 2)
    "stepSmoothed": {"speed": 2e-4, "eta": 2.4e-3},
    "hill": {"speed": 1.2e-4, "eta": 1.6e-3},
    # measured 2026-12-25: 5.4e-4, 7.6e-3 (the point bed's O(h^2) error at
    # steps smoothed over only dx; 9.3e-3, 1.3e-2 from the lattice).  Its rest
    # is unstable: the speed grows from 4.8e-5 at 9 s to 5.3e-3 at 11 s and
    # stays at 4-8e-3 to 20 s, so the speed's bar is that level's
    "step2D": {"speed": 1.2e-2, "eta": 1.1e-2},
    # measured 2026-12-25 at dx 0.04 (relaxed to rest in 235 s, the C1 floor
    # minH 0.04): 4.2e-4, 2.5e-2 (the bed step at x = 1.98), deep 7.4e-6 and
    # 2.5e-2 (the step), the deep water over 5 s 7.3e-6; the speeds' bars
    # issue 14's 1e-3 (relaxed 100 s, as until 2026-12-25: 2.7e-2, 2.7e-2,
    # 2.3e-4, 2.5e-2, 1.8e-4; without the floor 3.2e-2, 9.9e-2, 3.2e-3,
    # 2.4e-2, 4.4e-4)
    "okushiri": {"speed": 1e-3, "eta": 4e-2, "speedInterior": 1e-3,
                 "etaInterior": 3.5e-2, "speedInteriorEarly": 1e-3},
}


# the same relaxed, the bed seen through the kernel (CASE/kernel: bed.sampling
# kernel) and the masses corrected until the rest is flat (relaxation
# correctMasses, time 60), the tutorial's resolution, 10 s
KERNEL_BARS = {
    # measured 2026-12-25 (the tables; the hill by the rule, samplingTables
    # no): bump 8.7e-5 / 1.54e-4; step 2.2e-4 / 3.9e-4 (3.9e-4 away);
    # stepSmoothed 3.9e-5 / 7.9e-5; hill 3.8e-5 / 2.8e-5; step2D 2.6e-4 /
    # 3.2e-4
    "bump": {"speed": 1.5e-4, "eta": 3e-4},
    "step": {"speed": 4e-4, "eta": 7e-4, "etaAway": 7e-4},
    "stepSmoothed": {"speed": 6e-5, "eta": 1.2e-4},
    "hill": {"speed": 6e-5, "eta": 4.2e-5},
    "step2D": {"speed": 4e-4, "eta": 5e-4},
    # okushiri/kernel (the masses corrected in water at least 3 cm deep,
    # massMinDepth 0.03, every 2 s of the first 400 s; minDepth 5 mm; at
    # rest in 523 s), measured 2026-12-25: 2.0e-4 / 2.2e-2 (the shores,
    # their masses kept), deeper than 3 cm 5.1e-6 / 1.5e-3 (a particle
    # 3.00 cm deep, not corrected; 7.9e-4 the largest of the corrected),
    # over the first 5 s 4.3e-6
    "okushiri": {"speed": 1e-3, "eta": 3e-2, "speedInterior": 1e-4,
                 "etaInterior": 2e-3, "speedInteriorEarly": 1e-4},
}


def measure(path, kind):
    c = vhsphcase.Case(path)
    out = {"times": [], "speed": [], "eta": []}
    if kind == "step":
        out["etaAway"] = []
    parts = ("Interior", "Shore") if kind == "okushiri" else ()
    for p in parts:
        out["speed" + p], out["eta" + p] = [], []
    for tn in c.times()[1:]:
        d = c.cloud(tn, ["U", "eta", "depth"])
        dmax = d["depth"].max()
        e = np.abs(d["eta"] - ETA0[kind])/dmax
        u = np.sqrt((d["U"]**2).sum(axis=1))/np.sqrt(G*dmax)
        out["times"].append(float(tn))
        out["speed"].append(float(u.max()))
        out["eta"].append(float(e.max()))
        if kind == "step":
            away = np.abs(d["positions"][:, 0] - 12.5) > 0.2
            out["etaAway"].append(float(e[away].max()))
        for p in parts:
            sel = (d["depth"] > SHORE) == (p == "Interior")
            out["speed" + p].append(float(u[sel].max()))
            out["eta" + p].append(float(e[sel].max()))
    out["n"] = int(len(d["U"])) if out["times"] else 0
    for k in list(out):
        if isinstance(out[k], list) and k != "times" and out[k]:
            out["max_" + k] = max(out[k])
    if parts:
        # the deep water over the first EARLY seconds
        early = [u for t, u in zip(out["times"], out["speedInterior"]) if t <= EARLY + 1e-9]
        out["max_speedInteriorEarly"] = max(early) if early else float("nan")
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
        if "speedInterior" in r:
            ax[0].semilogy(r["times"], r["speedInterior"], "--", label=name + " (depth > %g m)" % SHORE)
            ax[1].semilogy(r["times"], r["etaInterior"], "--", label=name + " (depth > %g m)" % SHORE)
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
    ap.add_argument("cases", nargs="*", default=["bump", "step", "stepSmoothed", "hill", "step2D", "okushiri"])
    a = ap.parse_args()

    res, checks = {}, []
    for kind in a.cases:
        for sub, name in (("", kind), ("lattice", kind + "/lattice"), ("kernel", kind + "/kernel")):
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
            if kind == "okushiri":
                line += "; depth > %g m: %.3e, %.3e; shallower: %.3e, %.3e" % (
                    SHORE, r["max_speedInterior"], r["max_etaInterior"],
                    r["max_speedShore"], r["max_etaShore"])
            print(line)
            if sub != "lattice":
                for k, bar in (BARS if sub == "" else KERNEL_BARS).get(kind, {}).items():
                    checks.append(("%s: max %s below %.2g" % (name, k, bar), r["max_" + k] < bar, r["max_" + k]))
    with open(os.path.join(a.dir, "validation.json"), "w") as f:
        json.dump(res, f, indent=1)
    if a.plots and res:
        plot(res, a.dir)
    status = vhsphcase.report_checks("lakeAtRest", checks)
    return status


if __name__ == "__main__":
    sys.exit(main())
