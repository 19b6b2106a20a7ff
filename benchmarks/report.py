#!/usr/bin/python3
"""Tables and benchmark.json from the runs of ./Allbench."""
import json
import os
import platform
import re
import subprocess
import sys
import time

out, cores = sys.argv[1], int(sys.argv[2])
runs = os.path.join(out, "runs")
TIMING = re.compile(
    r"^Timing of (\d+) steps since the last write \(wall-clock s per step\): search (\S+), "
    r"density (\S+), forces (\S+), integration (\S+), output (\S+); total (\S+); "
    r"particle-steps/s (\S+); Newton-Raphson corrections per particle-step (\S+)", re.M)


OFWHICH = re.compile(
    r"^Of which \(wall-clock s per step\): bed (\S+), friction (\S+), open boundaries (\S+);", re.M)


def load(name):
    d = os.path.join(runs, name)
    log = open(os.path.join(d, "log.vhSPHFoam")).read()
    n = int(re.search(r"^Wrote (\d+) particles", open(os.path.join(d, "log.sphSetParticles")).read(), re.M).group(1))
    blocks = []
    for m in TIMING.finditer(log):
        steps = int(m.group(1))
        parts = [float(m.group(i)) for i in range(2, 8)]
        block = {"steps": steps, "search": parts[0], "density": parts[1], "forces": parts[2],
                 "integration": parts[3], "output": parts[4], "total": parts[5],
                 "corrections": float(m.group(9))}
        # the bed, the friction and the open boundaries, within those parts
        nxt = log.find("Timing of ", m.end())
        w = OFWHICH.search(log, m.end(), nxt if nxt >= 0 else len(log))
        if w:
            for k, v in zip(("bed", "friction", "openBoundaries"), w.groups()):
                block[k] = float(v)
        blocks.append(block)
    mem = re.search(r"^Memory: (\S+) bytes per particle", log, re.M)
    rss = int(open(os.path.join(d, "maxrss")).read().split()[-1])*1024
    # NAME-SIZE-THREADS[-constantH], or NAME-SIZE-RrTt: R ranks of T threads
    part = name.split("-")[2]
    m = re.match(r"(\d+)r(\d+)t", part)
    ranks, threads = (int(m.group(1)), int(m.group(2))) if m else (1, int(part))
    r = {"name": name, "particles": n, "ranks": ranks, "threads": threads,
         "cores": ranks*threads, "blocks": blocks,
         "modelBytesPerParticle": float(mem.group(1)) if mem else None, "maxRSS": rss}
    halo = re.findall(r"^Processors: particles .*?, halo \d*\(([^)]*)\).*\n.*halo particles sent per step (\S+) \((\S+) bytes", log, re.M)
    if halo:
        sizes = [int(v) for v in halo[-1][0].split()]
        r["haloFraction"] = sum(sizes)/n
        r["haloSentPerStep"] = float(halo[-1][1])
        r["haloBytesPerStep"] = float(halo[-1][2])
    return r


def combine(blocks):
    steps = sum(b["steps"] for b in blocks)
    r = {"steps": steps}
    for k in ("search", "density", "forces", "integration", "output", "total"):
        r[k] = sum(b[k]*b["steps"] for b in blocks)/steps
    r["corrections"] = sum(b["corrections"]*b["steps"] for b in blocks)/steps
    for k in ("bed", "friction", "openBoundaries"):
        if any(k in b for b in blocks):
            r[k] = sum(b.get(k, 0)*b["steps"] for b in blocks)/steps
    return r


rows = []
result = {"date": time.strftime("%Y-%m-%d"), "cores": cores,
          "cpu": subprocess.run(["sh", "-c", "grep -m1 'model name' /proc/cpuinfo | cut -d: -f2"],
                                capture_output=True, text=True).stdout.strip(),
          "kernel": platform.release(), "runs": []}
names = sorted(os.listdir(runs), key=lambda s: (s.split("-")[0], float(s.split("-")[1]), s))
for name in names:
    r = load(name)
    c = combine(r["blocks"])
    r.update(c)
    # per core of the machine: ranks x threads beyond its cores share them
    r["particleStepsPerSecondPerCore"] = r["particles"]/r["total"]/min(r["cores"], cores)
    result["runs"].append(r)

print()
print("%-24s %8s %5s %7s | %8s %8s %8s %8s %8s %8s | %11s %6s %9s" %
      ("run", "N", "rxt", "steps", "search", "density", "forces", "integr.", "output", "total",
       "p-steps/s/c", "NR/p", "MB RSS"))
for r in result["runs"]:
    print("%-24s %8d %2dx%-2d %7d | %8.2e %8.2e %8.2e %8.2e %8.2e %8.2e | %11.3e %6.2f %9.1f" %
          (r["name"], r["particles"], r["ranks"], r["threads"], r["steps"], r["search"], r["density"], r["forces"],
           r["integration"], r["output"], r["total"], r["particleStepsPerSecondPerCore"],
           r["corrections"], r["maxRSS"]/2**20))

by = {r["name"]: r for r in result["runs"]}
summary = {}
wet1 = [r for r in result["runs"] if r["name"].startswith("wet") and r["cores"] == 1
        and not r["name"].endswith("constantH")]
if wet1:
    rates = [r["particleStepsPerSecondPerCore"] for r in wet1]
    summary["wetRateFlatness"] = max(rates)/min(rates) - 1
    print("\nWet dam, 1 thread: particle-steps/s per core " + ", ".join(
        "%.3g (N = %d)" % (r["particleStepsPerSecondPerCore"], r["particles"]) for r in wet1)
        + "; cost per particle-step varies by %.0f%% over the sizes" % (100*summary["wetRateFlatness"]))
for r in wet1:
    base = r["name"]
    c = by.get(base + "-constantH")
    p = by.get(base.rsplit("-", 1)[0] + "-%d" % cores)
    if c:
        r["variableOverConstant"] = r["total"]/c["total"]
    if p:
        r["speedup"] = r["total"]/p["total"]
    print("  %s: variable-h step / constant-h step %.2f; speed-up on %d cores %.2f"
          % (base, r.get("variableOverConstant", float("nan")), cores, r.get("speedup", float("nan"))))
big = [r for r in wet1 if r["particles"] > 1e5]
small = [r for r in wet1 if r["particles"] < 1e5]
if len(wet1) >= 2:
    a, b = wet1[0], wet1[-1]
    slope = (b["maxRSS"] - a["maxRSS"])/(b["particles"] - a["particles"])
    summary["bytesPerAddedParticle"] = slope
    print("  memory: %.0f bytes per added particle (RSS from N = %d to %d); the model's own count %.0f bytes/particle"
          % (slope, a["particles"], b["particles"], b["modelBytesPerParticle"]))
for t in (1, cores):
    d = by.get("dry-4e4-%d" % t)
    if d and len(d["blocks"]) >= 2:
        first, last = d["blocks"][0], d["blocks"][-1]
        rate0 = d["particles"]/first["total"]/t
        rate1 = d["particles"]/last["total"]/t
        print("  dry dam (%d particles, %d thread%s): particle-steps/s per core %.3g in 0-0.1 s, %.3g in 0.5-0.6 s (%.0f%% change); NR corrections %.2f"
              % (d["particles"], t, "s" if t > 1 else "", rate0, rate1, 100*(rate1/rate0 - 1), d["corrections"]))
        d["rateFirstInterval"] = rate0
        d["rateLastInterval"] = rate1
# Ranks against threads: parallel efficiency = rate per core on R cores over
# the rate on one
for r in result["runs"]:
    if r["ranks"] > 1:
        size = r["name"].split("-")[1]
        one = by.get("wet-%s-1" % size)
        thr = by.get("wet-%s-%d" % (size, r["cores"]))
        eff = r["particleStepsPerSecondPerCore"]/one["particleStepsPerSecondPerCore"] if one else float("nan")
        r["parallelEfficiency"] = eff
        print("  %s: %d ranks x %d thread(s)%s: efficiency %.2f against 1 x 1%s; halo %.1f%% of the particles,"
              " %.0f halo particles and %.3g MB of fields sent per step"
              % (r["name"], r["ranks"], r["threads"],
                 " (on %d cores)" % cores if r["cores"] > cores else "", eff,
                 (", %d threads of 1 rank: %.2f" % (r["cores"], thr["particleStepsPerSecondPerCore"]/one["particleStepsPerSecondPerCore"])) if thr and one else "",
                 100*r.get("haloFraction", float("nan")), r.get("haloSentPerStep", float("nan")),
                 r.get("haloBytesPerStep", float("nan"))/1e6))
for r in result["runs"]:
    if r["name"].startswith("okushiri") and "bed" in r:
        share = (r["bed"] + r["friction"] + r["openBoundaries"])/r["total"]
        summary["okushiriTerrainShare"] = share
        print("  %s (%d particles at the start, %d steps): a step %.3g s: search %.0f%%, density %.0f%%, forces %.0f%%,"
              " integration %.0f%%, output %.0f%%; of which the bed %.1f%%, the friction %.1f%%, the open boundary %.1f%%:"
              " %.1f%% together (issue 14: at most 15%%)"
              % (r["name"], r["particles"], r["steps"], r["total"],
                 *(100*r[k]/r["total"] for k in ("search", "density", "forces", "integration", "output",
                                                  "bed", "friction", "openBoundaries")), 100*share))
result["summary"] = summary
with open(os.path.join(out, "benchmark.json"), "w") as f:
    json.dump(result, f, indent=1)
print("\nwrote %s" % os.path.join(out, "benchmark.json"))
