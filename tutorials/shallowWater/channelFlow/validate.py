#!/usr/bin/python3
"""channelFlow: the steady state of the inflow after 10 s, from the written
time directories (tests/scripts/openChannel.py): depth and velocity in
1 < x < 9 m against the inflow's 0.1 m and 2 m/s, the mass fluxes in and out
over 5-10 s against rho_w d u, and the account of the mass at every write.
Writes validation.json; exits non-zero when a bar is missed.

    validate.py [--width W] [CASE]      (2-D: the channel's width W; the
                                         fluxes are per width)"""
import json
import os
import subprocess
import sys

args = sys.argv[1:]
width = 1.0
if "--width" in args:
    k = args.index("--width")
    width = float(args[k + 1])
    del args[k:k + 2]
here = os.path.abspath(args[0]) if args else os.path.dirname(os.path.abspath(__file__))
top = os.environ.get("VHSPH_PROJECT_DIR",
                     os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
script = os.path.join(top, "tests", "scripts", "openChannel.py")
out = subprocess.run([sys.executable, script, here, "0.1", "2", "1", "9", "5"],
                     check=True, capture_output=True, text=True).stdout.split()
t, nf, ni = out[0], int(out[1]), int(out[2])
derr, uerr, account, fin, fout = map(float, out[3:8])
fin /= width
fout /= width
checks = {
    "depth error (max |d - d_b|/d_b, 1 < x < 9)": (derr, 1e-3),
    "velocity error (max |u - u_b|/u_b)": (uerr, 1e-3),
    "mass flux in / (rho_w d u) - 1": (abs(fin - 1), 5e-3),
    "mass flux out / (rho_w d u) - 1": (abs(fout - 1), 5e-3),
    "account (fluid - start - in + out)/(start + in)": (account, 1e-13),
}
ok = True
print("channelFlow at t = %s: %d fluid particles, %d in 1 < x < 9" % (t, nf, ni))
for name, (value, bar) in checks.items():
    good = value <= bar
    ok = ok and good
    print("    %-52s %.3e  (bar %.0e)  %s" % (name, value, bar, "PASS" if good else "FAIL"))
print("    fluxes in %.6f, out %.6f of rho_w d u" % (fin, fout))
with open(os.path.join(here, "validation.json"), "w") as f:
    json.dump({"time": t, "figures": {k: v for k, (v, b) in checks.items()},
               "bars": {k: b for k, (v, b) in checks.items()},
               "fluxIn": fin, "fluxOut": fout, "passed": ok}, f, indent=2)
sys.exit(0 if ok else 1)
