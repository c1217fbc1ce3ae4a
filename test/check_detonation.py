#!/usr/bin/python3
"""The piston-supported planar detonation (cases/detonation_planar.opts): the charge moves at -u_CJ
onto a wall and burns from it, so between the wall and the front the products are the CJ state at
rest: P_CJ, rho_CJ = rho0 D / (D - u_CJ), u = 0, and the front is at x_f = (D - u_CJ) t. Runs the
case on 2 ranks with a gauge in the plateau and checks, at t_end: the mean pressure and density over
0.2-0.8 x_f against P_CJ and rho_CJ, the largest deviation there, the front (where P crosses P_CJ/2)
against x_f, the burn fraction (1 behind the front, below 1e-3 from 3 dx ahead of it) and the gauge's last reading.
Exits 1 if the plateau is off by more than TOLERANCE (relative) or the front by more than 2 dx.
With -csph_body0_velocity 0,0 among the extra options the charge is at rest on the wall instead (the
unsupported CJ detonation): the Taylor rarefaction behind the front ends in a plateau at the wall at
rest, whose state follows from the CJ point along its isentrope (de = P drho / rho^2) where the
Riemann invariant int c drho / rho has taken up u_CJ; checked: the mean pressure over 0-0.3 x_f
against it, and the peak pressure against P_CJ (printed, not asserted: it converges slowly).
Usage: check_detonation.py CSPH_EXE CASE OUTDIR TOLERANCE [extra csph options]"""
import glob
import json
import os
import sys

import h5py
import numpy as np

from casecheck import case_options, command_line, run

exe, case, out, tol, extra = command_line(__doc__)
o = case_options(case, extra)
dx = float(o["-csph_dx"])
rho0, D, Pcj = 1630.0, 6930.0, 21e9  # the case's TNT (JWL defaults): Dobratz & Crawford
ucj = Pcj / (rho0 * D)
rhocj = rho0 * D / (D - ucj)
xg = 0.005
free = float(o["-csph_body0_velocity"].split(",")[0]) == 0.0
A, B, R1, R2, w = 3.7121e11, 3.231e9, 4.15, 0.95, 0.30


def jwl(r, e):
    V = rho0 / r
    return A * (1 - w / (R1 * V)) * np.exp(-R1 * V) + B * (1 - w / (R2 * V)) * np.exp(-R2 * V) + w * r * e


def sound(r, e):
    h = 1e-6 * r
    return np.sqrt((jwl(r + h, e) - jwl(r - h, e)) / (2 * h) + jwl(r, e) / r**2 * w * r)


def wall_plateau():
    """down the isentrope from the CJ point until int c drho / rho = u_CJ (midpoint rule, 1e5 steps)"""
    r, e, J = rhocj, 7e9 / rho0 + 0.5 * Pcj * (1 / rho0 - 1 / rhocj), 0.0
    dr = -rhocj / 1e5
    while J < ucj:
        r1, e1 = r + 0.5 * dr, e + 0.5 * dr * jwl(r, e) / r**2
        J -= dr * sound(r1, e1) / r1
        e += dr * jwl(r1, e1) / r1**2
        r += dr
    return jwl(r, e)


r = run(exe, case, out, ["-csph_progress", "0", "-csph_gauges", f"{xg},0.0005", "-csph_gauge_p0", "0"] + extra)
if r.returncode:
    sys.exit(f"run failed: {r.stderr[-600:]}")
with h5py.File(sorted(glob.glob(os.path.join(out, "snap_*.h5")))[-1]) as f:
    t = float(f.attrs["time"])
    x, P, rho, u, F = (f["position"][:, 0], f["pressure"][:], f["density"][:], f["velocity"][:, 0],
                       f["burn_fraction"][:])
if free:
    Pw = wall_plateau()
    xf = D * t
    m = x < 0.3 * xf
    eP = P[m].mean() / Pw - 1
    print(f"dx {dx:g}, charge at rest: wall plateau {P[m].mean() / 1e9:.4f} GPa against {Pw / 1e9:.4f} ({eP:+.3%}); peak "
          f"{P.max() / 1e9:.3f} GPa ({P.max() / Pcj - 1:+.2%} of P_CJ) at {x[P.argmax()] * 1e3:.2f} mm (front {xf * 1e3:.2f})")
    sys.exit("FAIL: wall plateau" if abs(eP) > tol else 0)
xf = (D - ucj) * t
m = (x > 0.2 * xf) & (x < 0.8 * xf)
eP, erho = P[m].mean() / Pcj - 1, rho[m].mean() / rhocj - 1
dev = np.abs(P[m] / Pcj - 1).max()
o_ = np.argsort(x)
xs, Ps = x[o_], P[o_]
k = np.nonzero(Ps < 0.5 * Pcj)[0]
k = k[xs[k] > 0.5 * xf][0]  # the first particle past the front's middle
xfront = xs[k - 1] + (0.5 * Pcj - Ps[k - 1]) * (xs[k] - xs[k - 1]) / (Ps[k] - Ps[k - 1])
# ahead of the front the compression term burns a foot that falls by ~6x per spacing (0.06 % at 3 dx)
burn_ok = F[x < xf - 3 * dx].min() == 1.0 and F[x > xf + 3 * dx].max() < 1e-3
g = np.loadtxt(os.path.join(out, "gauges.csv"), delimiter=",", comments="#", skiprows=2)
eg = g[-1, 1] / Pcj - 1
run = json.load(open(os.path.join(out, "run.json")))
print(f"dx {dx:g}: plateau P {P[m].mean() / 1e9:.4f} GPa ({eP:+.4%} of P_CJ), rho {rho[m].mean():.2f} ({erho:+.4%} of "
      f"rho_CJ {rhocj:.2f}), largest |P/P_CJ - 1| {dev:.3%}, mean |u| {np.abs(u[m]).mean():.2f} m/s; front "
      f"{xfront * 1e3:.3f} mm against {xf * 1e3:.3f} mm ({(xfront - xf) / dx:+.2f} dx); gauge at x = {xg} "
      f"{eg:+.4%} of P_CJ; burn fraction 1 behind / < 1e-3 ahead: {burn_ok}; {run['particles']} particles, "
      f"{run['wall_seconds']:.2f} s")
bad = [s for s, b in [("plateau pressure", abs(eP) > tol), ("plateau density", abs(erho) > tol),
                      ("front position", abs(xfront - xf) > 2 * dx), ("burn fraction", not burn_ok),
                      ("gauge", abs(eg) > tol)] if b]
if bad:
    sys.exit("FAIL: " + ", ".join(bad))
