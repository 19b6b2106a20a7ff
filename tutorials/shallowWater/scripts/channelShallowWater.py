#!/usr/bin/python3
"""Reference solution of the 1-D shallow-water equations down a uniform slope
with Manning friction, for tutorials/shallowWater/channelFlood:

    dD/dt + dq/dx                   = 0
    dq/dt + d(q^2/D + g D^2/2)/dx   = g D S - g n^2 q|q| / D^(7/3)

(D depth, q = D u, bed b = b0 - S x).  Method: cell-centred finite volumes,
HLL fluxes (Davis' wave-speed estimates), MUSCL (minmod) reconstruction of D
and u, SSP-RK2 (Heun) in time, dt = cfl dx / max(|u| + c), the slope's source
g D S in the stages, and the friction after each stage's Euler step by
backward Euler, q' = q - dt k |q'| q' with k = g n^2/D^(7/3) (solved
exactly): Manning's uniform flow is then a steady state, to round-off, of
every stage (the inflow's ghost cells hold it too).  At
x = 0 a supercritical inflow, both depth and velocity prescribed (ghost cells
at D_b(t), u_b(t)); at x = L a transmissive outflow (copied ghosts).

    import channelShallowWater as csw
    x, D, u = csw.solve(L, cells, S, n, D0, u0, Db, ub, t_out)
    python3 channelShallowWater.py --self-test
"""
import sys
import numpy as np

G = 9.81


def _minmod(a, b):
    return np.where(a*b > 0, np.sign(a)*np.minimum(np.abs(a), np.abs(b)), 0.0)


def _rhs(D, q, S, dx, Dl, ul):
    """-dF/dx + (0, g D S) with two ghost cells a side."""
    u = q/D
    Dg = np.concatenate(([Dl, Dl], D, [D[-1], D[-1]]))
    ug = np.concatenate(([ul, ul], u, [u[-1], u[-1]]))
    sD = _minmod(Dg[1:-1] - Dg[:-2], Dg[2:] - Dg[1:-1])
    su = _minmod(ug[1:-1] - ug[:-2], ug[2:] - ug[1:-1])
    # left and right states at the faces 0 .. N (between ghost-extended cells)
    DL = (Dg[1:-1] + 0.5*sD)[:-1]
    DR = (Dg[1:-1] - 0.5*sD)[1:]
    uL = (ug[1:-1] + 0.5*su)[:-1]
    uR = (ug[1:-1] - 0.5*su)[1:]
    cL, cR = np.sqrt(G*DL), np.sqrt(G*DR)
    sL = np.minimum(uL - cL, uR - cR)
    sR = np.maximum(uL + cL, uR + cR)
    FL = np.array([DL*uL, DL*uL*uL + 0.5*G*DL*DL])
    FR = np.array([DR*uR, DR*uR*uR + 0.5*G*DR*DR])
    UL = np.array([DL, DL*uL])
    UR = np.array([DR, DR*uR])
    Fh = (sR*FL - sL*FR + sL*sR*(UR - UL))/np.where(sR - sL > 0, sR - sL, 1.0)
    F = np.where(sL >= 0, FL, np.where(sR <= 0, FR, Fh))
    dU = -(F[:, 1:] - F[:, :-1])/dx
    dU[1] += G*D*S
    return dU, np.max(np.abs(u) + np.sqrt(G*D))


def _friction(q, D, n, dt):
    """q' = q - dt k |q'| q', k = g n^2/D^(7/3): backward Euler, solved"""
    a = dt*G*n*n/D**(7.0/3.0)
    return np.sign(q)*2*np.abs(q)/(1 + np.sqrt(1 + 4*a*np.abs(q)))


def solve(L, cells, S, n, D0, u0, Db, ub, t_out, cfl=0.4):
    """Depth and velocity at the cell centres at each time of t_out."""
    dx = L/cells
    x = (np.arange(cells) + 0.5)*dx
    D = np.full(cells, float(D0))
    q = D*u0
    t = 0.0
    out = []
    for T in sorted(t_out):
        while t < T - 1e-12:
            _, amax = _rhs(D, q, S, dx, Db(t), ub(t))
            dt = min(cfl*dx/amax, T - t)
            k1 = _rhs(D, q, S, dx, Db(t), ub(t))[0]
            D1 = D + dt*k1[0]
            q1 = _friction(q + dt*k1[1], D1, n, dt)
            k2 = _rhs(D1, q1, S, dx, Db(t + dt), ub(t + dt))[0]
            D2 = D1 + dt*k2[0]
            q2 = _friction(q1 + dt*k2[1], D2, n, dt)
            D = 0.5*(D + D2)
            q = 0.5*(q + q2)
            t += dt
        out.append((D.copy(), q/D))
    return x, [o[0] for o in out], [o[1] for o in out]


def _self_test():
    # uniform flow at Manning's normal depth stays uniform, to round-off
    S, n, d = 0.015, 0.02, 0.1
    u = d**(2.0/3.0)*np.sqrt(S)/n
    x, Ds, us = solve(10.0, 200, S, n, d, u, lambda t: d, lambda t: u, [2.0])
    err = max(np.abs(Ds[0] - d).max()/d, np.abs(us[0] - u).max()/u)
    print("uniform flow: max relative error %.2e" % err)
    return err < 1e-10


if __name__ == "__main__":
    if "--self-test" in sys.argv:
        sys.exit(0 if _self_test() else 1)
    print(__doc__)
