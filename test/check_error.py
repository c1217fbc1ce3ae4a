#!/usr/bin/python3
"""L1 error of a finished csph run against its reference must stay below the bound of its case.

Bounds: L1 of density at the committed case resolution dx = 0.0025 (2 ranks), for the default
variant (MUSCL + correction, harmonic, cubic kernel, eta = 1.35, two-shock impedance, the talk's strain
form with the volume relaxation, the fluid pairs' shear contact, dual energy; docs/method-notes.md 7e)
and for the first-order scheme (-csph_reconstruction none -csph_correction none). With these defaults
(2026-12-24) Sod converges: L1(rho) 3.68e-3, 1.98e-3, 1.14e-3, 6.89e-4 at dx 0.005 ... 0.000625 planar
(ctest order_sod_*); before them (split strain, free slip, eta = 1.2) it stopped falling below
dx = 0.0025 (2.49e-3 planar, 1.87e-3 cylindrical at the committed dx, first order 1.27e-2 and
1.37e-2): the lattice's shear mode grew from round-off and mixed the contact (docs/method-notes.md
7d), so the error moved with round-off-level changes of the code. The bounds are the measured
values plus 15 %, each failing on a regression larger than the change between neighbouring
resolutions.
"""
import os
import subprocess
import sys

BOUNDS = {  # (case, variant): (measured L1(rho) at the committed resolution, bound)
    ("sod_planar", "default"): (1.978e-3, 2.27e-3),
    ("sod_cylindrical", "default"): (1.756e-3, 2.02e-3),
    ("sod_planar", "first-order"): (9.261e-3, 1.065e-2),
    ("sod_cylindrical", "first-order"): (1.315e-2, 1.51e-2),
    # the 3-D Sod strip (issue 14: csph3d, dx = 0.01, a periodic 6 x 6-particle cross-section):
    # 6.05e-3 at dx = 0.01 (9.36e-3 with the former defaults, whose lattice instability behind the
    # contact, velocity noise +-0.2 at dx 0.005, was stronger than in 2-D). Bound: the measured value
    # plus 15 %, as above
    ("sod_3d", "default"): (6.048e-3, 6.96e-3),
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
