#!/usr/bin/python3
"""Density behind a strong shock: the mean density of the particles between 0.3 and 0.8 of the
exact shock position (Noh: the shock leaves the wall or the axis at D = (gamma - 1) u0 / 2)
against the exact rho2 = rho0 ((gamma + 1)/(gamma - 1))^j, on 2 ranks.
Usage: check_plateau.py CSPH_EXE CASE OUTDIR TOLERANCE [extra csph options]
Prints the mean density, its error, the pressure, and exits 1 if |rho/rho2 - 1| > TOLERANCE."""
import glob
import os
import subprocess
import sys

import h5py
import numpy as np

if len(sys.argv) < 5:
    sys.exit(__doc__)
exe, case, out, tol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
r = subprocess.run(["mpiexec", "-n", "2", exe, "-options_file", case, "-csph_output", out, "-csph_progress", "0",
                    "-csph_snapshots", "1"] + sys.argv[5:], env=env, capture_output=True, text=True)
if r.returncode:
    sys.exit(f"run failed: {r.stderr[-600:]}")
ref = [l.split()[1] for l in open(case) if l.startswith("-csph_reference")][0]
prm = dict(kv.split("=") for kv in ref.split(":")[1].split(","))
g, j, u0, rho0 = float(prm["gamma"]), int(prm.get("j", 2)), float(prm.get("u0", 1)), float(prm.get("rho0", 1))
rho2, p2 = rho0 * ((g + 1) / (g - 1)) ** j, 0.5 * (g - 1) * rho0 * ((g + 1) / (g - 1)) ** j * u0 ** 2
with h5py.File(sorted(glob.glob(os.path.join(out, "snap_*.h5")))[-1]) as f:
    t, x, rho, p = float(f.attrs["time"]), f["position"][:, 0], f["density"][()], f["pressure"][()]
rs = 0.5 * (g - 1) * u0 * t
sel = (x > 0.3 * rs) & (x < 0.8 * rs)
err = rho[sel].mean() / rho2 - 1
print(f"{os.path.basename(case)} {' '.join(sys.argv[5:])}: mean density {rho[sel].mean():.4f} over {sel.sum()} particles "
      f"(exact {rho2:g}, error {100 * err:+.2f} %, bound {100 * tol:.1f} %), pressure {p[sel].mean():.4f} (exact {p2:.4f})")
sys.exit(0 if abs(err) <= tol else 1)
