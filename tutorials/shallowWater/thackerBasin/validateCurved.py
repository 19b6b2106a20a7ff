#!/usr/bin/python3
"""thackerBasin: Thacker's curved lens (curved1D/, curved2D/), breathing in
the parabolic basin (frictionless), against thacker.py (C1-C6).

  validateCurved.py --case DIR [--plots] [--bars tutorial|coarse]

The lens starts at rest, narrowest, relaxed to the discrete equilibrium over
the set-up bed (C6); over the basin's bed the discrete equations then have
the exact solution x_I(t) = c + l(t) (x_I(0) - c), c the basin's centre,
l(t) of (C3) (thacker.py).  At every written time (a twentieth of the
period, three periods):
  - self-similarity: max |x_I - c - l (x_I(0) - c)|, in m
  - spurious velocity: max |u_I - (x_I - c) l'/l| over the largest exact
    speed at the shoreline, RC max |l'|
  - depth L1 against the continuum's (C1): int |d - h| / int h over the
    particles (V_I = m_I/rho_I)
  - shoreline: the outermost particles against RC l(t) (C4), in m (in 2-D
    the largest |r_max - RC l| over 72 sectors about c); the outermost
    particle sits inside the exact shoreline, by about a spacing in 2-D where
    curved2D leaves the sites thinner than minDepth dry
  - breathing: the outermost particle's largest over smallest distance
    from c in the last period against l's, max l/min l (amplitude gained or
    lost, relative)
and, from the solver's log (Totals at each write), the energy drift
max |E - E0| over the largest kinetic energy.  Results in validation.json;
PASS/FAIL lines against bars of about 1.5 times the measured figures
(README, thackerBasin), or with --bars coarse those of the fast test's
coarser 2-D lens (dx 0.04); exit 1 when a check fails.
"""
import argparse
import json
import os
import re
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get("VHSPH_PROJECT_DIR", ""), "tutorials", "shallowWater", "scripts"))
sys.path.insert(0, os.path.join(here, "..", "scripts"))
sys.path.insert(0, here)
import thacker as T  # noqa: E402
import vhsphcase  # noqa: E402
from validate import dimensions, energies  # noqa: E402

# measured 2026-12-25, three periods: 1-D (dx 0.01, 172 particles) 8.3e-7
# m, 9.3e-6, 1.33e-4, 1.14e-2 m, 3.5e-7, 1.52e-5 (maxCo 0.3); 2-D (dx 0.02,
# 5542 particles) 9.8e-6 m, 2.36e-5, 1.41e-2, 6.04e-2 m, 5.1e-7, 1.26e-5
# (maxCo 0.15)
BARS = {
    1: {"selfSimilarity": 1.3e-6, "spuriousVelocity": 1.4e-5, "L1": 2e-4, "shoreline": 1.7e-2,
        "breathing": 6e-7, "energyDrift": 2.3e-5},
    2: {"selfSimilarity": 1.5e-5, "spuriousVelocity": 3.5e-5, "L1": 2.1e-2, "shoreline": 9e-2,
        "breathing": 1e-6, "energyDrift": 1.9e-5},
}
# the fast test's (tests/27-wetDry): 2-D at dx 0.04 (minDepth 0.032, 1386
# particles), one period: 3.0e-6 m, 3.55e-5, 3.11e-2, 0.120 m, 2.1e-6, 4.1e-5
COARSE = {2: {"selfSimilarity": 5e-6, "spuriousVelocity": 5.5e-5, "L1": 4.7e-2, "shoreline": 0.18,
              "breathing": 4e-6, "energyDrift": 6.1e-5}}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", required=True)
    ap.add_argument("--plots", action="store_true")
    ap.add_argument("--bars", choices=["tutorial", "coarse"], default="tutorial")
    a = ap.parse_args()
    c = vhsphcase.Case(a.case)
    dim = dimensions(a.case)
    bars = (COARSE if a.bars == "coarse" else BARS)[dim]
    times = c.times()
    lens = T.Curved(dim, float(times[-1]) + 1)
    tt = np.linspace(0, lens.period, 2001)
    uMax = T.RC*np.abs(lens.sol.sol(tt)[1]).max()
    F = ["U", "depth", "mass", "rho", "origId"]
    start = c.cloud(times[0], F)
    order = np.argsort(start["origId"])
    x0 = start["positions"][order, :dim] - 0.5*T.L
    r = {"times": [], "selfSimilarity": [], "spuriousVelocity": [], "L1": [], "shoreline": [],
         "outermost": []}
    for tn in times:
        t = float(tn)
        d = c.cloud(tn, F)
        o = np.argsort(d["origId"])
        if len(o) != len(order) or (d["origId"][o] != start["origId"][order]).any():
            print("FAIL thackerBasin: the particles at t = %s are not those of the start" % tn)
            return 1
        x = d["positions"][o, :dim] - 0.5*T.L
        u = d["U"][o, :dim]
        V = (d["mass"]/d["rho"])[o]
        ell, rate = lens.ell(t), lens.rate(t)
        rad = np.sqrt((x**2).sum(axis=1))
        h = lens.depth(rad, t)
        if dim == 1:
            shore = max(abs(x.min() + lens.shoreline(t)), abs(x.max() - lens.shoreline(t)))
            outer = max(-x.min(), x.max())
        else:
            shore = T.sector_shoreline_error(x[:, 0], x[:, 1], lens.shoreline(t))
            outer = rad.max()
        r["times"].append(t)
        r["selfSimilarity"].append(float(np.sqrt(((x - ell*x0)**2).sum(axis=1)).max()))
        r["spuriousVelocity"].append(float(np.sqrt(((u - x*rate)**2).sum(axis=1)).max()/uMax))
        r["L1"].append(float((V*np.abs(d["depth"][o] - h)).sum()/(V*h).sum()))
        r["shoreline"].append(float(shore))
        r["outermost"].append(float(outer))
    tw = np.array(r["times"])
    last = tw >= tw[-1] - lens.period*(1 - 1e-6)
    om = np.array(r["outermost"])[last]
    lw = lens.ell(tw[last])
    r["breathing"] = float(abs((om.max()/om.min())/(lw.max()/lw.min()) - 1))
    te, e, k = energies(a.case)
    r["energyTimes"] = te.tolist()
    r["energyDrift"] = float(np.abs(e - e[0]).max()/k.max())
    r["periods"] = float(tw[-1]/lens.period)
    r["ellMax"] = float(lens.ell(tt).max())
    print("thackerBasin curved, %d-D (%d particles, %.2f periods of %.4f s, l from 1 to %.4f):"
          " self-similarity max %.2e m, spurious velocity max %.2e of RC max|l'| = %.3f m/s,"
          " depth L1 max %.3e, shoreline error max %.4f m, breathing change %.2e, energy drift %.2e"
          " of the largest kinetic energy"
          % (dim, len(order), r["periods"], lens.period, r["ellMax"], max(r["selfSimilarity"]),
             max(r["spuriousVelocity"]), uMax, max(r["L1"]), max(r["shoreline"]), r["breathing"],
             r["energyDrift"]))
    checks = []
    for key, bar in bars.items():
        v = r[key] if not isinstance(r[key], list) else max(r[key])
        checks.append(("curved %d-D: max %s below %.2g" % (dim, key, bar), v < bar, v))
    with open(os.path.join(a.case, "validation.json"), "w") as f:
        json.dump(r, f, indent=1)
    if a.plots:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(11, 4))
        rs = np.linspace(-1.4, 1.4, 801)
        for tn in times[:11:2]:
            t = float(tn)
            d = c.cloud(tn, ["depth"])
            x = d["positions"][:, 0] - 0.5*T.L
            if dim == 2:
                row = T.centre_row(d["positions"])
                x = x[row]
                d = {"depth": d["depth"][row]}
            l, = ax[0].plot(x, T.bed(x + 0.5*T.L) + d["depth"], ".", ms=2, label="t = %.3f s" % t)
            wet = lens.depth(np.abs(rs), t) > 0
            ax[0].plot(rs[wet], T.bed(rs[wet] + 0.5*T.L) + lens.depth(np.abs(rs[wet]), t), "-",
                       color=l.get_color(), lw=0.8)
        ax[0].plot(rs, T.bed(rs + 0.5*T.L), "k-", lw=1)
        ax[0].set_xlabel("x - L/2 [m]")
        ax[0].set_ylabel("eta [m] (dots SPH, lines exact)" + ("" if dim == 1 else ", y = L/2"))
        ax[0].legend(fontsize=7)
        ax[1].plot(tw, r["outermost"], ".", label="SPH outermost particle")
        ts = np.linspace(0, tw[-1], 600)
        ax[1].plot(ts, lens.shoreline(ts), "-", lw=0.8, label="exact shoreline RC l(t)")
        ax[1].set_xlabel("t [s]")
        ax[1].set_ylabel("distance from the centre [m]")
        ax[1].legend(fontsize=8, loc="upper left")
        fig.tight_layout()
        fig.savefig(os.path.join(a.case, "thackerCurved.png"), dpi=100)
    return vhsphcase.report_checks("thackerBasin", checks)


if __name__ == "__main__":
    sys.exit(main())
