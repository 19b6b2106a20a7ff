#!/usr/bin/python3
"""Reference solution of the axisymmetric (radial) shallow-water equations.

Used to validate SPH results of the circular dam breaks of Bonet and
Rodriguez-Paz (2005), section 8.2.  Equations (depth D >= 0, radial velocity u):

    d(r D)/dt   + d(r D u)/dr              = 0
    d(r D u)/dt + d(r (D u^2 + g D^2/2))/dr = g D^2/2

Method: cell-centred finite volumes on annuli r in [0, R] (cell i spans
[r_{i-1/2}, r_{i+1/2}], "volume" r_i dr = (r_{i+1/2}^2 - r_{i-1/2}^2)/2), for
the averages U_i = (D, D u):

    dU_i/dt = -(r_{i+1/2} F_{i+1/2} - r_{i-1/2} F_{i-1/2}) / (r_i dr) + S_i
    S_i     = (0, (r_{i+1/2} - r_{i-1/2}) P_i / (r_i dr)),  P_i = g D_i^2 / 2

The momentum update is evaluated as -(r_{i+1/2}(F_{i+1/2} - P_i) -
r_{i-1/2}(F_{i-1/2} - P_i)) / (r_i dr), algebraically identical, so a lake at
rest (F = P_i at both faces) gives exactly zero in floating point.
  * F: HLL Riemann flux, Toro's two-rarefaction wave-speed estimates and
    dry-bed speeds (u -/+ 2c on the wet side) so D = 0 is handled;
  * MUSCL reconstruction of D and u (minmod or MC limiter), u = 0 where
    D < DRY; SSP-RK2 (Heun) in time, dt = cfl dr / max|wave speed|;
  * r = 0: symmetry (mirrored ghost cells, u -> -u; the face has zero area);
    r = R: reflective wall (mirror, zero mass flux) or transmissive (copy).
planar=True drops the r-weights and the source (1-D Cartesian equations).

    import radialShallowWater as rsw
    sol = rsw.solve(6.0, 4000, lambda r: 1.0 * (r <= 0.5), t_out=[0.1, 0.2])
    python3 radialShallowWater.py --case dry|wet [--cells N] [--times ...]
                                  [--out file.npz] | --self-test
"""
import argparse
import sys
import time
import numpy as np

DRY = 1e-10          # depth below which a cell/face is dry (u := 0)
CASES = {            # Bonet & Rodriguez-Paz (2005) 8.2: (R, wall, depth0, t_out)
    "dry": (6.0, True, lambda r: np.where(r <= 0.5, 1.0, 0.0),
            [0.1, 0.2, 0.3, 0.4, 0.6]),
    "wet": (5.0, True, lambda r: np.where(r <= 0.5, 1.0, 0.5),
            [0.1, 0.2, 0.4, 0.6, 0.8]),
}


def _slope(d1, d2, limiter):
    """Limited slope (times dr) from backward/forward differences d1, d2."""
    same = d1 * d2 > 0.0
    if limiter == "mc":
        m = np.minimum(np.minimum(2 * np.abs(d1), 2 * np.abs(d2)),
                       0.5 * np.abs(d1 + d2))
    else:                                        # minmod
        m = np.minimum(np.abs(d1), np.abs(d2))
    return np.where(same, np.sign(d1) * m, 0.0)


def _pad(a, odd, wall_lo, wall_hi):
    """Two ghost cells per side: mirror (sign -1 for u if odd) or copy."""
    lo = (-1.0 if odd else 1.0) * a[1::-1] if wall_lo else a[[0, 0]]
    hi = (-1.0 if odd else 1.0) * a[:-3:-1] if wall_hi else a[[-1, -1]]
    return np.concatenate((lo, a, hi))


def _hll(hL, uL, hR, uR, g):
    """HLL flux (mass, momentum) and max |wave speed| per face."""
    cL, cR = np.sqrt(g * hL), np.sqrt(g * hR)
    us = 0.5 * (uL + uR) + cL - cR                       # Toro, two-rarefaction
    cs = np.maximum(0.5 * (cL + cR) + 0.25 * (uL - uR), 0.0)
    sL = np.minimum(uL - cL, us - cs)
    sR = np.maximum(uR + cR, us + cs)
    dryL, dryR = hL <= DRY, hR <= DRY                    # dry-bed speeds
    sL = np.where(dryL, uR - 2 * cR, sL)
    sR = np.where(dryL, uR + cR, sR)
    sL = np.where(dryR, uL - cL, sL)
    sR = np.where(dryR, uL + 2 * cL, sR)
    FL = np.array([hL * uL, hL * uL * uL + 0.5 * g * hL * hL])
    FR = np.array([hR * uR, hR * uR * uR + 0.5 * g * hR * hR])
    dU = np.array([hR - hL, hR * uR - hL * uL])
    ds = np.where(sR > sL, sR - sL, 1.0)
    # central form: F = FL = FR exactly when the two states are equal
    Fc = 0.5 * (FL + FR) - 0.5 * (sR + sL) / ds * (FR - FL) + sL * sR / ds * dU
    F = np.where(sL >= 0.0, FL, np.where(sR <= 0.0, FR, Fc))
    return F, np.maximum(np.abs(sL), np.abs(sR))


def _rhs(h, q, geo, g, wall, limiter):
    """dU/dt for cell averages (h, q) and the max wave speed."""
    rf, vol = geo                                 # face weights, cell volumes
    u = np.where(h > DRY, q / np.where(h > DRY, h, 1.0), 0.0)
    rec = []
    for a, odd in ((h, False), (u, True)):
        ap = _pad(a, odd, wall[0], wall[1])
        d = np.diff(ap)
        s = _slope(d[:-1], d[1:], limiter)            # cells -1 .. N
        rec.append((ap[1:-2] + 0.5 * s[:-1],          # left state, faces 0..N
                    ap[2:-1] - 0.5 * s[1:]))          # right state
    (hL, hR), (uL, uR) = rec
    hL, hR = np.maximum(hL, 0.0), np.maximum(hR, 0.0)
    uL, uR = np.where(hL > DRY, uL, 0.0), np.where(hR > DRY, uR, 0.0)
    F, smax = _hll(hL, uL, hR, uR, g)
    if wall[0]:
        F[0, 0] = 0.0                             # no mass through a wall
    if wall[1]:
        F[0, -1] = 0.0
    P = 0.5 * g * h * h                           # same expression as in FL
    dh = -(rf[1:] * F[0, 1:] - rf[:-1] * F[0, :-1]) / vol
    dq = -(rf[1:] * (F[1, 1:] - P) - rf[:-1] * (F[1, :-1] - P)) / vol
    return dh, dq, smax.max()


def solve(r_max, n_cells, depth0, u0=None, t_out=(0.1, 0.2), g=9.81,
          wall=True, cfl=0.4, planar=False, r_min=0.0, limiter="minmod"):
    """Integrate from t = 0 and return the state at the times t_out.

    depth0, u0: vectorised callables of r (u0 default 0).  wall: outer
    boundary reflective (True) or transmissive; in planar mode it applies to
    both ends, in radial mode r_min must be 0 (symmetry axis).
    Returns dict r, times, depth, u (lists of arrays), dr, planar, steps,
    clipped (volume removed by clipping negative depths; 0 expected).
    """
    dr = (r_max - r_min) / n_cells
    rc = r_min + (np.arange(n_cells) + 0.5) * dr
    if planar:
        rf, vol = np.ones(n_cells + 1), np.full(n_cells, dr)
    else:
        assert r_min == 0.0, "radial mode needs the axis at r_min = 0"
        rf, vol = np.arange(n_cells + 1) * dr, rc * dr
    walls = (wall if planar else True, wall)
    h = np.maximum(np.asarray(depth0(rc), float) * np.ones(n_cells), 0.0)
    u = np.zeros(n_cells) if u0 is None else np.asarray(u0(rc), float)
    q = np.where(h > DRY, h * u, 0.0)
    sol = {"r": rc, "times": [], "depth": [], "u": [], "dr": dr,
           "planar": planar, "steps": 0, "clipped": 0.0}

    def fix(h, q):                    # positivity safeguard and dry cells
        sol["clipped"] += -np.sum(np.minimum(h, 0.0) * vol)
        h = np.maximum(h, 0.0)
        return h, np.where(h > DRY, q, 0.0)

    t = 0.0
    for tk in sorted(t_out):
        while t < tk * (1 - 1e-14):
            dh, dq, smax = _rhs(h, q, (rf, vol), g, walls, limiter)
            dt = min(cfl * dr / max(smax, 1e-300), tk - t)
            h1, q1 = fix(h + dt * dh, q + dt * dq)
            dh, dq, _ = _rhs(h1, q1, (rf, vol), g, walls, limiter)
            h, q = fix(0.5 * (h + h1 + dt * dh), 0.5 * (q + q1 + dt * dq))
            t += dt
            sol["steps"] += 1
        sol["times"].append(tk)
        sol["depth"].append(h.copy())
        sol["u"].append(np.where(h > DRY, q / np.where(h > DRY, h, 1.0), 0.0))
    return sol


def volume(sol, depth):
    """Total volume: 2 pi sum(D r dr) (radial) or sum(D dx) (planar)."""
    w = np.ones_like(sol["r"]) if sol["planar"] else 2 * np.pi * sol["r"]
    return np.sum(depth * w) * sol["dr"]


def front(r, depth, ambient, thr=1e-3):
    """Outermost cell centre where |D - ambient| > thr (wet front / bore)."""
    idx = np.nonzero(np.abs(depth - ambient) > thr)[0]
    return r[idx[-1]] if idx.size else np.nan


def run_case(case, cells, times=None):
    R, wall, d0, t_def = CASES[case]
    sol = solve(R, cells, d0, t_out=times or t_def, wall=wall)
    v0 = volume(sol, d0(sol["r"]))
    rows = [(t, front(sol["r"], D, d0(R)), D[0], volume(sol, D) / v0 - 1)
            for t, D in zip(sol["times"], sol["depth"])]
    return sol, rows


def self_test():
    ok, g = True, 9.81

    def check(name, cond, info):
        nonlocal ok
        ok &= bool(cond)
        print("%s  %s: %s" % ("PASS" if cond else "FAIL", name, info))

    # 1. lake at rest, wall at R: (any) 200+ steps must keep u == 0
    n, dr = 200, 1.0 / 200
    s = solve(1.0, n, lambda r: 0.7 + 0 * r, t_out=[200.5 * 0.4 * dr /
                                                     np.sqrt(g * 0.7)])
    umax = np.abs(s["u"][-1]).max()
    check("lake at rest", umax < 1e-12 and s["steps"] >= 200,
          "max|u| = %.2e after %d steps" % (umax, s["steps"]))
    # 2. volume conservation, wet case with walls, to t = 0.8 (timed, 4000)
    t0 = time.time()
    s, rows = run_case("wet", 4000)
    err = max(abs(r[3]) for r in rows)
    check("wet volume conservation", err < 1e-12 and s["clipped"] == 0,
          "max rel. error %.2e, %d steps, %.1f s wall (4000 cells, t=0.8)"
          % (err, s["steps"], time.time() - t0))
    # 3. convergence, wet case at t = 0.4 against N = 8000
    R, _, d0, _ = CASES["wet"]
    ref = solve(R, 8000, d0, t_out=[0.4])
    errs = []
    for n in (500, 1000, 2000):
        s = solve(R, n, d0, t_out=[0.4])
        k = 8000 // n                              # r-weighted restriction
        w = ref["r"].reshape(n, k)
        Dr = (ref["depth"][0].reshape(n, k) * w).sum(1) / w.sum(1)
        errs.append(np.sum(np.abs(s["depth"][0] - Dr)) * s["dr"])
    order = np.log2(np.array(errs[:-1]) / errs[1:])
    check("wet convergence (t=0.4, L1 vs N=8000)",
          errs[0] > errs[1] > errs[2],
          "L1(N=500,1000,2000) = %.3e %.3e %.3e, observed order %.2f %.2f"
          % (tuple(errs) + tuple(order)))
    # 4. planar dam break on a dry bed vs Ritter, t = 0.3, 2000 cells [-2, 4]
    t, c0 = 0.3, np.sqrt(g)
    s = solve(4.0, 2000, lambda x: np.where(x < 0, 1.0, 0.0), t_out=[t],
              planar=True, r_min=-2.0, wall=False)
    x = s["r"]
    ex = np.where(x <= -c0 * t, 1.0, np.where(x < 2 * c0 * t,
                  (2 * c0 - x / t) ** 2 / (9 * g), 0.0))
    l1 = np.sum(np.abs(s["depth"][0] - ex)) * s["dr"]
    check("planar Ritter dam break", l1 < 5e-3, "L1 depth error %.2e" % l1)
    # 5. dry radial case at two resolutions
    res = {n: run_case("dry", n) for n in (2000, 4000)}
    err = max(abs(r[3]) for n in res for r in res[n][1])
    clip = max(res[n][0]["clipped"] for n in res)
    check("dry volume conservation/positivity", err < 1e-12 and clip == 0,
          "max rel. error %.2e, clipped volume %.1e" % (err, clip))
    print("dry case      N=2000               N=4000")
    print("  t      front   D(r=0)       front   D(r=0)")
    for a, b in zip(res[2000][1], res[4000][1]):
        print("  %.1f  %7.3f  %7.4f     %7.3f  %7.4f" % (a[0], a[1], a[2],
                                                     b[1], b[2]))
    print("ALL PASS" if ok else "SOME CHECKS FAILED")
    return ok


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--case", choices=sorted(CASES))
    p.add_argument("--cells", type=int, default=4000)
    p.add_argument("--times", type=float, nargs="+")
    p.add_argument("--out", help="save r, times, depth, u to this .npz")
    p.add_argument("--self-test", action="store_true")
    a = p.parse_args()
    if a.self_test:
        sys.exit(0 if self_test() else 1)
    if not a.case:
        p.error("give --case or --self-test")
    t0 = time.time()
    sol, rows = run_case(a.case, a.cells, a.times)
    print("case %s, %d cells, %d steps, %.1f s; front: |D - D_ambient| > 1e-3"
          " m, D(r=0) at the first cell centre" % (a.case, a.cells,
                                                  sol["steps"], time.time() - t0))
    print("    t     front [m]   D(r=0) [m]   volume rel. error")
    for t, rf, d, e in rows:
        print("  %5.3f   %8.4f    %9.5f    %10.2e" % (t, rf, d, e))
    if a.out:
        np.savez(a.out, r=sol["r"], times=np.array(sol["times"]),
                 depth=np.array(sol["depth"]), u=np.array(sol["u"]))


if __name__ == "__main__":
    main()
