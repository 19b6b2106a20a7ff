"""Stoker's exact solution of the wet-bed dam break (frictionless, flat bed).

    import stoker
    s = stoker.Stoker(h0=1.0, h1=0.1, x0=4.0)
    depth, u = s.solution(x, t)

Water of depth h0 at rest for x < x0 and of depth h1 < h0 at rest for
x > x0; the dam at x0 goes at t = 0.  The solution (Stoker 1957, "Water
Waves", section 10.8; Delestre et al. 2013, "SWASHES: a compilation of
shallow water analytic solutions", Int. J. Numer. Meth. Fluids 72, 269-300,
section 4.1.1) is a rarefaction running left, a constant middle state
(h_m, u_m) and a shock (bore) running right.  With c = sqrt(g h):

  rarefaction (the Riemann invariant u + 2c from the left state):
      u_m = 2 (c0 - c_m)                                              (1)
  shock of speed s into still water h1 (mass and momentum across it,
  the Rankine-Hugoniot conditions):
      h_m (u_m - s) = -h1 s                                           (2)
      u_m = (h_m - h1) sqrt(g/2 (1/h_m + 1/h1))                       (3)
  so h_m is the root in (h1, h0) of
      f(h_m) = 2 (c0 - c_m) - (h_m - h1) sqrt(g/2 (1/h_m + 1/h1)) = 0  (4)
  and s = h_m u_m/(h_m - h1).  SWASHES writes (4) for c_m as
      -8 g h1 c_m^2 (c0 - c_m)^2 + (c_m^2 - g h1)^2 (c_m^2 + g h1) = 0,
  which its root satisfies too (checked by Stoker.check()).

  With xi = (x - x0)/t:
      depth = h0, u = 0                            xi <= -c0
            = (2 c0 - xi)^2/(9 g), u = 2/3 (xi + c0)  -c0 < xi <= u_m - c_m
            = h_m, u = u_m                          u_m - c_m < xi <= s
            = h1, u = 0                             xi > s

Run as a script to print the middle states of a few depth ratios.
"""
import sys

import numpy as np


class Stoker:
    def __init__(self, h0=1.0, h1=0.1, x0=0.0, g=9.81):
        if not (0 < h1 < h0):
            raise ValueError("Stoker's dam break needs 0 < h1 < h0 (got h0 %g, h1 %g)" % (h0, h1))
        self.h0, self.h1, self.x0, self.g = h0, h1, x0, g
        self.c0 = np.sqrt(g*h0)
        self.hm = self._middle_depth()
        self.cm = np.sqrt(g*self.hm)
        self.um = 2*(self.c0 - self.cm)                              # (1)
        self.s = self.hm*self.um/(self.hm - h1)                      # (2)

    def _f(self, hm):
        """Eq. (4): the rarefaction's u_m less the shock's."""
        g, h1 = self.g, self.h1
        return 2*(self.c0 - np.sqrt(g*hm)) - (hm - h1)*np.sqrt(0.5*g*(1/hm + 1/h1))

    def _middle_depth(self):
        """The root of eq. (4) in (h1, h0) by bisection: f(h1) > 0 > f(h0)."""
        lo, hi = self.h1, self.h0
        for _ in range(200):
            mid = 0.5*(lo + hi)
            if self._f(mid) > 0:
                lo = mid
            else:
                hi = mid
        return 0.5*(lo + hi)

    def check(self):
        """The residual of SWASHES' polynomial in c_m, relative to its
        terms' size: round-off when (4) is solved."""
        g, h1, cm2 = self.g, self.h1, self.cm**2
        a = -8*g*h1*cm2*(self.c0 - self.cm)**2
        b = (cm2 - g*h1)**2*(cm2 + g*h1)
        return abs(a + b)/max(abs(a), abs(b))

    def solution(self, x, t):
        """Depth and velocity at positions x at time t > 0."""
        xi = (np.asarray(x, dtype=float) - self.x0)/t
        g, c0 = self.g, self.c0
        fan = (2*c0 - xi)**2/(9*g), 2/3*(xi + c0)
        depth = np.select(
            [xi <= -c0, xi <= self.um - self.cm, xi <= self.s],
            [self.h0, fan[0], self.hm], self.h1)
        u = np.select(
            [xi <= -c0, xi <= self.um - self.cm, xi <= self.s],
            [0.0, fan[1], self.um], 0.0)
        return depth, u

    def disturbed(self, t):
        """The interval the waves have reached at time t: from the
        rarefaction's head to the shock."""
        return self.x0 - self.c0*t, self.x0 + self.s*t


def main(argv):
    ratios = [float(a) for a in argv[1:]] or [0.01, 0.05, 0.1, 0.3, 0.5, 0.9]
    print("%8s %10s %10s %10s %10s %10s" % ("h1/h0", "h_m", "u_m", "s", "fan tail", "residual"))
    for r in ratios:
        s = Stoker(1.0, r)
        print("%8.3f %10.6f %10.6f %10.6f %10.6f %10.1e"
              % (r, s.hm, s.um, s.s, s.um - s.cm, s.check()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
