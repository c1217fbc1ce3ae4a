#!/usr/bin/python3
"""Two symmetry planes make a quarter of a body the whole body (issue 14): the Taylor bar of
cases/taylor_4340_3d.opts as a quarter (symmetry planes x = 0, y = 0) and as the whole cylinder,
same lattice (R = 5 dx), to 2 us on 2 ranks. The quarter's particles must match the whole
cylinder's in the quadrant x, y > 0 to round-off: positions within 1e-12 of the bar's length,
velocities within 1e-9 of the impact speed, plastic strain within 1e-9 (measured at dx 0.254 mm,
11 us: 1.8e-17 m, 4.5e-12 m/s, 7.8e-15). Usage: check_symmetry.py CSPH_EXE CASE OUTDIR"""
import glob
import os
import subprocess
import sys

import h5py
import numpy as np

if len(sys.argv) != 4:
    sys.exit(__doc__)
exe, case, out = sys.argv[1:]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
R, L0, dx = 3.81e-3, 8.1e-3, 7.62e-4
common = ["mpiexec", "-n", "2", exe, "-options_file", case, "-csph_dx", str(dx), "-csph_t_end", "2e-6",
          "-csph_snapshots", "1", "-csph_progress", "0"]
whole = ["-csph_body0_box", f"{-R},{R},{-R},{R},0,{L0}", "-csph_bc_xlo", "none", "-csph_bc_ylo", "none",
         "-csph_domain", "-0.012,0.012,-0.012,0.012,0,0.0085"]
for name, extra in (("quarter", []), ("whole", whole)):
    subprocess.run(common + ["-csph_output", os.path.join(out, name)] + extra, check=True, env=env,
                   stdout=subprocess.DEVNULL)
snap = {n: h5py.File(sorted(glob.glob(os.path.join(out, n, "snap_*.h5")))[-1]) for n in ("quarter", "whole")}
q, w = snap["quarter"], snap["whole"]
xw = w["position"][()]
sel = (xw[:, 0] > 0) & (xw[:, 1] > 0)
if sel.sum() != len(q["position"]):
    sys.exit(f"the quadrant of the whole bar has {sel.sum()} particles, the quarter {len(q['position'])}")
# match the particles by position (they moved less than dx/100 apart if the answer is right)
kq = np.lexsort(np.round(q["position"][()] / (0.01 * dx)).T)
kw = np.lexsort(np.round(xw[sel] / (0.01 * dx)).T)
dxp = np.abs(q["position"][()][kq] - xw[sel][kw]).max()
du = np.abs(q["velocity"][()][kq] - w["velocity"][()][sel][kw]).max()
dep = np.abs(q["plastic_strain"][()][kq] - w["plastic_strain"][()][sel][kw]).max()
print(f"quarter ({sel.sum()} particles) against the whole bar ({len(xw)}) at t = {q.attrs['time']:g}: largest "
      f"difference of position {dxp:.2e} m, velocity {du:.2e} m/s, plastic strain {dep:.2e}")
sys.exit(0 if dxp < 1e-12 * L0 and du < 1e-9 * 343 and dep < 1e-9 else 1)
