"""Shared checks and plots of the circular dam breaks (paper section 8.2):
SPH particle depths against an independent radial shallow-water solution
(radialShallowWater.py: finite volumes on annuli, HLL, MUSCL, SSP-RK2)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import radialShallowWater as rsw  # noqa: E402
import vhsphcase  # noqa: E402


def reference(r_max, depth0, times, wall, cells=4000):
    """The radial solution at the given times: r, [depth(r) per time]."""
    sol = rsw.solve(r_max, cells, depth0, t_out=list(times), wall=wall)
    return sol["r"], sol["depth"]


def profile_errors(cloud, r_ref, d_ref, depth_scale, r_limit=None):
    """Particle-wise errors |D_I - D_ref(r_I)|, weighted by particle areas:
    L1 over all particles (or those within r_limit), and the maximum."""
    x = cloud["positions"]
    r = np.hypot(x[:, 0], x[:, 1])
    area = cloud["mass"]/cloud["rho"]
    d = cloud["depth"]
    dr = np.interp(r, r_ref, d_ref, right=0.0)
    err = np.abs(d - dr)
    sel = np.ones_like(r, dtype=bool) if r_limit is None else r <= r_limit
    return {
        "L1": float((area[sel]*err[sel]).sum()/area[sel].sum()/depth_scale),
        "max": float(err[sel].max()/depth_scale),
    }


def binned(cloud, edges):
    """Area-weighted mean particle depth in annular bins."""
    x = cloud["positions"]
    r = np.hypot(x[:, 0], x[:, 1])
    area = cloud["mass"]/cloud["rho"]
    idx = np.digitize(r, edges) - 1
    n = len(edges) - 1
    num = np.bincount(idx[(idx >= 0) & (idx < n)], weights=(area*cloud["depth"])[(idx >= 0) & (idx < n)], minlength=n)
    den = np.bincount(idx[(idx >= 0) & (idx < n)], weights=area[(idx >= 0) & (idx < n)], minlength=n)
    with np.errstate(invalid="ignore", divide="ignore"):
        return 0.5*(edges[1:] + edges[:-1]), np.where(den > 0, num/den, np.nan)


def plot_profiles(clouds, times, r_ref, d_refs, path, title, r_max, labels=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(times)
    fig, axes = plt.subplots(1, n, figsize=(3.2*n, 3.2), sharey=True)
    axes = np.atleast_1d(axes)
    for ax, t, dref, cl in zip(axes, times, d_refs, clouds):
        for c, lab, col in zip(cl, labels or ["vhSPHFoam"], ["C0", "C3"]):
            x = c["positions"]
            r = np.hypot(x[:, 0], x[:, 1])
            ax.plot(r, c["depth"], ".", ms=1, color=col, alpha=0.3, label=lab + " particles")
        ax.plot(r_ref, dref, "k-", lw=1, label="radial reference")
        ax.set_xlim(0, r_max)
        ax.set_title("t = %g s" % t)
        ax.set_xlabel("r [m]")
    axes[0].set_ylabel("depth [m]")
    axes[0].legend(fontsize=7, markerscale=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_top(clouds, times, path, title, field="depth", extent=None, vmax=None, rows_labels=None, vmin=0):
    """Top views: particles coloured by a field (rows: runs, columns: times)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    nr = len(clouds)
    nc = len(times)
    fig, axes = plt.subplots(nr, nc, figsize=(2.8*nc, 2.8*nr + 0.4), squeeze=False)
    for i, row in enumerate(clouds):
        for j, c in enumerate(row):
            ax = axes[i, j]
            x = c["positions"]
            sc = ax.scatter(x[:, 0], x[:, 1], c=c[field], s=0.3, cmap="viridis",
                            vmin=vmin, vmax=vmax)
            ax.set_aspect("equal")
            if extent:
                ax.set_xlim(-extent, extent)
                ax.set_ylim(-extent, extent)
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title(("%s, " % rows_labels[i] if rows_labels else "") + "t = %g s" % times[j], fontsize=8)
    fig.colorbar(sc, ax=axes, shrink=0.8, label=field)
    fig.suptitle(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_mesh_top(centres, fields, times, path, title, extent=None, vmin=None, vmax=None):
    """Top views of a field on a uniform 2-D background mesh."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    xs = np.unique(centres[:, 0])
    ys = np.unique(centres[:, 1])
    nc = len(times)
    fig, axes = plt.subplots(1, nc, figsize=(2.8*nc, 3.2), squeeze=False)
    for j, (f, t) in enumerate(zip(fields, times)):
        ax = axes[0, j]
        im = ax.pcolormesh(xs, ys, f.reshape(len(ys), len(xs)), cmap="viridis",
                           vmin=vmin, vmax=vmax, shading="nearest")
        ax.set_aspect("equal")
        if extent:
            ax.set_xlim(-extent, extent)
            ax.set_ylim(-extent, extent)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title("t = %g s" % t, fontsize=8)
    fig.colorbar(im, ax=axes, shrink=0.8, label="depth")
    fig.suptitle(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def cloud_at(case, t, fields):
    """The cloud at the written time nearest t."""
    times = case.times()
    name = min(times, key=lambda s: abs(float(s) - t))
    if abs(float(name) - t) > 1e-6:
        raise RuntimeError("no time %g in %s (nearest %s)" % (t, case.path, name))
    return case.cloud(name, fields)
