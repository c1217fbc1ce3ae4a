#!/usr/bin/python3
"""Conservation over a whole run: runs CASE on 2 ranks with the extra options and checks the
largest drifts of diagnostics.csv (d_momentum_y relative to sqrt(2 M E0), d_energy relative to
E0) against the bounds; with --expect-drift the energy drift must instead exceed the bound (a
scheme that does not conserve, reported so the check can be seen to fail).
Usage: check_conservation.py CSPH_EXE CASE OUTDIR MOMENTUM_BOUND ENERGY_BOUND [--expect-drift] [csph options]"""
import csv
import os
import subprocess
import sys

if len(sys.argv) < 6:
    sys.exit(__doc__)
exe, case, out, mb, eb = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5])
extra = sys.argv[6:]
expect = "--expect-drift" in extra
extra = [x for x in extra if x != "--expect-drift"]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
r = subprocess.run(["mpiexec", "-n", "2", exe, "-options_file", case, "-csph_output", out, "-csph_progress", "0"] + extra,
                   env=env, capture_output=True, text=True)
if r.returncode:
    sys.exit(f"run failed: {r.stderr[-600:]}")
d = list(csv.DictReader(l for l in open(os.path.join(out, "diagnostics.csv")) if not l.startswith("#")))
dm = max(abs(float(q["d_momentum_y"])) for q in d)
de = max(abs(float(q["d_energy"])) for q in d)
print(f"{os.path.basename(case)} {' '.join(extra)}: {len(d)} rows, max |d momentum_y| {dm:.2e} (bound {mb:g}), "
      f"max |d energy| {de:.2e} ({'must exceed' if expect else 'bound'} {eb:g})")
ok = de > eb if expect else (dm <= mb and de <= eb)
sys.exit(0 if ok else 1)
