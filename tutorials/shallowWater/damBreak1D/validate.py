#!/usr/bin/python3
"""damBreak1D: compare with Ritter's solution (the paper's section 8.1).

  validate.py [--case DIR] [--assert] [--plots] [--convergence DIR DIR ...]

Ritter: a dam of depth h0 behind a gate at x0 on a dry bed.  With
c0 = sqrt(g h0) and xi = (x - x0)/t:
    depth = h0                       xi <= -c0
          = (2 c0 - xi)^2/(9 g)      -c0 < xi < 2 c0
          = 0                        xi >= 2 c0
    u     = 2/3 (xi + c0)            in the fan
so at the gate depth = 4/9 h0 and u = 2/3 c0 until the wave reflected from
the wall at x = 0 arrives (about t = 0.64 s).

Measures: depth and velocity at the gate against time (the sphProbes time
series), the depth profile at t = 0.6 s (each particle's depth against
Ritter at its position, L1 weighted by the particles' areas m/rho),
the front, the total mass and the wall crossings.  --assert checks the bars
of the fast variant and prints PASS/FAIL lines.
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("VHSPH_PROJECT_DIR", ""), "tutorials", "shallowWater", "scripts"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import vhsphcase  # noqa: E402

g = 9.81
h0 = 1.0
x0 = 2.0
c0 = np.sqrt(g*h0)


def ritter(x, t):
    xi = (np.asarray(x) - x0)/t
    d = np.where(xi <= -c0, h0, np.where(xi >= 2*c0, 0.0, (2*c0 - xi)**2/(9*g)))
    u = np.where(xi <= -c0, 0.0, np.where(xi >= 2*c0, 0.0, 2/3*(xi + c0)))
    return d, u


def kernel_for(case_path, dim):
    """The case's kernel shape as a function of q (W = sigma f(q)/h^d)."""
    import re
    with open(os.path.join(case_path, "constant", "sphProperties")) as f:
        name = re.search(r"^\s*kernel\s+(\w+)\s*;", f.read(), re.M).group(1)
    pi = np.pi
    if name == "cubicSpline":
        sigma = {1: 2/3, 2: 10/(7*pi), 3: 1/pi}[dim]
        return lambda q: sigma*np.where(q < 1, 1 - 1.5*q**2 + 0.75*q**3,
                                        np.where(q < 2, 0.25*(2 - q)**3, 0))
    u = lambda q: np.clip(1 - q/2, 0, None)
    if name == "wendlandC2":
        if dim == 1:
            return lambda q: 5/8*u(q)**3*(1 + 1.5*q)
        sigma = {2: 7/(4*pi), 3: 21/(16*pi)}[dim]
        return lambda q: sigma*u(q)**4*(1 + 2*q)
    if dim == 1:
        return lambda q: 3/4*u(q)**5*(1 + 2.5*q + 2*q*q)
    sigma = {2: 9/(4*pi), 3: 495/(256*pi)}[dim]
    return lambda q: sigma*u(q)**6*(1 + 3*q + 35/12*q*q)


def dimension(case_path):
    import re
    with open(os.path.join(case_path, "constant", "sphProperties")) as f:
        return int(re.search(r"^\s*nDimensions\s+(\d)\s*;", f.read(), re.M).group(1))


def measure(case_path):
    case = vhsphcase.Case(case_path)
    dim = dimension(case_path)
    kernel = kernel_for(case_path, dim)
    res = {"case": os.path.abspath(case_path), "dim": dim}

    # Gate time series
    t, depth = vhsphcase.read_probes(case_path, "gate", "depth")
    _, U = vhsphcase.read_probes(case_path, "gate", "U")
    window = (t >= 0.1) & (t <= 0.55)
    d_err = np.abs(depth[window, 0]/(4/9*h0) - 1)
    u_err = np.abs(U[window, 0]/(2/3*c0) - 1)
    res["gate"] = {
        "t": t.tolist(), "depth": depth[:, 0].tolist(), "u": U[:, 0].tolist(),
        "depthMaxRelError": float(d_err.max()), "depthMeanRelError": float(d_err.mean()),
        "velocityMaxRelError": float(u_err.max()), "velocityMeanRelError": float(u_err.mean()),
    }

    # Profile at t = 0.6 s: each particle's depth against Ritter at its
    # position; L1 over the wet area (each particle weighs its area m/rho)
    times = case.times()
    t06 = min(times, key=lambda s: abs(float(s) - 0.6))
    cloud = case.cloud(t06, ["mass", "rho", "depth"])
    T = float(t06)
    xp = cloud["positions"][:, 0]
    area = cloud["mass"]/cloud["rho"]
    d_ex_p, _ = ritter(xp, T)
    err = np.abs(cloud["depth"] - d_ex_p)
    order = np.argsort(xp)
    xs = np.linspace(0, x0 + 2*c0*T, 600)
    res["profile"] = {
        "time": T, "x": xp[order].tolist(), "depth": cloud["depth"][order].tolist(),
        "xExact": xs.tolist(), "exact": ritter(xs, T)[0].tolist(),
        "L1": float((area*err).sum()/area.sum()/h0),
        "max": float(err.max()/h0),
    }

    # Fronts, mass, walls at every write time
    masses, counts, xmins, fronts = [], [], [], []
    row_volume = None
    for tn in times:
        c = case.cloud(tn, ["mass", "rho"])
        masses.append(float(c["mass"].sum()))
        counts.append(int(len(c["mass"])))
        x = c["positions"][:, 0]
        xmins.append(float(x.min()))
        fronts.append((float(tn), float(x.max())))
        if row_volume is None:
            m = float(np.median(c["mass"]))
            # volume of water per unit width that the leading particle
            # (row) carries: m/rhoW per row of spacing dy
            dy = 1.0/len(np.unique(np.round(c["positions"][:, 1], 6))) if dim == 2 else 1.0
            row_volume = m/1000.0/dy
    res["mass"] = {
        "initial": masses[0], "maxRelChange": float(np.max(np.abs(np.array(masses)/masses[0] - 1))),
        "particles": counts,
    }
    res["minX"] = float(min(xmins))
    mass_front = []
    for tn, xf in fronts:
        if tn <= 0:
            continue
        # the position below which the Ritter fan holds all but half the
        # leading row's volume
        s = (27*g*0.5*row_volume/tn)**(1/3)
        mass_front.append((tn, xf, x0 + 2*c0*tn, x0 + (2*c0 - s)*tn))
    res["front"] = mass_front
    t_last = [f for f in mass_front if f[0] <= 0.6 + 1e-9][-1]
    res["frontRelErrorMassMatched"] = float(abs(t_last[1] - t_last[3])/(t_last[3] - x0))
    return res


def plots(res, outdir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    gate = res["gate"]
    t = np.array(gate["t"])
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(t, gate["depth"], label="vhSPHFoam")
    ax.axhline(4/9*h0, color="k", ls="--", label="Ritter: 4/9 h0")
    ax.axvspan(0.1, 0.55, color="0.9", zorder=0)
    ax.set_xlabel("t [s]"); ax.set_ylabel("depth at x = 2 m [m]")
    ax.set_ylim(0.3, 0.6); ax.legend(); ax.set_title("Depth at the gate (paper Fig. 7)")
    fig.tight_layout(); fig.savefig(os.path.join(outdir, "depth_gate.png"), dpi=110); plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(t, gate["u"], label="vhSPHFoam")
    ax.axhline(2/3*c0, color="k", ls="--", label="Ritter: 2/3 c0")
    ax.axvspan(0.1, 0.55, color="0.9", zorder=0)
    ax.set_xlabel("t [s]"); ax.set_ylabel("u at x = 2 m [m/s]")
    ax.set_ylim(1.5, 2.5); ax.legend(); ax.set_title("Velocity at the gate (paper Fig. 8)")
    fig.tight_layout(); fig.savefig(os.path.join(outdir, "velocity_gate.png"), dpi=110); plt.close(fig)

    prof = res["profile"]
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(prof["x"], prof["depth"], ".", ms=2, label="vhSPHFoam particles")
    ax.plot(prof["xExact"], prof["exact"], "k--", label="Ritter")
    ax.set_xlabel("x [m]"); ax.set_ylabel("depth [m]")
    ax.set_title("Profile at t = %.2f s (paper Fig. 9), L1 = %.2e h0" % (prof["time"], prof["L1"]))
    ax.legend(); fig.tight_layout(); fig.savefig(os.path.join(outdir, "profile.png"), dpi=110); plt.close(fig)

    fr = np.array(res["front"])
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(fr[:, 0], fr[:, 1], "o-", label="leading particle")
    ax.plot(fr[:, 0], fr[:, 2], "k--", label="Ritter front 2 + 2 c0 t")
    ax.plot(fr[:, 0], fr[:, 3], "k:", label="Ritter, half a row's volume ahead")
    ax.set_xlabel("t [s]"); ax.set_ylabel("x [m]"); ax.legend()
    ax.set_title("Front position")
    fig.tight_layout(); fig.savefig(os.path.join(outdir, "front.png"), dpi=110); plt.close(fig)


def convergence(dirs, outdir):
    rows = []
    for d in dirs:
        r = measure(d)
        with open(os.path.join(d, "system", "sphSetParticlesDict")) as f:
            import re
            dx = float(re.search(r"^\s*dx\s+([0-9.eE+-]+)\s*;", f.read(), re.M).group(1))
        rows.append((dx, r["profile"]["L1"], r["gate"]["depthMeanRelError"], r["gate"]["velocityMeanRelError"]))
    rows.sort(reverse=True)
    out = []
    print("Convergence (profile at t = 0.6 s; gate means over 0.1-0.55 s):")
    print("  %8s %12s %8s %14s %14s" % ("dx", "L1/h0", "order", "depth@gate", "u@gate"))
    for i, (dx, l1, de, ue) in enumerate(rows):
        order = np.log(rows[i - 1][1]/l1)/np.log(rows[i - 1][0]/dx) if i else float("nan")
        print("  %8.4f %12.3e %8.2f %14.3e %14.3e" % (dx, l1, order, de, ue))
        out.append({"dx": dx, "L1": l1, "order": order, "depthMeanRelError": de, "velocityMeanRelError": ue})
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        a = np.array(rows)
        fig, ax = plt.subplots(figsize=(5, 3.5))
        ax.loglog(a[:, 0], a[:, 1], "o-", label="profile L1 at t = 0.6 s")
        ax.loglog(a[:, 0], a[:, 2], "s-", label="gate depth, mean rel. error")
        ax.loglog(a[:, 0], a[:, 0]*a[0, 1]/a[0, 0], "k:", label="first order")
        ax.set_xlabel("dx [m]"); ax.legend(); ax.set_title("damBreak1D: errors against resolution")
        fig.tight_layout(); fig.savefig(os.path.join(outdir, "convergence.png"), dpi=110); plt.close(fig)
    except ImportError:
        pass
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", default=".")
    ap.add_argument("--assert", dest="check", action="store_true")
    ap.add_argument("--bars", nargs=3, type=float, metavar=("DEPTH", "VELOCITY", "L1"),
                    default=[0.02, 0.03, 0.01],
                    help="bars of the gate depth and velocity errors and the profile L1 "
                         "(defaults for the tutorial; the fast variant of tests/10 passes "
                         "about 1.5 times its own errors)")
    ap.add_argument("--plots", action="store_true")
    ap.add_argument("--convergence", nargs="+")
    a = ap.parse_args()

    if a.convergence:
        conv = convergence(a.convergence, a.case)
        with open(os.path.join(a.case, "convergence.json"), "w") as f:
            json.dump(conv, f, indent=1)
        return 0

    r = measure(a.case)
    gate = r["gate"]
    print("damBreak1D against Ritter (%d-D)" % r["dim"])
    print("  depth at the gate, 0.1-0.55 s: max rel. error %.3e, mean %.3e"
          % (gate["depthMaxRelError"], gate["depthMeanRelError"]))
    print("  velocity at the gate:          max rel. error %.3e, mean %.3e"
          % (gate["velocityMaxRelError"], gate["velocityMeanRelError"]))
    print("  profile at t = %.2f s: L1 %.3e h0, max %.3e h0"
          % (r["profile"]["time"], r["profile"]["L1"], r["profile"]["max"]))
    f = [x for x in r["front"] if x[0] <= 0.6 + 1e-9][-1]
    print("  front at t = %.2f s: leading particle %.3f m, Ritter %.3f m, Ritter less half a row %.3f m (rel. error %.3e)"
          % (f[0], f[1], f[2], f[3], r["frontRelErrorMassMatched"]))
    print("  mass: max rel. change %.3e, particles %d..%d" %
          (r["mass"]["maxRelChange"], min(r["mass"]["particles"]), max(r["mass"]["particles"])))
    print("  smallest x over all writes: %.3e m (wall at 0)" % r["minX"])
    with open(os.path.join(a.case, "validation.json"), "w") as fh:
        json.dump({k: v for k, v in r.items() if k not in ("gate", "profile")} |
                  {"gateErrors": {k: v for k, v in gate.items() if "Error" in k},
                   "profileErrors": {"L1": r["profile"]["L1"], "max": r["profile"]["max"]}}, fh, indent=1)
    if a.plots:
        plots(r, a.case)

    if a.check:
        checks = [
            ("depth at the gate within %g%% of 4/9 h0 over 0.1-0.55 s" % (100*a.bars[0]),
             gate["depthMaxRelError"] < a.bars[0], gate["depthMaxRelError"]),
            ("velocity at the gate within %g%% of 2/3 c0 over 0.1-0.55 s" % (100*a.bars[1]),
             gate["velocityMaxRelError"] < a.bars[1], gate["velocityMaxRelError"]),
            ("profile L1 at t = 0.6 s below %g%% of h0" % (100*a.bars[2]),
             r["profile"]["L1"] < a.bars[2], r["profile"]["L1"]),
            ("mass exact (1e-14) and no particle lost", r["mass"]["maxRelChange"] < 1e-14
             and len(set(r["mass"]["particles"])) == 1, r["mass"]["maxRelChange"]),
            ("no wall crossing (x >= 0 at every write)", r["minX"] >= 0, r["minX"]),
        ]
        return vhsphcase.report_checks("damBreak1D", checks)
    return 0


if __name__ == "__main__":
    sys.exit(main())
