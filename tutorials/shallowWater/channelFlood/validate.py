#!/usr/bin/python3
"""channelFlood: a flood down a steep channel against exact and reference
answers, from the written time directories.

- Manning's uniform flow before the flood (t = 12 s) and after it (the last
  write): depth and velocity over 2 < x < 18 m against the normal depth of
  each discharge, d and u = d^(2/3) S^(1/2)/n (exact: slope and friction
  balance, the pressure gradient vanishes);
- the flood's passage (t = 16, 18, 20 s): depth and velocity over
  1 < x < 19 m against a finite-volume solution of the same equations
  (scripts/channelShallowWater.py: HLL, MUSCL, SSP-RK2, --cells, 2000 by
  default, within 1e-4 of 4000 cells), L1 over the particles relative to
  the flood's depth and velocity;
- the account of the mass (fluid = start + in - out) at every write.

Writes validation.json (the figures, the bars, passed); exits non-zero
when a bar is missed; --plots writes channelFlood.png.

    validate.py [--cells N] [--plots] [CASE]
"""
import argparse
import json
import os
import subprocess
import sys
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get("VHSPH_PROJECT_DIR", ""), "tutorials", "shallowWater", "scripts"))
sys.path.insert(0, os.path.join(here, "..", "scripts"))
import vhsphcase  # noqa: E402
import channelShallowWater as csw  # noqa: E402

S, N = 0.015, 0.02          # makeInputs.py's slope and Manning n
PASSAGE = [16.0, 18.0, 20.0]


def normal_velocity(d):
    return d**(2.0/3.0)*np.sqrt(S)/N


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case", nargs="?", default=here)
    ap.add_argument("--cells", type=int, default=2000)
    ap.add_argument("--plots", action="store_true")
    a = ap.parse_args()
    case = os.path.abspath(a.case)
    c = vhsphcase.Case(case)
    times = c.times()
    hyd = np.loadtxt(os.path.join(case, "constant", "hydrograph.csv"), delimiter=",", skiprows=1)
    depth_b = lambda t: float(np.interp(t, hyd[:, 0], hyd[:, 1]))
    vel_b = lambda t: float(np.interp(t, hyd[:, 0], hyd[:, 2]))

    def fluid(t, x0, x1):
        q = c.cloud(t, ["depth", "U", "bufferOf"])
        x = q["positions"][:, 0]
        f = (q["bufferOf"] < 0) & (x > x0) & (x < x1)
        return x[f], q["depth"][f], q["U"][f, 0]

    fig = {}
    # uniform flow before and after
    last = times[-1]
    for name, t in (("before (t = 12 s)", "12"), ("after (t = %s s)" % last, last)):
        d0 = depth_b(float(t))
        x, d, u = fluid(t, 2, 18)
        fig["uniform flow %s: max |d - d_n|/d_n" % name] = (np.abs(d - d0).max()/d0, 1e-3)
        fig["uniform flow %s: max |u - u_n|/u_n" % name] = \
            (np.abs(u - normal_velocity(d0)).max()/normal_velocity(d0), 1e-3)
    # the passage against the finite volumes
    dF, uF = depth_b(hyd[-1, 0]), vel_b(hyd[-1, 0])
    xr, Dr, ur = csw.solve(20.0, a.cells, S, N, depth_b(0), vel_b(0), depth_b, vel_b, PASSAGE)
    worstD = worstU = 0.0
    profiles = []
    for k, t in enumerate(PASSAGE):
        x, d, u = fluid("%g" % t, 1, 19)
        eD = np.abs(d - np.interp(x, xr, Dr[k])).mean()/dF
        eU = np.abs(u - np.interp(x, xr, ur[k])).mean()/uF
        worstD, worstU = max(worstD, eD), max(worstU, eU)
        profiles.append((t, x, d))
        print("    t = %4.1f s: L1 depth %.3e, L1 velocity %.3e against the finite volumes" % (t, eD, eU))
    fig["flood passage (t = 16, 18, 20 s): L1 |d - d_FV|/d_flood"] = (worstD, 2e-3)
    fig["flood passage: L1 |u - u_FV|/u_flood"] = (worstU, 1.5e-3)
    # the account of the mass, as tests/scripts/openChannel.py makes it for
    # channelFlow (its sixth figure; the others are its own)
    top = os.environ.get("VHSPH_PROJECT_DIR", os.path.join(here, "..", "..", ".."))
    out = subprocess.run([sys.executable, os.path.join(top, "tests", "scripts", "openChannel.py"),
                          case, str(dF), str(uF), "1", "19", "12"],
                         check=True, capture_output=True, text=True).stdout.split()
    account = float(out[5])
    fig["account (fluid - start - in + out)/(start + in)"] = (account, 1e-13)

    print("channelFlood (%s, last write %s s):" % (case, last))
    ok = vhsphcase.report_bars(fig, 66)
    with open(os.path.join(case, "validation.json"), "w") as f:
        json.dump({**vhsphcase.bars_json(fig), "passed": ok}, f, indent=2)
    if a.plots:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fg, ax = plt.subplots(figsize=(9, 4))
        for k, (t, x, d) in enumerate(profiles):
            ax.plot(x, d, ".", ms=2, label="SPH, t = %g s" % t)
            ax.plot(xr, Dr[k], "k-", lw=0.8)
        ax.plot([], [], "k-", lw=0.8, label="finite volumes (%d cells)" % a.cells)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("depth [m]")
        ax.set_title("channelFlood: the flood's front down the channel (S 0.015, n 0.02)")
        ax.legend(fontsize=8)
        fg.tight_layout()
        fg.savefig(os.path.join(case, "channelFlood.png"), dpi=100)
    return 0 if ok else 1


sys.exit(main())
