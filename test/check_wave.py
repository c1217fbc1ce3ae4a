#!/usr/bin/python3
"""Elastic wave speeds: runs cases/elastic_wave.opts (a standing velocity mode in a periodic
solid) with the mode along x (longitudinal) and across (shear), on 2 ranks, and measures the
angular frequency from two successive zero crossings of the mode's amplitude
a(t) = sum U_k sin(2 pi x/lambda) / sum sin^2 (a damped cosine crosses zero at omega t = pi/2 + n pi
whatever its damping). Prints c = omega lambda / (2 pi) against c_l = sqrt(c0^2 + 4G/(3 rho0))
and c_s = sqrt(G/rho0), and exits 1 if either is off by more than TOLERANCE.
Usage: check_wave.py CSPH_EXE CASE OUTDIR TOLERANCE [extra csph options]"""
import glob
import math
import os
import sys

import h5py
import numpy as np

from casecheck import case_options, command_line, run

exe, case, out, tol, extra = command_line(__doc__)
opts = case_options(case)
rho0, c0 = float(opts["-csph_material_solid_rho0"]), float(opts["-csph_material_solid_c0"])
G = float(opts["-csph_material_solid_shear_modulus"])
A, lam = [float(v) for v in opts["-csph_body0_mode"].split(",")[:2]]
exact = {0: math.sqrt(c0 * c0 + 4 * G / (3 * rho0)), 1: math.sqrt(G / rho0)}
bad = False
for comp, name in ((0, "longitudinal"), (1, "shear")):
    T = lam / exact[comp]
    od = f"{out}_{name}"
    r = run(exe, case, od, ["-csph_progress", "0", "-csph_body0_mode", f"{A},{lam},{comp}", "-csph_t_end", f"{0.9 * T}"] + extra)
    if r.returncode:
        sys.exit(f"run failed: {r.stderr[-600:]}")
    ts, amp = [], []
    for f in sorted(glob.glob(os.path.join(od, "snap_*.h5"))):
        with h5py.File(f) as h:
            s = np.sin(2 * np.pi * h["position"][:, 0] / lam)
            ts.append(float(h.attrs["time"]))
            amp.append((h["velocity"][:, comp] * s).sum() / (s * s).sum())
    ts, amp = np.array(ts), np.array(amp)
    k = np.nonzero(np.sign(amp[1:]) != np.sign(amp[:-1]))[0]
    if len(k) < 2:
        sys.exit(f"{name}: fewer than two zero crossings in {len(ts)} snapshots")
    cross = [ts[i] - amp[i] * (ts[i + 1] - ts[i]) / (amp[i + 1] - amp[i]) for i in k[:2]]
    c = lam / (2 * (cross[1] - cross[0]))  # half a period between crossings
    err = c / exact[comp] - 1
    bad |= abs(err) > tol
    print(f"{name}: c = {c:.5f} (exact {exact[comp]:.5f}, error {100 * err:+.2f} %, bound {100 * tol:.1f} %), "
          f"amplitude after 0.9 period {abs(amp[-1] / amp[0]):.3f} of its start")
sys.exit(1 if bad else 0)
