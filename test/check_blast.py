#!/usr/bin/python3
"""A short free-air TNT blast with one gauge (issue 15, item 7): cases/blast_free_air.opts reduced
to a 1.2 m square with the gauge at Z = 1 m/kg^(1/3) on the 45-degree ray, run on 2 ranks to t_end.
Checks that the run finishes, that run.json reports the gauge (peak overpressure, its time after the
arrival, a positive impulse) and that the peak incident overpressure is within TOLERANCE (relative)
of the Kingery-Bulmash fit at the gauge's Z (W = the charge's mass as the lattice holds it).
Usage: check_blast.py CSPH_EXE CASE OUTDIR TOLERANCE [extra csph options]"""
import json
import math
import os
import sys

import h5py

from casecheck import command_line
from casecheck import run as run_case

exe, case, out, tol, extra = command_line(__doc__)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from csph_ref import kingery_bulmash  # noqa: E402

reduced = ["-csph_domain", "0,1.2,0,1.2", "-csph_body1_box", "0,1.2,0,1.2", "-csph_dx", "0.01875", "-csph_gauges",
           "0.70711,0.70711", "-csph_t_end", "1.2e-3", "-csph_snapshots", "2", "-csph_progress", "0"]
r = run_case(exe, case, out, reduced + extra)
if r.returncode:
    sys.exit(f"run failed: {r.stderr[-600:]}")
run = json.load(open(os.path.join(out, "run.json")))
with h5py.File(os.path.join(out, "snap_0000.h5")) as f:
    W = 2 * f["mass"][:][f["material"][:] == 0].sum()
g = run["gauges"][0]
Z = math.hypot(*g["x"]) / W ** (1 / 3)
kb = kingery_bulmash(Z)
err = g["peak_overpressure"] / kb - 1
print(f"W {W:.4f} kg, Z {Z:.3f}: peak {g['peak_overpressure'] / 1e3:.1f} kPa against Kingery-Bulmash {kb / 1e3:.1f} "
      f"({err:+.1%}); arrival {g['arrival'] * 1e3:.3f} ms, peak at {g['t_peak'] * 1e3:.3f} ms, positive impulse "
      f"{g['positive_impulse']:.1f} Pa s; {run['particles']} particles, {run['steps']} steps, {run['wall_seconds']:.1f} s")
bad = [s for s, b in [("peak", abs(err) > tol), ("arrival", not 0 < g["arrival"] <= g["t_peak"]),
                      ("impulse", not g["positive_impulse"] > 0), ("status", run["status"] != "finished")] if b]
if bad:
    sys.exit("FAIL: " + ", ".join(bad))
