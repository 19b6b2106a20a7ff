#!/usr/bin/env python3
"""Bed friction against exact solutions, for tests/17-friction.sh.

Usage:
    friction.py decay CASE LAW COEFF      LAW manning|chezy; COEFF a number, or
                                          "y:A:B" for a coefficient A + B y
    friction.py slope CASE S N [T]        uniform flow from rest down a slope S
                                          (Manning n = N); at time T (default:
                                          every write) or the last write

decay: a periodic box at uniform depth d and velocity u0, on a flat bed; the
flow stays uniform, so every particle obeys du/dt = -k|u|u, k = g n^2/d^(4/3)
(Manning) or g/(C^2 d) (Chezy), whose solution is
    u(t) = u0/(1 + k |u0| t)   (direction kept).
Prints the largest relative error of |u| over the particles and writes, that
against the decay of the mean coefficient (for a coefficient that varies), the
largest sine of the angle between u and u0, and the largest change of depth.

slope: from rest, du/dt = g S - g n^2 u^2/d^(4/3), so
    u(t) = u_inf tanh(t/T),  u_inf = d^(2/3) S^(1/2)/n  (Manning),  T = u_inf/(g S).
Prints the relative error of the mean velocity at each write (or at T), and
u_inf.

Each prints "key value" lines for the shell to read.  Times are the exact
ones of <time>/uniform/vhSPHState.
"""
import os, re, sys
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "tutorials", "shallowWater", "scripts"))
import vhsphcase

g = 9.81


def exact_time(case, name):
    state = os.path.join(case, name, "uniform", "vhSPHState")
    if os.path.isfile(state):
        m = re.search(r"^time\s+(\S+);", open(state).read(), re.M)
        if m:
            return float(m.group(1))
    return float(name)


def coefficient(spec, y):
    if ":" in spec:
        _, a, b = spec.split(":")
        return float(a) + float(b)*y
    return np.full_like(y, float(spec))


def decay(case, law, spec):
    c = vhsphcase.Case(case)
    times = c.times()
    c0 = c.cloud(times[0], ["U", "depth"])
    u0 = c0["U"].reshape(-1, 3)
    worstU = worstAngle = worstDepth = worstUniform = 0.0
    for name in times[1:]:
        t = exact_time(case, name)
        cl = c.cloud(name, ["U", "depth"])
        u = cl["U"].reshape(-1, 3)
        d = cl["depth"]
        y = cl["positions"][:, 1]
        cf = coefficient(spec, y)
        k = g*cf**2/d**(4.0/3.0) if law == "manning" else g/(cf**2*d)
        # the particles keep their order in the file (ids): u0 of each
        speed0 = np.linalg.norm(u0, axis=1)
        exact = speed0/(1 + k*speed0*t)
        speed = np.linalg.norm(u, axis=1)
        worstU = max(worstU, np.max(np.abs(speed - exact)/exact))
        # what a uniform coefficient (the mean) would give: the check bites
        cm = cf.mean()
        km = g*cm**2/d**(4.0/3.0) if law == "manning" else g/(cm**2*d)
        exactMean = speed0/(1 + km*speed0*t)
        worstUniform = max(worstUniform, np.max(np.abs(speed - exactMean)/exactMean))
        cross = np.linalg.norm(np.cross(u, u0), axis=1)/(speed*speed0)
        worstAngle = max(worstAngle, cross.max())
        worstDepth = max(worstDepth, np.ptp(d)/d.mean())
    print("relError %.6e" % worstU)
    print("uniformRelError %.6e" % worstUniform)
    print("angle %.6e" % worstAngle)
    print("depthSpread %.6e" % worstDepth)
    print("writes %d" % (len(times) - 1))


def slope(case, S, n, at=None):
    c = vhsphcase.Case(case)
    times = c.times()
    errs = []
    for name in times[1:]:
        t = exact_time(case, name)
        if at is not None and abs(t - at) > 1e-9:
            continue
        cl = c.cloud(name, ["U", "depth"])
        u = cl["U"].reshape(-1, 3)[:, 0]
        d = cl["depth"].mean()
        uInf = d**(2.0/3.0)*np.sqrt(S)/n
        T = uInf/(g*S)
        exact = uInf*np.tanh(t/T)
        errs.append((t, abs(u.mean() - exact)/exact, np.ptp(u), uInf))
    for t, e, spread, uInf in errs:
        print("t %.6g relError %.6e spread %.3e uInf %.10f" % (t, e, spread, uInf))
    t, e, spread, uInf = errs[-1]
    print("lastRelError %.6e" % e)
    print("maxRelError %.6e" % max(x[1] for x in errs))
    print("uInf %.10f" % uInf)


if __name__ == "__main__":
    what = sys.argv[1]
    if what == "decay":
        decay(sys.argv[2], sys.argv[3], sys.argv[4])
    elif what == "slope":
        slope(sys.argv[2], float(sys.argv[3]), float(sys.argv[4]),
              float(sys.argv[5]) if len(sys.argv) > 5 else None)
    else:
        sys.exit("friction.py: decay or slope")
