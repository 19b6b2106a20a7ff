#!/usr/bin/python3
"""thackerBasin: Thacker's planar oscillation in a parabolic basin (1-D,
frictionless), against the exact solution of thacker.py (T1-T5).

  validate.py [--case DIR] [--plots]

The 1-D case (this folder) or the 2-D one (basin2D/, T6: the shoreline
error is then the largest | r_max - a | over 72 sectors about the exact
centre, r_max the outermost particle's distance in the sector).

At every written time (a twentieth of the period, three periods):
  - depth L1: int |d - h| dx / int h dx over the particles (V_I = m_I/rho_I)
  - shoreline: the outermost particles against x = L/2 + s -+ a (T5), in m
  - centre: the centre of mass against L/2 + s(t) (T2), in m, and its
    amplitude in the last period against s0 (amplitude lost or gained)
  - spurious velocity: max |u_I - u(t) e_x| / (s0 omega), both components
    in 2-D (the exact velocity is the same everywhere, along x)
and, from the solver's log (Totals at each write), the energy drift
max |E - E0| over the largest kinetic energy rhoW M (s0 omega)^2/2.
Results in validation.json; PASS/FAIL lines against bars of about 1.5 times
the measured figures (README, Validation); exit 1 when a check fails.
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

# (both from the relaxed lens, 2026-12-25: 1-D 9.1e-5, 8.1e-3 m, 2.0e-6 m,
# 1.6e-6, 4.0e-6, 3.6e-6; 2-D 5.1e-3, 0.033 m, 1.0-2.2e-6 m, 1.8-4.4e-6,
# 2.6-4.6e-6, 3.6e-6. From the unrelaxed lattice the spurious velocity was
# 0.054 and 1.14)
BARS = {"L1": 1.4e-4, "shoreline": 1.2e-2, "centre": 3e-6, "amplitude": 2.5e-6,
        "spuriousVelocity": 1e-5, "energyDrift": 5.5e-6}
BARS2D = {"L1": 7.5e-3, "shoreline": 5e-2, "centre": 3.3e-6, "amplitude": 6.6e-6,
          "spuriousVelocity": 1e-5, "energyDrift": 5.5e-6}


def energies(case):
    """(times, E, kinetic) of the Totals blocks of the solver's log"""
    log = os.path.join(case, "log.vhSPHFoam")
    with open(log) as f:
        text = f.read()
    t, e, k = [], [], []
    for m in re.finditer(r"Totals at time (\S+)\n(.*?)energy \+ dissipated\s+(\S+)", text, re.S):
        t.append(float(m.group(1)))
        e.append(float(m.group(3)))
        km = re.search(r"kinetic energy\s+(\S+)", m.group(2))
        k.append(float(km.group(1)))
    return np.array(t), np.array(e), np.array(k)


def dimensions(case):
    with open(os.path.join(case, "constant", "sphProperties")) as f:
        return int(re.search(r"^\s*nDimensions\s+(\d)", f.read(), re.M).group(1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", default=here)
    ap.add_argument("--plots", action="store_true")
    a = ap.parse_args()
    c = vhsphcase.Case(a.case)
    dim = dimensions(a.case)
    bars = BARS if dim == 1 else BARS2D
    r = {"times": [], "L1": [], "shoreline": [], "centre": [], "spuriousVelocity": [], "xc": []}
    uAmp = T.S0*T.OMEGA
    for tn in c.times():
        t = float(tn)
        d = c.cloud(tn, ["U", "depth", "mass", "rho"])
        x = d["positions"][:, 0]
        V = d["mass"]/d["rho"]
        xc = (d["mass"]*x).sum()/d["mass"].sum()
        if dim == 1:
            h = T.depth(x, t)
            lo, hi = T.shoreline(t)
            shore = max(abs(x.min() - lo), abs(x.max() - hi))
        else:
            y = d["positions"][:, 1]
            h = T.depth(x, t, y)
            # the outermost particle of each of 72 sectors about the exact
            # centre against the exact radius a
            shore = T.sector_shoreline_error(x - 0.5*T.L - T.shift(t), y - 0.5*T.L, T.A)
        r["times"].append(t)
        r["L1"].append(float((V*np.abs(d["depth"] - h)).sum()/(V*h).sum()))
        r["shoreline"].append(float(shore))
        r["xc"].append(float(xc - 0.5*T.L))
        r["centre"].append(float(abs(xc - 0.5*T.L - T.shift(t))))
        # |u_I - u(t) e_x|: in 2-D the y component too (the exact one is 0)
        du = d["U"][:, :dim].copy()
        du[:, 0] -= T.velocity(t)
        r["spuriousVelocity"].append(float(np.sqrt((du**2).sum(axis=1)).max()/uAmp))
    times = np.array(r["times"])
    last = times >= times[-1] - T.PERIOD*(1 - 1e-6)
    r["amplitude"] = float(abs(0.5*(max(r["xc"][i] for i in np.where(last)[0])
                                    - min(r["xc"][i] for i in np.where(last)[0])) - T.S0)/T.S0)
    te, e, k = energies(a.case)
    kMax = 0.5*1000*T.lens_mass(dim)*uAmp**2
    r["energyTimes"] = te.tolist()
    r["energyDrift"] = float(np.abs(e - e[0]).max()/kMax)
    r["kineticMaxRatio"] = float(k.max()/kMax)
    r["periods"] = float(times[-1]/T.PERIOD)
    n = len(c.cloud(c.times()[0], ["mass"])["mass"])
    print("thackerBasin, %d-D (%d particles, %.2f periods of %.4f s): depth L1 max %.3e, shoreline error max %.4f m,"
          " centre error max %.2e m, amplitude change %.2e of s0, spurious velocity max %.2e of s0 omega,"
          " energy drift %.2e of the largest kinetic energy (kinetic energy at most %.4f of it)"
          % (dim, n, r["periods"], T.PERIOD, max(r["L1"]), max(r["shoreline"]), max(r["centre"]),
             r["amplitude"], max(r["spuriousVelocity"]), r["energyDrift"], r["kineticMaxRatio"]))
    checks = []
    for key, bar in bars.items():
        v = r[key] if not isinstance(r[key], list) else max(r[key])
        checks.append(("max %s below %.2g" % (key, bar), v < bar, v))
    with open(os.path.join(a.case, "validation.json"), "w") as f:
        json.dump(r, f, indent=1)
    if a.plots:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(11, 4))
        xs = np.linspace(0, T.L, 801)
        for tn in c.times()[::5][:6]:
            t = float(tn)
            d = c.cloud(tn, ["depth"])
            x = d["positions"][:, 0]
            if dim == 2:
                row = T.centre_row(d["positions"])
                x = x[row]
                d = {"depth": d["depth"][row]}
            l, = ax[0].plot(x, T.bed(x) + d["depth"], ".", ms=2, label="t = %.2f s" % t)
            wet = T.depth(xs, t) > 0
            ax[0].plot(xs[wet], T.eta(xs[wet], t), "-", color=l.get_color(), lw=0.8)
        ax[0].plot(xs, T.bed(xs), "k-", lw=1)
        ax[0].set_ylim(-0.6, 0.4)
        ax[0].set_xlabel("x [m]")
        ax[0].set_ylabel("eta [m] (dots SPH, lines exact)" + ("" if dim == 1 else ", y = L/2"))
        ax[0].legend(fontsize=7)
        ax[1].plot(times, r["xc"], ".", label="SPH centre of mass - L/2")
        tt = np.linspace(0, times[-1], 600)
        ax[1].plot(tt, T.shift(tt), "-", lw=0.8, label="exact s(t)")
        ax[1].set_xlabel("t [s]")
        ax[1].set_ylabel("[m]")
        ax[1].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(a.case, "thackerBasin.png"), dpi=100)
    return vhsphcase.report_checks("thackerBasin", checks)


if __name__ == "__main__":
    sys.exit(main())
