#!/usr/bin/python3
"""The strained lattice's shear mode behind a Sod shock (docs/method-notes.md 7d): planar Sod at
spacing DX (a strip 8 spacings high, as scripts/convergence runs it) to t = 0.2 on 2 ranks, without and
with -csph_gas_shear (the fluid pairs' tangential
contact problem). Prints, for each, the standard deviation of the transverse velocity u_y (zero by
symmetry) over the shocked light gas between contact + 0.01 and shock - 0.01 and L1(rho) against
the exact solution; exits 1 unless the shear contact keeps u_y below UY_MAX while the free-slip
run's u_y exceeds UY_MIN (so the test sees the instability it cures) and L1(rho) with it stays
below L1_MAX.
Usage: check_shear.py CSPH_EXE CASE OUTDIR DX SHEAR UY_MIN UY_MAX L1_MAX"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from csph_ref import transverse_noise  # noqa: E402

if len(sys.argv) < 9:
    sys.exit(__doc__)
exe, case, out, dx, shear = sys.argv[1:6]
uy_min, uy_max, l1_max = (float(v) for v in sys.argv[6:9])
W = 8 * float(dx)
strip = ["-csph_dx", dx, "-csph_domain", f"0,1,0,{W}", "-csph_body0_box", f"0,0.5,0,{W}", "-csph_body1_box", f"0.5,1,0,{W}"]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
here = os.path.dirname(os.path.abspath(__file__))
res = {}
for k in ["0", shear]:
    o = os.path.join(out, f"shear_{k}")
    r = subprocess.run(["mpiexec", "-n", "2", exe, "-options_file", case, "-csph_output", o, "-csph_progress", "0",
                        "-csph_snapshots", "1", "-csph_gas_shear", k] + strip, env=env, capture_output=True,
                       text=True)
    if r.returncode:
        sys.exit(f"run failed: {r.stderr[-600:]}")
    _, uy, count = transverse_noise(o)[-1]
    e = subprocess.run([sys.executable, os.path.join(here, "..", "scripts", "csph_error"), o], capture_output=True,
                       text=True).stdout
    m = re.search(r"L1\(rho\)=([0-9.e+-]+)", e)
    res[k] = (uy, float(m.group(1)) if m else float("nan"))
    print(f"-csph_gas_shear {k}: u_y std {uy:.3e} over {count} particles, L1(rho) {res[k][1]:.3e}")
ok = res["0"][0] > uy_min and res[shear][0] < uy_max and res[shear][1] < l1_max
print(f"bounds: free slip u_y > {uy_min:g}, shear u_y < {uy_max:g}, L1(rho) < {l1_max:g}: {'ok' if ok else 'FAILED'}")
sys.exit(0 if ok else 1)
