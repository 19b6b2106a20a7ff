#!/usr/bin/python3
"""okushiri: the water level at gauges 5, 7 and 9 of the Monai-valley
experiment against the measurements and Vacondio's variable-h SPH.

  validate.py [--case DIR] [--plots] [--fast]

From the sphProbes function object 'gauges' (eta at the three gauges, every
step) the change eta - 0.13535 m (the still-water level), and for each gauge
over 14 <= t <= 22 s, at the measured samples (every 0.05 s, linear
interpolation of the series):
  - RMS: the root-mean-square difference from the measured change, in m
    (the measured series as given, with their offsets before the wave of
    3.5, 2.0 and 1.9 mm, as Vacondio's 4.8, 5.9 and 5.4 mm are computed);
  - peak: the largest change over 14-22 s over the measured one (ratio) and
    the time of it minus the measured one (lag, s);
the same figures of Vacondio's series (data/vacondio_sph_gauge*.csv) for
comparison.  The still lake, from the written clouds before the wave
(t <= STILL = 1.5 s: the imposed depth first changes, by 0.1 mm, at 1.85 s):
the largest |u|/sqrt(g d0) and |eta - eta0| of the fluid (d0 = 0.13535 m),
and the gauges' largest |eta - eta0|.  From the log: the mass account
(the largest relative mismatch at the writes), the particle count, the
steps and the CPU time.  Results in validation.json; PASS/FAIL lines
against bars of about 1.5 times the measured figures (README, okushiri);
exit 1 when a check fails.  --fast: the bars of the fast variant
(tests/18-okushiri, dx 0.04).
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
import vhsphcase  # noqa: E402

ETA0 = 0.13535
G = 9.81
GAUGES = (5, 7, 9)
WINDOW = (14.0, 22.0)
STILL = 1.5

# Bars: about 1.5 times the figures measured (README); rms in m, lag in s
BARS = {
    # measured at dx 0.02: RMS 3.30, 3.49, 3.94 mm; peak ratios 1.010, 1.013,
    # 0.938; lags 0.05, 0.10, 0.05 s (the samples are 0.05 s apart); the still
    # lake's largest speed 6.6e-2, 0.14 mm at the gauges; the account 6.4e-14
    "full": {"rms": (5.0e-3, 5.2e-3, 5.9e-3), "peakRatio": (0.1, 0.1, 0.1),
             "lag": (0.2, 0.2, 0.2), "stillSpeed": 0.1, "stillEtaGauge": 3e-4,
             "account": 1e-12},
    # measured at dx 0.04: RMS 3.85, 3.86, 3.40 mm; peak ratios 0.903, 0.939,
    # 0.886; lags 0.15, 0.15, 0.45 s; the still lake's largest speed 5.2e-2,
    # 0.25 mm at the gauges; the account 2.5e-14
    "fast": {"rms": (5.8e-3, 5.8e-3, 5.1e-3), "peakRatio": (0.15, 0.09, 0.17),
             "lag": (0.25, 0.25, 0.7), "stillSpeed": 8e-2, "stillEtaGauge": 4e-4,
             "account": 1e-12},
}


def measured():
    m = np.loadtxt(os.path.join(here, "data", "gauges_measured_cm.csv"), delimiter=",")
    return m[:, 0], m[:, 1:] / 100.0


def vacondio(g):
    v = np.loadtxt(os.path.join(here, "data", "vacondio_sph_gauge%d.csv" % g), delimiter=",")
    return v[:, 0], v[:, 1]


def figures(ts, series, tm, meas):
    """rms, peak ratio and lag of a series (ts, series) against the measured
    one (tm, meas) over WINDOW, at the measured samples"""
    sel = (tm >= WINDOW[0] - 1e-9) & (tm <= WINDOW[1] + 1e-9)
    s = np.interp(tm[sel], ts, series)
    rms = float(np.sqrt(np.mean((s - meas[sel]) ** 2)))
    im, i = np.argmax(meas[sel]), np.argmax(s)
    return {"rms": rms, "peakRatio": float(s[i] / meas[sel][im]),
            "lag": float(tm[sel][i] - tm[sel][im]), "peak": float(s[i]),
            "peakTime": float(tm[sel][i]), "measuredPeak": float(meas[sel][im]),
            "measuredPeakTime": float(tm[sel][im])}


def still_lake(case):
    """the largest |u|/sqrt(g d0) and |eta - eta0| of the fluid over the
    written times up to STILL, and the times used"""
    c = vhsphcase.Case(case)
    umax, emax, e99, used = 0.0, 0.0, 0.0, []
    for t in c.times():
        if float(t) > STILL + 1e-9:
            continue
        q = c.cloud(t, ["U", "eta", "bufferOf", "depth"])
        if "eta" not in q:
            continue    # the start (written by sphSetParticles)
        fluid = q["bufferOf"] < 0 if "bufferOf" in q else np.ones(len(q["eta"]), bool)
        u = np.sqrt((q["U"][fluid, :2] ** 2).sum(axis=1))
        e = np.abs(q["eta"][fluid] - ETA0)
        umax = max(umax, float(u.max()) / np.sqrt(G * ETA0))
        emax = max(emax, float(e.max()))
        e99 = max(e99, float(np.percentile(e, 99)))
        used.append(float(t))
    return umax, emax, e99, used


def from_log(case):
    text = open(os.path.join(case, "log.vhSPHFoam")).read()
    acc = [abs(float(x)) for x in re.findall(r"\(mismatch (\S+) relative\)", text)]
    cpu = re.findall(r"ExecutionTime = (\S+) s\s+ClockTime = (\S+) s", text)
    fluid = re.findall(r"fluid mass\s+(\S+)", text)
    steps = re.findall(r"Timing of (\d+) steps", text)
    parts = {}
    for m in re.finditer(r"Timing of (\d+) steps.*?search (\S+), density (\S+), forces (\S+), "
                         r"integration (\S+), output (\S+); total (\S+)", text):
        n = int(m.group(1))
        for k, v in zip(("search", "density", "forces", "integration", "output", "total"),
                        m.groups()[1:]):
            parts[k] = parts.get(k, 0.0) + n * float(v.rstrip(";,"))
    # the bed, the friction and the open boundaries, within those parts
    for block in text.split("Timing of ")[1:]:
        m = re.match(r"(\d+) steps", block)
        w = re.search(r"^Of which \(wall-clock s per step\): bed (\S+), friction (\S+), "
                      r"open boundaries (\S+);", block, re.M)
        if m and w:
            for k, v in zip(("bed", "friction", "openBoundaries"), w.groups()):
                parts[k] = parts.get(k, 0.0) + int(m.group(1)) * float(v.rstrip(";,"))
    return {"account": max(acc) if acc else float("nan"),
            "cpu": float(cpu[-1][0]) if cpu else float("nan"),
            "clock": float(cpu[-1][1]) if cpu else float("nan"),
            "steps": sum(int(s) for s in steps),
            "fluidMassEnd": float(fluid[-1]) if fluid else float("nan"),
            "phases": parts}


def particles(case):
    """fluid particles at the start (the first written time)"""
    c = vhsphcase.Case(case)
    t0 = c.times()[0]
    q = c.cloud(t0, ["bufferOf", "mass"])
    if "bufferOf" in q:
        return int((q["bufferOf"] < 0).sum()), int((q["bufferOf"] >= 0).sum())
    return len(q["mass"]), 0


def plot(case, ts, eta, tm, meas, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for k, g in enumerate(GAUGES):
        ax = axes[k]
        tv, v = vacondio(g)
        ax.plot(tm, 100 * meas[:, k], "k.", ms=2.5, label="measured")
        ax.plot(tv, 100 * v, "b--", lw=1, label="Vacondio (variable-h SPH)")
        ax.plot(ts, 100 * (eta[:, k] - ETA0), "r-", lw=1.2, label="vhSPHFoam")
        ax.axvspan(*WINDOW, color="0.93", zorder=0)
        r = out["gauges"][str(g)]
        ax.set_title("gauge %d: RMS %.1f mm (Vacondio %.1f), peak x%.2f, %+.2f s"
                     % (g, 1e3 * r["rms"], 1e3 * r["vacondio"]["rms"], r["peakRatio"], r["lag"]),
                     fontsize=10)
        ax.set_ylabel("water level change (cm)")
        ax.set_xlim(10, 22.5)
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper left", fontsize=8)
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(case, "gauges.png"), dpi=120)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", default=here)
    ap.add_argument("--plots", action="store_true")
    ap.add_argument("--fast", action="store_true")
    a = ap.parse_args()
    case = os.path.abspath(a.case)
    bars = BARS["fast" if a.fast else "full"]

    ts, eta = vhsphcase.read_probes(case, "gauges", "eta")
    tm, meas = measured()
    out = {"gauges": {}, "variant": "fast" if a.fast else "full"}
    checks = []
    for k, g in enumerate(GAUGES):
        f = figures(ts, eta[:, k] - ETA0, tm, meas[:, k])
        f["vacondio"] = figures(*vacondio(g), tm, meas[:, k])
        out["gauges"][str(g)] = f
        checks.append(("gauge %d: RMS over 14-22 s below %g m (Vacondio %.2e)"
                       % (g, bars["rms"][k], f["vacondio"]["rms"]),
                       f["rms"] <= bars["rms"][k], f["rms"]))
        checks.append(("gauge %d: |peak ratio - 1| below %g (Vacondio %.3f)"
                       % (g, bars["peakRatio"][k], f["vacondio"]["peakRatio"]),
                       abs(f["peakRatio"] - 1) <= bars["peakRatio"][k], f["peakRatio"]))
        checks.append(("gauge %d: |peak lag| below %g s (Vacondio %+.2f s)"
                       % (g, bars["lag"][k], f["vacondio"]["lag"]),
                       abs(f["lag"]) <= bars["lag"][k], f["lag"]))

    umax, emax, e99, used = still_lake(case)
    pre = ts <= STILL + 1e-9
    egauge = float(np.abs(eta[pre] - ETA0).max())
    out["stillLake"] = {"times": used, "maxSpeedOverC": umax, "maxEtaError": emax,
                        "eta99thPercentile": e99, "gaugeMaxEtaError": egauge}
    checks.append(("still lake (t <= %g s): max |u|/sqrt(g d0) below %g" % (STILL, bars["stillSpeed"]),
                   umax <= bars["stillSpeed"], umax))
    checks.append(("still lake: max |eta - eta0| at the gauges below %g m" % bars["stillEtaGauge"],
                   egauge <= bars["stillEtaGauge"], egauge))

    log = from_log(case)
    nf, nb = particles(case)
    out.update({"account": log["account"], "cpu": log["cpu"], "clock": log["clock"],
                "steps": log["steps"], "fluidParticlesStart": nf, "bufferParticlesStart": nb,
                "phases": log["phases"]})
    checks.append(("mass account (fluid - start - in + out) below %g" % bars["account"],
                   log["account"] <= bars["account"], log["account"]))

    print("okushiri: %d fluid particles at the start (%d in the buffer), %d steps, CPU %.0f s, clock %.0f s"
          % (nf, nb, log["steps"], log["cpu"], log["clock"]))
    print("    still lake to t = %g s: max |u|/sqrt(g d0) %.2e, max |eta - eta0| %.2e m (99th percentile %.2e m), at the gauges %.2e m"
          % (STILL, umax, emax, e99, egauge))
    for g in GAUGES:
        r = out["gauges"][str(g)]
        print("    gauge %d: RMS %.2f mm (Vacondio %.2f), peak %.2f cm at %.2f s, measured %.2f cm at %.2f s: ratio %.3f (Vacondio %.3f), lag %+.2f s (Vacondio %+.2f)"
              % (g, 1e3 * r["rms"], 1e3 * r["vacondio"]["rms"], 100 * r["peak"], r["peakTime"],
                 100 * r["measuredPeak"], r["measuredPeakTime"], r["peakRatio"],
                 r["vacondio"]["peakRatio"], r["lag"], r["vacondio"]["lag"]))
    ph = log["phases"]
    if ph.get("total"):
        print("    step time: " + ", ".join("%s %.1f%%" % (k, 100 * ph[k] / ph["total"])
                                         for k in ("search", "density", "forces", "integration", "output")))
        if "bed" in ph:
            print("    of which: bed %.1f%%, friction %.1f%%, open boundaries %.1f%%: %.1f%% together (issue 14: at most 15%%)"
                  % tuple(100 * x / ph["total"] for x in (ph["bed"], ph["friction"], ph["openBoundaries"],
                                                           ph["bed"] + ph["friction"] + ph["openBoundaries"])))
    out["bars"] = bars
    out["passed"] = all(ok for _, ok, _ in checks)
    with open(os.path.join(case, "validation.json"), "w") as f:
        json.dump(out, f, indent=2)
    if a.plots:
        plot(case, ts, eta, tm, meas, out)
    sys.exit(vhsphcase.report_checks("okushiri", checks))


main()
