#!/usr/bin/python3
"""Compare a serial run's cloud with a parallel run's (its processor*
directories, or a reconstructed case), particle by particle by origId.

    compareClouds.py SERIAL_CASE PARALLEL_CASE TIME [--reconstructed]

Prints one line of figures:
    n_serial n_parallel duplicates missing max|dx|/L max|dU|/Umax max|drho|/rho mass_rel
with L the diagonal of the serial cloud's bounding box and mass_rel the
relative difference of the total masses (each summed in the order of the ids).
"""
import os
import sys
import glob
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "tutorials", "shallowWater", "scripts"))
import vhsphcase  # noqa: E402

FIELDS = ["origId", "U", "rho", "mass"]


def load(case, time, processors):
    c = vhsphcase.Case(case)
    if not processors:
        return c.cloud(time, FIELDS)
    parts = []
    for p in sorted(glob.glob(os.path.join(case, "processor*"))):
        d = os.path.join(p, time, "lagrangian", c.cloud_name)
        if os.path.isfile(os.path.join(d, "positions")):
            parts.append(vhsphcase.Case(p, c.cloud_name).cloud(time, FIELDS))
    out = {}
    for k in ["positions"] + FIELDS:
        out[k] = np.concatenate([np.atleast_1d(q[k]) if q[k].ndim else q[k][None]
                                 for q in parts if len(q["positions"])], axis=0)
    return out


def main():
    serial, parallel, time = sys.argv[1:4]
    reconstructed = "--reconstructed" in sys.argv
    a = load(serial, time, False)
    b = load(parallel, time, not reconstructed)
    ida = a["origId"].astype(int)
    idb = b["origId"].astype(int)
    dup = len(idb) - len(np.unique(idb))
    ia = np.argsort(ida)
    ib = np.argsort(idb)
    common = np.intersect1d(ida, idb)
    missing = len(np.setdiff1d(ida, idb)) + len(np.setdiff1d(idb, ida))
    ka = ia[np.searchsorted(ida[ia], common)]
    kb = ib[np.searchsorted(idb[ib], common)]
    L = np.linalg.norm(a["positions"].max(axis=0) - a["positions"].min(axis=0))
    dx = np.abs(a["positions"][ka] - b["positions"][kb]).max() / L
    umax = max(np.abs(a["U"]).max(), 1e-300)
    du = np.abs(a["U"][ka] - b["U"][kb]).max() / umax
    drho = (np.abs(a["rho"][ka] - b["rho"][kb]) / a["rho"][ka]).max()
    # the totals summed in the order of the ids (the files' order is the
    # ranks', which the parallel run's moves between them set)
    mass = abs(b["mass"][ib].sum() / a["mass"][ia].sum() - 1)
    print("%d %d %d %d %.3e %.3e %.3e %.3e" % (len(ida), len(idb), dup, missing, dx, du, drho, mass))


main()
