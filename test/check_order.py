#!/usr/bin/python3
"""Observed order of L1(rho) of the default variant between two resolutions of a strip case (the
y extent 8 particle spacings, periodic, as scripts/convergence runs it), on 2 ranks.
Usage: check_order.py CSPH_EXE OUTDIR CASE DX1,DX2 MIN_ORDER MAX_L1 [csph options]
Fails if the order is below MIN_ORDER or the L1(rho) at DX2 above MAX_L1 (inf: no bound). The
bounds and the measurements they come from are at each call in test/CMakeLists.txt."""
import math
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
if len(sys.argv) < 7:
    sys.exit(__doc__)
exe, out, case = sys.argv[1:4]
dxs = [float(v) for v in sys.argv[4].split(",")]
min_order, max_l1, extra = float(sys.argv[5]), float(sys.argv[6]), sys.argv[7:]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
opts = os.path.join(root, "cases", case + ".opts")
text = open(opts).read()
x0, x1 = re.search(r"-csph_domain\s+([^,\s]+),([^,\s]+),", text).groups()
boxes = {k: b.split(",") for k, b in re.findall(r"-csph_body(\d+)_box\s+(\S+)", text)}
l1 = {}
for dx in dxs:
    d = os.path.join(out, f"dx{dx}")
    W = 8 * dx
    cmd = ["mpiexec", "-n", "2", exe, "-options_file", opts, "-csph_dx", str(dx), "-csph_domain", f"{x0},{x1},0,{W}",
           "-csph_snapshots", "1", "-csph_output", d, "-csph_progress", "0"] + extra
    for k, b in boxes.items():
        cmd += [f"-csph_body{k}_box", f"{b[0]},{b[1]},0,{W}"]
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
    res = subprocess.run(["/usr/bin/python3", os.path.join(root, "scripts", "csph_error"), d, "--csv"], capture_output=True,
                         text=True, check=True)
    header, row = res.stdout.strip().splitlines()[-2:]
    l1[dx] = float(dict(zip(header.split(","), row.split(",")))["L1_rho"])
order = math.log(l1[dxs[0]] / l1[dxs[1]]) / math.log(dxs[0] / dxs[1])
print(f"{case} {' '.join(extra)}: L1(rho) {l1[dxs[0]]:.3e} (dx {dxs[0]:g}), {l1[dxs[1]]:.3e} (dx {dxs[1]:g}), observed order "
      f"{order:.2f} (bound {min_order}); L1 bound at dx {dxs[1]:g}: {max_l1:g}")
sys.exit(0 if order >= min_order and l1[dxs[1]] <= max_l1 else 1)
