#!/usr/bin/python3
"""thackerBasin: Thacker's planar oscillation in a parabolic basin, 1-D, and
the bed for the case.

Thacker (1981, J. Fluid Mech. 107, 499-508), in its 1-D form (SWASHES,
Delestre et al. 2013, J. Numer. Methods Fluids 72, section 4.2.2, "planar
surface in a parabola without friction"): over the bed

    b(x) = h0 ((x - L/2)^2/a^2 - 1)                                     (T1)

the water is a lens whose free surface stays a plane and whose centre
oscillates, frictionless, at omega = sqrt(2 g h0)/a.  With x' = x - L/2 and
the centre's displacement s(t) (this case starts as it crosses the middle,
the free surface flat, every particle at the same velocity):

    s(t)      = -s0 sin(omega t),  u(t) = ds/dt = -s0 omega cos(omega t)  (T2)
    h(x, t)   = h0 (1 - (x' - s)^2/a^2)  where positive, else dry        (T3)
    eta(x, t) = b + h = h0 (2 x' s - s^2)/a^2                            (T4)
    shoreline x = L/2 + s -+ a                                           (T5)

(T2-T4 satisfy h_t + (h u)_x = 0 and u_t = -g eta_x exactly: eta_x =
2 h0 s/a^2, u_t = -s0 omega^2 ... = -g eta_x with omega^2 = 2 g h0/a^2.)
The energy per unit width is constant:
    E = rhoW (1/2 M u^2 + g int (b h + h^2/2) dx),  M = int h dx = 4 a h0/3
and its kinetic part swings between 0 and rhoW M (s0 omega)^2/2.

In 2-D (basin2D/), over the paraboloid b = h0 (r^2/a^2 - 1), r the distance
from (L/2, L/2), Thacker's planar solution with the centre moving along x
(his elliptic orbit flattened to a line) is the same with
    h(x, y, t) = h0 (1 - ((x' - s)^2 + y'^2)/a^2)                       (T6)
eta (T4) unchanged (a plane tilting about the y axis), u = (ds/dt, 0), and
the shoreline the circle of radius a about (L/2 + s, L/2); then
M = pi a^2 h0/2.

Thacker's curved solution (curved1D/, curved2D/): over the same bed, a lens
whose free surface is a paraboloid breathes about the basin's centre.  With
r = |x'| (1-D) or the distance from (L/2, L/2) (2-D), D the dimension, it is
self-similar, the depth and velocity

    h(r, t) = (HC/l^D) (1 - r^2/(RC^2 l^2))  where positive, else dry    (C1)
    u(x, t) = (x - centre) l'/l                                          (C2)
    l'' = 2 g HC/(RC^2 l^(D+1)) - 2 g h0 l/a^2,  l(0) = 1, l'(0) = 0      (C3)
    shoreline r = RC l(t)                                                (C4)

((C1-C2) satisfy h_t + div(h u) = 0 for any l(t); u_t + u.grad u = x l''/l
and -g grad(h + b) give (C3).)  In 2-D it is Thacker's axisymmetric
solution (SWASHES section 4.2.1), in closed form

    l^2 = (1 - A cos(omegaC t))/(1 - A),  omegaC = sqrt(8 g h0)/a        (C5)

with HC = h0 sqrt((1 + A)/(1 - A)), RC = a ((1 - A)/(1 + A))^(1/4); the
1-D lens takes the same HC and RC and (C3) integrated (DOP853, rtol 1e-12).
It starts at rest (l' = 0), narrowest: over the set-up bed

    bSetUp(r) = HC (r^2/RC^2 - 1)                                        (C6)

a lake with eta = 0 has the depth (C1) at t = 0.  The discrete equations
share the self-similarity: with h = hRatio (m/rho)^(1/D), a cloud dilated
by l about the centre has its SPH depth divided by l^D and its pressure
accelerations by l^(D+1), which is (C3)'s first term, and the bed's
acceleration -g grad b is linear in x.  So the lens relaxed to rest over
(C6), then released over (T1), moves as x_I(t) = centre + l(t) (x_I(0) -
centre) to the time step's error and the relaxation's tolerance.

  thacker.py bed CASE [--dim 2] [--spacing DX] [--setup]
      write CASE/constant/bed.asc: (T1), or with --setup the curved
      lens's set-up bed (C6)
"""
import argparse
import os

import numpy as np

L, A, H0, S0, G = 4.0, 1.0, 0.5, 0.5, 9.81
OMEGA = np.sqrt(2*G*H0)/A
PERIOD = 2*np.pi/OMEGA


def bed(x):
    return H0*((x - 0.5*L)**2/A**2 - 1)                                  # (T1)


def shift(t):
    return -S0*np.sin(OMEGA*t)                                           # (T2)


def velocity(t):
    return -S0*OMEGA*np.cos(OMEGA*t)                                     # (T2)


def depth(x, t, y=None):
    r2 = (x - 0.5*L - shift(t))**2
    if y is not None:
        r2 = r2 + (y - 0.5*L)**2                                         # (T6)
    return np.maximum(0.0, H0*(1 - r2/A**2))                             # (T3)


def lens_mass(dim):
    return 4*A*H0/3 if dim == 1 else np.pi*A**2*H0/2


def eta(x, t):
    s = shift(t)
    return H0*(2*(x - 0.5*L)*s - s**2)/A**2                              # (T4)


def shoreline(t):
    return 0.5*L + shift(t) - A, 0.5*L + shift(t) + A                    # (T5)


# Thacker's curved solution (C1-C6)
CURVED_A = 0.3
HC = H0*np.sqrt((1 + CURVED_A)/(1 - CURVED_A))
RC = A*((1 - CURVED_A)/(1 + CURVED_A))**0.25
OMEGA_C = np.sqrt(8*G*H0)/A


def setup_bed(x):
    return HC*((x - 0.5*L)**2/RC**2 - 1)                                 # (C6)


class Curved:
    """l(t) of (C3), dense to rtol 1e-12, and the lens (C1, C2, C4)"""

    def __init__(self, dim, t_end):
        from scipy.integrate import solve_ivp
        self.dim = dim

        def rhs(t, y):
            return [y[1], 2*G*HC/(RC**2*y[0]**(dim + 1)) - 2*G*H0*y[0]/A**2]  # (C3)

        def turn(t, y):
            return y[1]
        turn.direction = 1
        sol = solve_ivp(rhs, (0, t_end), [1.0, 0.0], method="DOP853", rtol=1e-12,
                        atol=1e-14, dense_output=True, events=turn)
        self.sol = sol
        # the period: l back to its start (l' = 0, turning from negative)
        back = [t for t in sol.t_events[0] if t > 1e-6]
        self.period = back[0] if back else float("nan")

    def ell(self, t):
        return self.sol.sol(t)[0]

    def rate(self, t):
        y = self.sol.sol(t)
        return y[1]/y[0]                                                 # (C2): l'/l

    def depth(self, r, t):
        l = self.ell(t)
        return np.maximum(0.0, HC/l**self.dim*(1 - r**2/(RC**2*l**2)))   # (C1)

    def shoreline(self, t):
        return RC*self.ell(t)                                            # (C4)


def closed_form_ell(t):
    return np.sqrt((1 - CURVED_A*np.cos(OMEGA_C*t))/(1 - CURVED_A))      # (C5)


def sector_shoreline_error(dx, dy, radius, sectors=72):
    """The largest |r_max - radius| over the sectors about a centre, r_max the
    outermost particle's distance from it in its sector, (dx, dy) the
    particles' offsets from the centre (a 2-D lens's shoreline error)"""
    r = np.hypot(dx, dy)
    k = ((np.arctan2(dy, dx) + np.pi)/(2*np.pi)*sectors).astype(int) % sectors
    outer = np.full(sectors, -np.inf)
    np.maximum.at(outer, k, r)
    return np.abs(outer[np.isfinite(outer)] - radius).max()


def centre_row(positions):
    """The particles of a 2-D lens next to y = L/2, for its profiles"""
    return np.abs(positions[:, 1] - 0.5*L) < 0.011


def write_bed(case, d=0.005, lo=-0.2, hi=4.2, dim=1, setup=False):
    n = int(round((hi - lo)/d)) + 1
    x = lo + d*np.arange(n)
    f, h, a = (setup_bed, HC, RC) if setup else (bed, H0, A)
    with open(os.path.join(case, "constant", "bed.asc"), "w") as out:
        if dim == 1:
            out.write("ncols %d\nnrows 1\nxllcenter %.10g\nyllcenter 0\ncellsize %.10g\n" % (n, lo, d))
            out.write(" ".join("%.12g" % v for v in f(x)) + "\n")
        else:
            out.write("ncols %d\nnrows %d\nxllcenter %.10g\nyllcenter %.10g\ncellsize %.10g\n"
                      % (n, n, lo, lo, d))
            for y in x[::-1]:
                out.write(" ".join("%.12g" % v for v in f(x) + h*(y - 0.5*L)**2/a**2) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("what", choices=["bed"])
    ap.add_argument("case")
    ap.add_argument("--dim", type=int, choices=[1, 2], default=1)
    ap.add_argument("--spacing", type=float, default=None)
    ap.add_argument("--setup", action="store_true")
    a = ap.parse_args()
    write_bed(a.case, a.spacing or (0.005 if a.dim == 1 else 0.02), dim=a.dim, setup=a.setup)


if __name__ == "__main__":
    main()
