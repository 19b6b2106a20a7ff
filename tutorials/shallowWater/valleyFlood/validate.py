#!/usr/bin/python3
"""valleyFlood: the flood's uniform flow and its mass against exact answers,
from the written time directories and the solver's log.

Down a prismatic valley (slope S along x, cross-section b = C y^2) the
shallow-water equations with Manning's friction have an exact uniform flow:
each column at Manning's velocity u = d^(2/3) S^(1/2)/n, the free surface
level across (no pressure gradient across, no stress between columns), so
d(y) = max(d0 - C y^2, 0) with d0 set by the discharge,
    Q = S^(1/2)/n int d^(5/3) dy = S^(1/2)/n d0^(13/6) C^(-1/2) B,
    B = int_{-1}^{1} (1 - t^2)^(5/3) dt,
and Q = d_b u_b L, the hydrograph's last depth and velocity over the
inflow's width.  Over 3 < x < 9 m at the last write (and 5 s before it, to
show the flow is steady):
- L1 |d - d(y)|/d0 over the particles;
- the mean depth of the core |y| < 0.5 m against the exact mean there;
- L1 |u_x - u(y)|/u(0) over the core;
- the outflow's discharge over the last 5 s against Q;
- the account of the mass: the fluid's mass summed from the cloud at every
  write against start + in - out from the solver's totals (printed to 10
  digits: the bar is 1e-9).

Writes validation.json (the figures, the bars, passed); exits non-zero
when a bar is missed; --plots writes valleyFlood.png.

    validate.py [--plots] [CASE]
"""
import argparse
import glob
import json
import os
import re
import sys
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get("VHSPH_PROJECT_DIR", ""), "tutorials", "shallowWater", "scripts"))
sys.path.insert(0, os.path.join(here, "..", "scripts"))
import vhsphcase  # noqa: E402

S, C, N = 0.02, 0.05, 0.03      # makeInputs.py's slope and cross-section, sphProperties' n
WIDTH = 1.2                     # the inflow segment, (0 -0.6) to (0 0.6)
RHOW = 1000.0
X0, X1, CORE = 3.0, 9.0, 0.5


def exact_centre_depth(Q):
    t = np.linspace(-1.0, 1.0, 400001)
    B = np.trapz((1.0 - t*t)**(5.0/3.0), t)
    return (Q*N*np.sqrt(C)/(np.sqrt(S)*B))**(6.0/13.0)


def manning(d):
    return d**(2.0/3.0)*np.sqrt(S)/N


def log_totals(case):
    """(time, fluid start, in, out) at each write, from the solver's log"""
    logs = sorted(glob.glob(os.path.join(case, "log.vhSPHFoam*")), key=os.path.getmtime)
    rows = []
    t = None
    for line in open(logs[-1]):
        m = re.match(r"Totals at time (\S+)", line)
        if m:
            t = m.group(1)
        m = re.search(r"open boundaries\s+mass in (\S+), out (\S+) \(", line)
        if m and t is not None:
            inflow, outflow = float(m.group(1).rstrip(",")), float(m.group(2))
        m = re.search(r"fluid mass\s+\S+ = start (\S+) \+ in", line)
        if m and t is not None:
            rows.append((t, float(m.group(1)), inflow, outflow))
            t = None
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case", nargs="?", default=here)
    ap.add_argument("--plots", action="store_true")
    a = ap.parse_args()
    case = os.path.abspath(a.case)
    c = vhsphcase.Case(case)
    times = c.times()
    hyd = np.loadtxt(os.path.join(case, "constant", "hydrograph.csv"), delimiter=",", skiprows=1)
    Q = hyd[-1, 1]*hyd[-1, 2]*WIDTH
    d0 = exact_centre_depth(Q)
    u0 = manning(d0)
    print("valleyFlood: Q %.5g m^3/s, exact uniform flow: centre depth %.6f m, velocity %.5f m/s,"
          " wetted width %.4f m, Froude number %.3f" % (Q, d0, u0, 2*np.sqrt(d0/C), u0/np.sqrt(9.81*d0)))

    def fluid(t):
        q = c.cloud(t, ["depth", "U", "bufferOf", "mass"])
        n = len(q["positions"])
        f = np.asarray(q["bufferOf"]) < 0 if "bufferOf" in q else np.ones(n, bool)
        return {k: np.asarray(v)[f] for k, v in q.items() if len(v) == n}

    fig = {}
    info = {}
    last = times[-1]
    before = min(times, key=lambda t: abs(float(t) - (float(last) - 5.0)))
    sections = {}
    for when in (before, last):
        q = fluid(when)
        x, y = q["positions"][:, 0], q["positions"][:, 1]
        s = (x > X0) & (x < X1)
        de = np.maximum(d0 - C*y[s]**2, 0.0)
        core = np.abs(y[s]) < CORE
        tag = "t = %s s" % when
        fig["uniform flow %s: L1 |d - d(y)|/d0, %g < x < %g m" % (tag, X0, X1)] = \
            (np.abs(q["depth"][s] - de).mean()/d0, 5e-3)
        fig["uniform flow %s: core (|y| < %g m) mean depth, relative error" % (tag, CORE)] = \
            (abs(q["depth"][s][core].mean()/de[core].mean() - 1.0), 3e-3)
        fig["uniform flow %s: core L1 |u_x - u(y)|/u(0)" % tag] = \
            (np.abs(q["U"][s, 0][core] - manning(de[core])).mean()/u0, 2e-2)
        info["wetted width at %s (particles' extent; exact %.4f m)" % (tag, 2*np.sqrt(d0/C))] = \
            float(y[s].max() - y[s].min())
        sections[when] = (y[s], q["depth"][s])

    # the discharge out over the last 5 s, and the account of the mass
    rows = log_totals(case)
    byTime = {r[0]: r for r in rows}
    r1, r0 = byTime[last], byTime[before]
    qOut = (r1[3] - r0[3])/(float(last) - float(before))/RHOW
    fig["outflow discharge over %s-%s s against Q" % (before, last)] = (abs(qOut/Q - 1.0), 3e-2)
    worst = 0.0
    for t in times:
        if t not in byTime:
            continue
        _, start, inflow, outflow = byTime[t]
        mass = fluid(t)["mass"].sum()
        worst = max(worst, abs(mass - (start + inflow - outflow))/(start + inflow))
    # (the log gives start, in and out to 10 digits: 1e-9 is its precision)
    fig["account (fluid - start - in + out)/(start + in), every write"] = (worst, 1e-9)

    print("valleyFlood (%s, last write %s s):" % (case, last))
    ok = vhsphcase.report_bars(fig, 72)
    for name, v in info.items():
        print("    %-72s %.4f" % (name, v))
    with open(os.path.join(case, "validation.json"), "w") as f:
        json.dump({**vhsphcase.bars_json(fig), "information": info, "passed": ok}, f, indent=2)
    if a.plots:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fg, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4))
        y, d = sections[last]
        ax.plot(y, d, ".", ms=1.5, label="SPH, %g < x < %g m, t = %s s" % (X0, X1, last))
        yy = np.linspace(-1.2, 1.2, 481)
        ax.plot(yy, np.maximum(d0 - C*yy**2, 0), "k-", lw=1, label="exact uniform flow")
        ax.set_xlabel("y [m]")
        ax.set_ylabel("depth [m]")
        ax.set_title("the valley's cross-section")
        ax.legend(fontsize=8)
        tp, vals = vhsphcase.read_probes(case, "gauges", "depth")
        for k, lbl in enumerate(("x = 5 m", "x = 9 m")):
            bx.plot(tp, np.asarray(vals)[:, k], lw=1, label="SPH, " + lbl)
        bx.axhline(d0, color="k", lw=0.8, ls="--", label="exact uniform flow")
        bx.set_xlabel("t [s]")
        bx.set_ylabel("depth on the axis [m]")
        bx.set_title("the flood's arrival")
        bx.legend(fontsize=8)
        fg.tight_layout()
        fg.savefig(os.path.join(case, "valleyFlood.png"), dpi=100)
    return 0 if ok else 1


sys.exit(main())
