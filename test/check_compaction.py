#!/usr/bin/python3
"""Uniaxial compaction of sand (cases/compaction_planar.opts): a P-alpha sand with Drucker-Prager yield
moves at -u_p onto a wall; one compaction shock leaves it at rest in a uniform state fixed by the jump
conditions on the model's own curves (docs/method-notes.md 15): the crushed sand is on its yield cone,
so the axial stress is sigma(rho) = P_c(rho) + 2/3 Y(P_c(rho)), and rho0 u_p^2 = sigma (1 - rho0/rho1),
front speed from the wall W = u_p rho0 / (rho1 - rho0). The crush curve is evaluated here from its
formula (P -> rho), independently of the code's inversion. Runs the case on 2 ranks and checks, at t_end:
  1. every particle's pressure against the model at its own (rho, rho_max): loading curve or elastic
     unloading line (relative to P1: 1e-9, round-off of the Newton inversion);
  2. the plateau (0.2-0.8 of the front) rho, P, sigma against the jump conditions, within TOLERANCE;
  3. no particle outside the yield cone (von Mises <= Y(P), 1e-9), and the plateau on it within 1e-2:
     crushed sand yields; the shock's density overshoot, locked in by the irreversible crush, then
     unloads it slightly into the cone (measured 6e-4);
  4. the front speed between the last two snapshots (P = P1/2, interpolated) against W (2 %).
Usage: check_compaction.py CSPH_EXE CASE OUTDIR TOLERANCE [extra csph options]"""
import glob
import os
import sys

import h5py
import numpy as np

from casecheck import case_options, command_line, run

exe, case, out, tol, extra = command_line(__doc__)
o = case_options(case, extra)
mat = o["-csph_materials"]


def opt(key, default):
    return float(o.get(f"-csph_material_{mat}_{key}", default))


# the P-alpha defaults of src/eos/palpha.c unless the case sets them
rho0, rhos, cs, ce = opt("rho0", 1674), opt("rho_solid", 2641), opt("c_solid", 3723), opt("c_porous", 265)
pe, ps, n = opt("p_crush", 1e6), opt("p_solid", 5e8), opt("crush_exponent", 3)
phi, coh, nu = np.radians(opt("friction_angle", 0)), opt("cohesion", 0), opt("poisson", 0)
up = -float(o["-csph_body0_velocity"].split(",")[0])
Ks = rhos * cs * cs
rhoe = rho0 + pe / ce**2
ae = rhos * (1 + pe / Ks) / rhoe
rhofull = rhos * (1 + ps / Ks)
Bdp = 6 * np.sin(phi) / (3 - np.sin(phi))
Adp = 6 * coh * np.cos(phi) / (3 - np.sin(phi))


def alpha(P):
    return 1 + (ae - 1) * ((ps - P) / (ps - pe)) ** n


def loading(r):
    """pressure and distension on the loading curve (bisection on the formula P -> rho)"""
    if r <= rhoe:
        return ce * ce * (r - rho0), ae
    if r >= rhofull:
        return Ks * (r / rhos - 1), 1.0
    lo, hi = pe, ps
    for _ in range(100):
        m = 0.5 * (lo + hi)
        lo, hi = (m, hi) if rhos * (1 + m / Ks) / alpha(m) < r else (lo, m)
    return 0.5 * (lo + hi), alpha(0.5 * (lo + hi))


def model_P(r, rmax):
    rm = max(r, rmax)
    P, a = loading(rm)
    cu = cs + (ce - cs) * (a - 1) / (ae - 1)
    return max(P + cu * cu * (r - rm), 0.0)


def Y(P):
    return Adp + Bdp * max(P, 0.0)


def sigma(r):
    P = loading(r)[0]
    return P + 2.0 / 3.0 * Y(P)


# the jump conditions: u_p^2 = sigma(rho1) (1/rho0 - 1/rho1) (bisection in rho1)
lo, hi = rhoe, 2 * rhos
for _ in range(200):
    m = 0.5 * (lo + hi)
    lo, hi = (m, hi) if sigma(m) * (1 / rho0 - 1 / m) < up * up else (lo, m)
rho1 = 0.5 * (lo + hi)
P1, s1 = loading(rho1)[0], sigma(rho1)
W = up * rho0 / (rho1 - rho0)
cl0 = ce * np.sqrt(1 + 2 * (1 - 2 * nu) / (1 + nu))
if W + up < cl0:
    sys.exit(f"the shock ({W + up:.1f} m/s in the sand) is slower than the elastic precursor ({cl0:.1f}): two waves")

r = run(exe, case, out, ["-csph_progress", "0"] + extra)
if r.returncode:
    sys.exit(f"run failed: {r.stderr[-600:]}")
snaps = sorted(glob.glob(os.path.join(out, "snap_*.h5")))
front = []
for fn in snaps[-2:]:
    with h5py.File(fn) as f:
        t = float(f.attrs["time"])
        x, P, rho, S, vm = f["position"][:, 0], f["pressure"][:], f["density"][:], f["stress"][:, 0], f["von_mises"][:]
        rmax = rho0 * np.exp(f["compaction"][:])
    o_ = np.argsort(x)
    xs, Ps = x[o_], P[o_]
    k = np.where((Ps[:-1] >= 0.5 * P1) & (Ps[1:] < 0.5 * P1))[0][-1]
    front.append((t, xs[k] + (xs[k + 1] - xs[k]) * (Ps[k] - 0.5 * P1) / (Ps[k] - Ps[k + 1])))
fail = []
eP = max(abs(P[i] - model_P(rho[i], rmax[i])) for i in range(len(P))) / P1
print(f"pressure against the model at each particle's (rho, rho_max): largest error {eP:.1e} of P1")
if eP > 1e-9:
    fail.append("pressure off the model")
xf = front[-1][1]
m = (x > 0.2 * xf) & (x < 0.8 * xf)
sig = P - S  # axial stress, compression positive
er, eP, es = rho[m].mean() / rho1 - 1, P[m].mean() / P1 - 1, sig[m].mean() / s1 - 1
yout = max(vm[i] - Y(P[i]) for i in range(len(P))) / s1
ey = max(abs(vm[i] - Y(P[i])) for i in np.where(m)[0]) / s1
print(f"plateau at t = {t:.3g} s, dx {o['-csph_dx']}: rho {rho[m].mean():.2f} against {rho1:.2f} ({er:+.3%}), "
      f"P {P[m].mean() / 1e6:.3f} MPa against {P1 / 1e6:.3f} ({eP:+.3%}), axial stress {sig[m].mean() / 1e6:.3f} against "
      f"{s1 / 1e6:.3f} ({es:+.3%}); von Mises inside the cone by up to {ey:.1e} of sigma1 (outside: {yout:.1e}); overshoot rho_max/rho - 1 = "
      f"{(rmax[m] / rho[m]).mean() - 1:.2e}")
if max(abs(er), abs(eP), abs(es)) > tol:
    fail.append("plateau")
if ey > 1e-2 or yout > 1e-9:
    fail.append("yield cone")
Wm = (front[1][1] - front[0][1]) / (front[1][0] - front[0][0])
print(f"front speed {Wm:.1f} m/s against {W:.1f} ({Wm / W - 1:+.2%}); front at {xf * 1e3:.2f} mm, {W * t * 1e3:.2f} from W t")
if abs(Wm / W - 1) > 0.02:
    fail.append("front speed")
sys.exit("FAIL: " + ", ".join(fail) if fail else 0)
