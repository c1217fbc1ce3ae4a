#!/usr/bin/python3
"""Acoustic transmission and reflection at a steel | PMMA interface (cases/interface_steel_pmma.opts):
runs the case on 2 ranks and, at t_end, integrates U_x over the transmitted pulse (x > interface)
and over the reflected one (between the interface and the left-going half), against the
incident half-pulse's integral A w sqrt(pi) / 2. The transmitted pulse is shorter by c2/c1, so
T = int U_T dx / (int U_I dx c2/c1) and R = int U_R dx / int U_I dx (integrals are what the
scheme's dissipation leaves alone; the peaks are printed too). Exact, from the case's materials:
Z = rho0 c_l, c_l^2 = c0^2 + 4G/(3 rho0), T = 2 Z1/(Z1 + Z2), R = (Z1 - Z2)/(Z1 + Z2).
Exits 1 if either is off by more than TOLERANCE (relative).
Usage: check_interface.py CSPH_EXE CASE OUTDIR TOLERANCE [extra csph options]"""
import glob
import math
import os
import sys

import h5py
import numpy as np

from casecheck import case_options, command_line, run

exe, case, out, tol, extra = command_line(__doc__)
r = run(exe, case, out, ["-csph_progress", "0"] + extra)
if r.returncode:
    sys.exit(f"run failed: {r.stderr[-600:]}")
o = case_options(case)
Z, c = [], []
for m in o["-csph_materials"].split(","):
    rho0, c0 = float(o[f"-csph_material_{m}_rho0"]), float(o[f"-csph_material_{m}_c0"])
    cl = math.sqrt(c0 * c0 + 4 * float(o[f"-csph_material_{m}_shear_modulus"]) / (3 * rho0))
    Z.append(rho0 * cl)
    c.append(cl)
T, R = 2 * Z[0] / (Z[0] + Z[1]), (Z[0] - Z[1]) / (Z[0] + Z[1])
A, x0, w, _ = [float(v) for v in o["-csph_body0_pulse"].split(",")]
xi = float(o["-csph_body1_box"].split(",")[0])
dx = float(o["-csph_dx"])
with h5py.File(sorted(glob.glob(os.path.join(out, "snap_*.h5")))[-1]) as f:
    x, u, y = f["position"][:, 0], f["velocity"][:, 0], f["position"][:, 1]
row = np.abs(y - y.min()) < 0.01 * dx  # one lattice row: each particle stands for dx of it
xs, us = x[row], u[row]
inc = 0.5 * A * w * math.sqrt(math.pi)
tr = us[xs > xi].sum() * dx / (inc * c[1] / c[0])
rf = us[(xs > x0 - 0.5 * (xi - x0)) & (xs < xi)].sum() * dx / inc
bad = False
for name, got, exact, peak in (("transmitted", tr, T, us[xs > xi].max()),
                               ("reflected", rf, R, us[(xs > x0 - 0.5 * (xi - x0)) & (xs < xi)].max())):
    err = got / exact - 1
    bad |= abs(err) > tol
    print(f"{name}: {got:.4f} (exact {exact:.4f}, error {100 * err:+.2f} %, bound {100 * tol:.1f} %); peak velocity "
          f"{peak:.4f} against {0.5 * A * exact:.4f}")
sys.exit(1 if bad else 0)
