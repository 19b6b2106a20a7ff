#!/usr/bin/python3
"""Figures of a channel with an inflow and an outflow (tests/19-openBoundaries,
tutorials/shallowWater/channelFlow), from the written time directories.

    openChannel.py CASE DEPTH VELOCITY X0 X1 T0

For the last time: the largest |d - DEPTH|/DEPTH and |u - VELOCITY|/VELOCITY
over the fluid particles with X0 < x < X1; the mass account of each written
time, max over times of |fluid - (start + in - out)|/(start + in) with the
fluid mass summed here from the particles' mass and bufferOf files and the
counters from uniform/vhSPHState; and the mass fluxes in and out between
the first written time >= T0 and the last, over rho_w DEPTH VELOCITY.
Prints one line:
    t_last n_fluid n_interior depth_err velocity_err account_err flux_in flux_out
"""
import os
import re
import sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "tutorials", "shallowWater", "scripts"))
import vhsphcase  # noqa: E402


def state(case, t):
    with open(os.path.join(case, t, "uniform", "vhSPHState")) as f:
        text = f.read()
    ob = text[text.index("openBoundaries"):]
    out = {}
    for key in ["massIn", "massOut", "fluidMassStart"]:
        out[key] = float(re.search(r"\b%s\s+([-+0-9.eE]+);" % key, ob).group(1))
    return out


def rho_w(case):
    with open(os.path.join(case, "constant", "sphProperties")) as f:
        return float(re.search(r"rhoW\s+([-+0-9.eE]+)\s*;", f.read()).group(1))


def main():
    case = sys.argv[1]
    d0, u0, x0, x1, t0 = map(float, sys.argv[2:7])
    c = vhsphcase.Case(case)
    times = c.times()
    account = 0.0
    for t in times:
        if t == "0" or not os.path.isfile(os.path.join(case, t, "uniform", "vhSPHState")):
            continue
        q = c.cloud(t, ["mass", "bufferOf"])
        s = state(case, t)
        fluid = q["mass"][q["bufferOf"] < 0].sum()
        scale = s["fluidMassStart"] + s["massIn"]
        account = max(account, abs(fluid - (s["fluidMassStart"] + s["massIn"] - s["massOut"])) / scale)
    last = times[-1]
    q = c.cloud(last, ["mass", "bufferOf", "depth", "U"])
    fluid = q["bufferOf"] < 0
    x = q["positions"][:, 0]
    inner = fluid & (x > x0) & (x < x1)
    derr = np.abs(q["depth"][inner] - d0).max() / d0
    uerr = np.abs(q["U"][inner, 0] - u0).max() / u0
    first = [t for t in times if float(t) >= t0 - 1e-9][0]
    sa, sb = state(case, first), state(case, last)
    dt = float(last) - float(first)
    ref = rho_w(case) * d0 * u0
    fin = (sb["massIn"] - sa["massIn"]) / dt / ref
    fout = (sb["massOut"] - sa["massOut"]) / dt / ref
    print("%s %d %d %.3e %.3e %.3e %.6f %.6f" % (last, fluid.sum(), inner.sum(), derr, uerr,
                                                account, fin, fout))


main()
