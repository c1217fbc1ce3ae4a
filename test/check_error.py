#!/usr/bin/python3
"""L1 error of a finished csph run against its reference must stay below the bound of its case.

Bounds (L1 of density, first-order CSPH, harmonic, cubic kernel, eta = 1.2, committed case
resolution dx = 0.0025): measured values and the convergence they come from are in
docs/results.md. The first-order scheme's error on these cases is dominated by the shock-jump
deficit of the continuity equation (docs/method-notes.md), which barely falls with resolution
(sod_planar: 2.82e-2, 2.17e-2, 2.09e-2 at dx = 0.005, 0.0025, 0.00125;
sod_cylindrical: 2.96e-2, 2.10e-2, 2.00e-2), so the bound is the
measured value plus 15 %: it fails on any regression larger than the resolution trend itself.
"""
import os
import subprocess
import sys

BOUNDS = {  # (case, variant): (measured L1(rho) at the committed resolution, bound)
    ("sod_planar", "default"): (3.050e-3, 3.51e-3),
    ("sod_cylindrical", "default"): (3.184e-3, 3.66e-3),
    ("sod_planar", "first-order"): (2.170e-2, 2.50e-2),
    ("sod_cylindrical", "first-order"): (2.102e-2, 2.42e-2),
}

out = sys.argv[1]
variant = sys.argv[2] if len(sys.argv) > 2 else "default"
here = os.path.dirname(os.path.abspath(__file__))
res = subprocess.run(["/usr/bin/python3", os.path.join(here, "..", "scripts", "csph_error"), out, "--csv"],
                     capture_output=True, text=True)
if res.returncode:
    print(res.stdout, res.stderr)
    sys.exit(1)
header, row = res.stdout.strip().splitlines()[-2:]
rec = dict(zip(header.split(","), row.split(",")))
case = rec["case"]
measured, bound = BOUNDS[(case, variant)]
l1 = float(rec["L1_rho"])
print(f"{case} ({variant}): L1(rho) = {l1:.4e} (measured {measured:.3e}, bound {bound:.3e}), L1(u) = {float(rec['L1_u']):.3e}, "
      f"L1(p) = {float(rec['L1_p']):.3e}, wall {rec['wall_seconds']} s")
sys.exit(0 if l1 < bound else 1)
