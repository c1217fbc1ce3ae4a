#!/usr/bin/python3
"""The 3-D build (csph3d: the same sources with CSPH_DIM = 3): a uniform gas at rest in a box
with periodic x, y and walls in z stays at rest, MUSCL + correction, 2 ranks: every velocity
below 1e-12 (round-off of the pair sums; measured 1.4e-15 on 1 rank) and the density exact to
1e-12. Usage: check_3d.py CSPH3D_EXE OUTDIR"""
import glob
import os
import subprocess
import sys

import h5py
import numpy as np

if len(sys.argv) != 3:
    sys.exit(__doc__)
exe, out = sys.argv[1], sys.argv[2]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
cmd = ["mpiexec", "-n", "2", exe, "-csph_materials", "gas", "-csph_dx", "0.1", "-csph_domain", "0,1,0,1,0,1",
       "-csph_bc_xlo", "periodic", "-csph_bc_xhi", "periodic", "-csph_bc_ylo", "periodic", "-csph_bc_yhi", "periodic",
       "-csph_bc_zlo", "wall", "-csph_bc_zhi", "wall", "-csph_nbodies", "1", "-csph_body0_box", "0,1,0,1,0,1",
       "-csph_body0_rho", "1", "-csph_body0_p", "1", "-csph_t_end", "0.05", "-csph_output", out, "-csph_progress", "0"]
subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
with h5py.File(sorted(glob.glob(os.path.join(out, "snap_*.h5")))[-1]) as f:
    umax, drho = np.abs(f["velocity"][:]).max(), np.abs(f["density"][:] - 1).max()
    shape = f["position"].shape
print(f"3-D uniform box, {shape[0]} particles ({shape[1]} coordinates): max |U| = {umax:.2e}, max |rho - 1| = {drho:.2e}")
sys.exit(0 if shape[1] == 3 and umax < 1e-12 and drho < 1e-12 else 1)
