#!/usr/bin/python3
"""The table and peers.json of ./Allbench -peers: vhSPHFoam against DualSPHysics and PySPH.

Usage: peers.py OUT CORES PEERSDIR
OUT/peersRuns/manifest has one line per run, in the order they ran:
    PAIR CODE THREADS DIR
CODE is ours (a vhSPHFoam case folder), dsph (a DualSPHysics out folder with
Run.out) or pysph (a folder with log.pysph); each DIR has load1, the 1-minute
load average just before the run.  Rates are particle-steps per second per
core (per thread):
    ours: particles / (wall-clock s per step, all parts: neighbour search,
          density with its Newton-Raphson, forces with the walls, integration,
          output) / threads, as in ./Allbench's table (benchmarks/report.py);
    dsph: particles x steps / "Simulation Runtime" (its time-stepping loop) / threads,
          particles as "Particles of simulation (initial)" (fluid and boundary);
    pysph: particles x steps / wall-clock s of Application.solve() / threads.
"""
import json
import os
import platform
import re
import subprocess
import sys
import time

out, cores, peersDir = sys.argv[1], int(sys.argv[2]), sys.argv[3]
runs = os.path.join(out, "peersRuns")

# the same line as benchmarks/report.py reads
TIMING = re.compile(
    r"^Timing of (\d+) steps since the last write \(wall-clock s per step\): search (\S+), "
    r"density (\S+), forces (\S+), integration (\S+), output (\S+); total (\S+); "
    r"particle-steps/s (\S+); Newton-Raphson corrections per particle-step (\S+)", re.M)


def number(s):
    return float(s.replace(",", ""))


def ours(d, threads):
    log = open(os.path.join(d, "log.vhSPHFoam")).read()
    n = int(re.search(r"^Wrote (\d+) particles",
                      open(os.path.join(d, "log.sphSetParticles")).read(), re.M).group(1))
    steps, seconds, corrections = 0, 0.0, 0.0
    for m in TIMING.finditer(log):
        k = int(m.group(1))
        steps += k
        seconds += k*float(m.group(7))
        corrections += k*float(m.group(9))
    if not steps:
        raise RuntimeError("no timing lines in %s/log.vhSPHFoam" % d)
    return {"particles": n, "steps": steps, "seconds": seconds,
            "newtonRaphsonPerParticleStep": corrections/steps}


def dsph(d, threads):
    text = open(os.path.join(d, "Run.out")).read()
    if "Simulation finished" not in text:
        raise RuntimeError("DualSPHysics did not finish (%s/Run.out)" % d)

    def field(label):
        m = re.findall(r"^" + re.escape(label) + r"\.*: *([0-9.,eE+-]+)", text, re.M)
        if not m:
            raise RuntimeError("no '%s' in %s/Run.out" % (label, d))
        return number(m[-1])
    mode = re.findall(r'^RunMode="([^"]*)"', text, re.M)
    mode = mode[-1] if mode else ""
    ok = ("Threads:%d)" % threads) in mode or (threads == 1 and "Single core" in mode)
    if not ok:
        raise RuntimeError("DualSPHysics did not run with %d thread(s): RunMode=\"%s\" in %s/Run.out"
                           % (threads, mode, d))
    fluid = re.findall(r"^Total particles: [0-9,]+ \(bound=(\d+).*fluid=(\d+)\)", text, re.M)
    r = {"particles": int(field("Particles of simulation (initial)")),
         "steps": int(field("Steps of simulation")),
         "seconds": field("Simulation Runtime"), "runMode": mode}
    if fluid:
        r["boundaryParticles"], r["fluidParticles"] = int(fluid[-1][0]), int(fluid[-1][1])
    return r


def pysph(d, threads):
    text = open(os.path.join(d, "log.pysph")).read()
    m = re.findall(r"^pysph: particles (\d+) steps (\d+) solveSeconds (\S+) setupSeconds (\S+) threads (-?\d+)",
                   text, re.M)
    if not m:
        raise RuntimeError("no result line in %s/log.pysph" % d)
    n, steps, solve, setUp, t = m[-1]
    if int(t) != threads:
        raise RuntimeError("PySPH ran with %s thread(s), asked for %d (%s/log.pysph)" % (t, threads, d))
    return {"particles": int(n), "steps": int(steps), "seconds": float(solve), "setupSeconds": float(setUp)}


read = {"ours": ours, "dsph": dsph, "pysph": pysph}
codeName = {"ours": "vhSPHFoam", "dsph": "DualSPHysics", "pysph": "PySPH"}
runList, pairs = [], {}
for line in open(os.path.join(runs, "manifest")):
    if not line.strip():
        continue
    pair, code, threads, d = line.split()
    threads = int(threads)
    r = {"pair": pair, "code": codeName[code], "threads": threads, "folder": os.path.basename(d)}
    r.update(read[code](d, threads))
    r["load1"] = float(open(os.path.join(d, "load1")).read().split()[0])
    r["particleStepsPerSecondPerCore"] = r["particles"]*r["steps"]/r["seconds"]/threads
    runList.append(r)
    pairs.setdefault(pair, {})["ours" if code == "ours" else "theirs"] = r

caseName = {"wet": "wet circular dam / DualSPHysics 2-D dam break",
            "dry": "dry circular dam / PySPH SWE cylindrical dam break"}
table = []
for pair, p in pairs.items():
    if "ours" not in p or "theirs" not in p:
        continue
    a, b = p["ours"], p["theirs"]
    table.append({"pair": pair, "case": caseName.get(pair.split("-")[0], pair), "peer": b["code"],
                  "threads": a["threads"], "oursParticles": a["particles"], "theirParticles": b["particles"],
                  "ours": a["particleStepsPerSecondPerCore"], "theirs": b["particleStepsPerSecondPerCore"],
                  "ratio": a["particleStepsPerSecondPerCore"]/b["particleStepsPerSecondPerCore"],
                  "oursLoad1": a["load1"], "theirLoad1": b["load1"]})

print()
print("%-4s %-13s %8s %8s %3s | %12s %12s %8s | %6s %6s | %6s %6s" %
      ("case", "peer", "N ours", "N theirs", "thr", "ours", "theirs", "ours/th.",
       "load1", "load1", "s", "s"))
print("%-4s %-13s %8s %8s %3s | %12s %12s %8s | %6s %6s | %6s %6s" %
      ("", "", "", "", "", "p-steps/s/c", "p-steps/s/c", "", "ours", "theirs", "ours", "theirs"))
for t in table:
    a, b = pairs[t["pair"]]["ours"], pairs[t["pair"]]["theirs"]
    print("%-4s %-13s %8d %8d %3d | %12.3e %12.3e %8.2f | %6.2f %6.2f | %6.1f %6.1f" %
          (t["pair"].split("-")[0], t["peer"], t["oursParticles"], t["theirParticles"], t["threads"],
           t["ours"], t["theirs"], t["ratio"], t["oursLoad1"], t["theirLoad1"], a["seconds"], b["seconds"]))
print("\nruns in the order they ran (load1: the 1-minute load average just before each):")
for r in runList:
    print("  %-14s %-12s %7d particles %2d thread(s) %6d steps %8.2f s  %.3e p-steps/s/core  load1 %.2f"
          % (r["folder"], r["code"], r["particles"], r["threads"], r["steps"], r["seconds"],
             r["particleStepsPerSecondPerCore"], r["load1"]))

result = {"date": time.strftime("%Y-%m-%d %H:%M %Z"), "cores": cores,
          "cpu": subprocess.run(["sh", "-c", "grep -m1 'model name' /proc/cpuinfo | cut -d: -f2"],
                                capture_output=True, text=True).stdout.strip(),
          "kernel": platform.release(), "host": platform.node(), "peersDir": os.path.abspath(peersDir),
          "definition": "particle-steps per second per core = particles x steps / timed seconds / threads; "
                        "vhSPHFoam: whole steps (search, density with Newton-Raphson, forces with walls, "
                        "integration, output); DualSPHysics: Simulation Runtime of Run.out; PySPH: solve()",
          "pairs": table, "runs": runList}
with open(os.path.join(out, "peers.json"), "w") as f:
    json.dump(result, f, indent=1)
print("\nwrote %s" % os.path.join(out, "peers.json"))
