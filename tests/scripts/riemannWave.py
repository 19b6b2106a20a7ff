#!/usr/bin/python3
"""Figures of a 1-D channel with a depth-prescribed (riemann) open boundary
(tests/19-openBoundaries), from the written time directories.

    riemannWave.py CASE D0 XP T0 T1 T2

Over every written time: the largest |u|/sqrt(g D0) of the fluid and the
mass account, max |fluid - (start + in - out)|/(start + in) (the fluid mass
summed from the particles' mass and bufferOf, the counters from
uniform/vhSPHState).  At the probe XP, the depth d(t) linearly interpolated
between the fluid particles: the largest d - D0 over T0 <= t < T1 and its
time (refined by a parabola through the largest sample and its
neighbours), and the largest |d - D0| over T1 <= t <= T2 and its time.  Prints one line:
    umax_over_c account amp1 t1 amp2 t2
"""
import os
import re
import sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "tutorials", "shallowWater", "scripts"))
import vhsphcase  # noqa: E402

G = 9.81


def state(case, t):
    with open(os.path.join(case, t, "uniform", "vhSPHState")) as f:
        text = f.read()
    ob = text[text.index("openBoundaries"):]
    return {k: float(re.search(r"\b%s\s+([-+0-9.eE]+);" % k, ob).group(1))
            for k in ["massIn", "massOut", "fluidMassStart"]}


def peak(ts, ds, t0, t1):
    sel = np.where((ts >= t0 - 1e-9) & (ts < t1 + 1e-9))[0]
    k = sel[np.argmax(ds[sel])]
    if 0 < k < len(ts) - 1:
        y0, y1, y2 = ds[k - 1], ds[k], ds[k + 1]
        den = y0 - 2 * y1 + y2
        s = 0.5 * (y0 - y2) / den if den != 0 else 0.0
        h = ts[k + 1] - ts[k]
        return y1 - 0.25 * (y0 - y2) * s, ts[k] + s * h
    return ds[k], ts[k]


def main():
    case = sys.argv[1]
    d0, xp, t0, t1, t2 = map(float, sys.argv[2:7])
    c = vhsphcase.Case(case)
    umax, account, ts, ds = 0.0, 0.0, [], []
    for t in c.times():
        if not os.path.isfile(os.path.join(case, t, "lagrangian", c.cloud_name, "bufferOf")):
            continue
        q = c.cloud(t, ["mass", "bufferOf", "depth", "U"])
        fluid = q["bufferOf"] < 0
        umax = max(umax, np.abs(q["U"][fluid, 0]).max())
        if os.path.isfile(os.path.join(case, t, "uniform", "vhSPHState")):
            s = state(case, t)
            m = q["mass"][fluid].sum()
            account = max(account, abs(m - (s["fluidMassStart"] + s["massIn"] - s["massOut"]))
                          / (s["fluidMassStart"] + s["massIn"]))
        x = q["positions"][fluid, 0]
        o = np.argsort(x)
        ts.append(float(t))
        ds.append(np.interp(xp, x[o], q["depth"][fluid][o]) - d0)
    ts, ds = np.array(ts), np.array(ds)
    a1, p1 = peak(ts, ds, t0, t1)
    sel = np.where((ts >= t1 - 1e-9) & (ts <= t2 + 1e-9))[0]
    k = sel[np.argmax(np.abs(ds[sel]))]
    a2, p2 = abs(ds[k]), ts[k]
    print("%.3e %.3e %.6e %.5f %.6e %.5f" % (umax / np.sqrt(G * d0), account, a1, p1, a2, p2))


main()
