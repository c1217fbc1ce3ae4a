#!/usr/bin/python3
"""Formal order of MUSCL + correction (the default variant) on the smooth acoustic wave: two
resolutions, the observed order of L1(rho) must be at least 1.8. Measured by
scripts/convergence acoustic_wave (docs/results.md): 1.85, 1.90, 2.07 between dx = 0.04, 0.02,
0.01, 0.005, so 1.8 fails on any loss of second order but not on the scatter of the series.
Usage: check_order.py CSPH_EXE OUTDIR"""
import os
import subprocess
import sys
import math

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
if len(sys.argv) != 3:
    sys.exit(__doc__)
exe, out = sys.argv[1], sys.argv[2]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
l1 = {}
for dx in (0.02, 0.01):
    d = os.path.join(out, f"dx{dx}")
    # the strip keeps 8 particles across (y periodic), as scripts/convergence does
    cmd = ["mpiexec", "-n", "2", exe, "-options_file", os.path.join(root, "cases", "acoustic_wave.opts"), "-csph_dx", str(dx),
           "-csph_domain", f"0,1,0,{8 * dx}", "-csph_body0_box", f"0,1,0,{8 * dx}", "-csph_snapshots", "1",
           "-csph_output", d, "-csph_progress", "0"]
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
    res = subprocess.run(["/usr/bin/python3", os.path.join(root, "scripts", "csph_error"), d, "--csv"], capture_output=True, text=True, check=True)
    header, row = res.stdout.strip().splitlines()[-2:]
    l1[dx] = float(dict(zip(header.split(","), row.split(",")))["L1_rho"])
order = math.log(l1[0.02] / l1[0.01]) / math.log(2)
print(f"acoustic wave, MUSCL + correction: L1(rho) {l1[0.02]:.3e} (dx 0.02), {l1[0.01]:.3e} (dx 0.01), observed order {order:.2f} (bound 1.8)")
sys.exit(0 if order >= 1.8 else 1)
