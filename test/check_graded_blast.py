#!/usr/bin/python3
"""A blast across the graded lattice (issue 15, item 3): the reduced free-air blast of check_blast.py
(cases/blast_free_air.opts in a 1.2 m square, dx 18.75 mm) on the uniform lattice and on the graded one
(the same square lattice out to R0 = 0.6 m = 32 dx, square shells growing 1/32 each beyond, walls on the
edge of shell 55, 0.6 (33/32)^23 m), gauges on the 45-degree ray inside the core (R = 0.5 m) and past
R0 (R = 1 m, local spacing 1.18 dx). Checks that both finish, that the core gauge's peak is the same on
both (1e-3: nothing comes back from the seam) and that the outer gauge's peak on the graded lattice is
within TOLERANCE (relative) of the uniform one's (the issue's 5 %). Read with the Shepard sum: the nearest
particle's reading samples one particle as the front passes, and which one depends on where each lattice puts its
points (with the plane z = 0 a wall: nearest -0.07 %, Shepard -2.5 %; a plane of symmetry, as the case has since
2026-12-24: nearest -5.65 %, Shepard +0.04 %, the uniform lattice's own nearest reading moving 8 % between the two).
Usage: check_graded_blast.py CSPH_EXE CASE OUTDIR TOLERANCE [extra csph options]"""
import json
import math
import os
import sys

from casecheck import command_line
from casecheck import run as run_case

exe, case, out, tol, extra = command_line(__doc__)
edge = repr(0.6 * math.pow(1 + 1 / 32, 23))
common = ["-csph_dx", "0.01875", "-csph_gauges", "0.35355,0.35355,0.70711,0.70711", "-csph_t_end", "1.2e-3",
          "-csph_snapshots", "1", "-csph_progress", "0", "-csph_gauge_reading", "shepard"]
lattices = {"uniform": ["-csph_domain", "0,1.2,0,1.2", "-csph_body1_box", "0,1.2,0,1.2"],
            "graded": ["-csph_domain", f"0,{edge},0,{edge}", "-csph_body1_box", f"0,{edge},0,{edge}",
                       "-csph_body0_grade", "0,0,0.6", "-csph_body1_grade", "0,0,0.6"]}
res = {}
for name, opts in lattices.items():
    o = os.path.join(out, name)
    r = run_case(exe, case, o, common + opts + extra)
    if r.returncode:
        sys.exit(f"{name}: run failed: {r.stderr[-600:]}")
    res[name] = json.load(open(os.path.join(o, "run.json")))
u, g = res["uniform"], res["graded"]
core = g["gauges"][0]["peak_overpressure"] / u["gauges"][0]["peak_overpressure"] - 1
outer = g["gauges"][1]["peak_overpressure"] / u["gauges"][1]["peak_overpressure"] - 1
print(f"peaks graded / uniform - 1: core (R = 0.5 m) {core:+.2e}, past R0 (R = 1 m) {outer:+.2%}; particles "
      f"{g['particles']} / {u['particles']}, wall {g['wall_seconds']:.1f} / {u['wall_seconds']:.1f} s")
bad = [s for s, b in [("core", abs(core) > 1e-3), ("outer", abs(outer) > tol),
                      ("status", g["status"] != "finished" or u["status"] != "finished")] if b]
if bad:
    sys.exit("FAIL: " + ", ".join(bad))
