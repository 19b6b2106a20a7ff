#!/usr/bin/env python3
"""The energy budget of a vhSPHFoam log: the "Totals at time" blocks.

Usage: energyBudget.py LOG BAR [NAME]

Checks, with a dissipation on: the dissipated energy never decreases and is
never negative (a dissipation only removes energy: a sign error in it shows
here); the mechanical energy (kinetic + internal + potential + wall contact)
never rises above its start by more than BAR; and the budget closes, the
largest |relative change| of energy + dissipated below BAR.  Prints one
PASS/FAIL line and exits 0/1.
"""
import re, sys

log, bar = sys.argv[1], float(sys.argv[2])
name = sys.argv[3] if len(sys.argv) > 3 else "energy budget"
times, dissipated, total, change = [], [], [], []
t = None
for line in open(log, errors="replace"):
    m = re.match(r"Totals at time (\S+)", line)
    if m:
        t = float(m.group(1)); times.append(t); continue
    m = re.match(r"\s+dissipated energy\s+(\S+)", line)
    if m and t is not None:
        dissipated.append(float(m.group(1))); continue
    m = re.match(r"\s+energy \+ dissipated\s+(\S+) \(relative change (\S+)\)", line)
    if m and t is not None:
        total.append(float(m.group(1))); change.append(float(m.group(2)))
n = min(len(times), len(dissipated), len(total))
if n < 2:
    print("FAIL %s: fewer" % name + " than two totals in %s" % log)
    sys.exit(1)
mechanical = [total[k] - dissipated[k] for k in range(n)]
e0 = abs(mechanical[0]) or 1.0
rises = max((mechanical[k] - mechanical[0])/e0 for k in range(n))
decreases = min(dissipated[k + 1] - dissipated[k] for k in range(n - 1))
worst = max(abs(c) for c in change[:n])
ok = decreases >= 0 and min(dissipated[:n]) >= 0 and rises <= bar and worst <= bar
print("%s %s: energy budget over %d writes: dissipated energy %s (smallest increase %.3e), "
      "mechanical energy rises at most %.3e of its start, budget closes to %.3e (bar %g)"
      % ("PASS" if ok else "FAIL", name, n, "never decreases" if decreases >= 0 else "DECREASES",
         decreases, rises, worst, bar))
sys.exit(0 if ok else 1)
