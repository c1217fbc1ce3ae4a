#!/usr/bin/python3
"""L1 error of a finished csph run against its reference must stay below the bound of its case.

Bounds: L1 of density at the committed case resolution dx = 0.0025 (2 ranks), for the default
variant (MUSCL + correction, harmonic, cubic kernel, eta = 1.2, two-shock impedance, split strain,
dual energy) and for the first-order scheme (-csph_reconstruction none -csph_correction none).
Measured at dx = 0.005, 0.0025, 0.00125 (docs/results.md, issue 11):
  sod_planar       default 3.92e-3, 2.36e-3, 3.43e-3   first order 1.39e-2, 1.27e-2, 1.55e-2
  sod_cylindrical  default 3.63e-3, 1.92e-3, 2.67e-3   first order 1.51e-2, 1.37e-2, 1.53e-2
The error does not fall below dx = 0.0025: a transverse instability of the compressed (and the
stretched) particle lattice behind the shock and the rarefaction grows from round-off and mixes
the contact (docs/method-notes.md 7d). Because that noise grows from round-off, the default
variant's error moves with round-off-level changes of the code: over four such changes (the
Newton tolerance, starting guess and early exit of the two-shock solver) it was 2.36e-3 to 2.49e-3 (planar)
and 1.87e-3 to 2.28e-3 (cylindrical). Its bound is the largest of those plus 15 %; the first-order
scheme (whose noise stays below 1e-3) has the measured value plus 15 %. Each fails on a
regression larger than the change between neighbouring resolutions.
"""
import os
import subprocess
import sys

BOUNDS = {  # (case, variant): (measured L1(rho) at the committed resolution, bound)
    ("sod_planar", "default"): (2.486e-3, 2.86e-3),
    ("sod_cylindrical", "default"): (1.872e-3, 2.62e-3),
    ("sod_planar", "first-order"): (1.274e-2, 1.47e-2),
    ("sod_cylindrical", "first-order"): (1.372e-2, 1.58e-2),
    # the 3-D Sod strip (issue 14: csph3d, dx = 0.01, a periodic 6 x 6-particle cross-section):
    # 9.36e-3 at dx = 0.01 and 8.92e-3 at 0.005; the lattice instability behind the contact
    # (velocity noise +-0.2 between x = 0.55 and 0.68 at 0.005) is stronger than in 2-D. Bound:
    # the measured value plus 15 %, as above
    ("sod_3d", "default"): (9.358e-3, 1.08e-2),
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
