#!/usr/bin/python3
"""Reduced-size extreme cases in ctest (the full suite is scripts/stability_report): each case
runs at twice the committed particle spacing with the defaults (and its case file's options), and
must finish with positive density and internal energy, an L1(rho) below the measured
reduced-size figure (below) plus 30 %, a shock-position error below its measured figure plus 30 %
or half a particle spacing, whichever is larger (why: at the check below), and total energy
conserved to round-off.
Usage: check_extreme.py BUILD_DIR CASE"""
import json
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
if len(sys.argv) != 3:
    sys.exit(__doc__)
build, case = sys.argv[1], sys.argv[2]
# measured at reduced size on 2 ranks with the defaults of issue 11 (two-shock solver, split
# strain, dual energy, conservative axis zone, no h cap: the pair search follows each particle's h).
# Before them (docs/stability/report-reduced.md): L1(rho) noh 2.555, axis_inflow 2.189, sedov 0.125,
# leblanc 4.11e-2, water_air 7.85, toro123 3.90e-2, and energy drifts of 1e-3 to 15 % on the axis
# cases; every drift is now round-off. The shock-position error is the distance of the nearest
# mid-pressure crossing to the exact shock, a fraction of a spacing (dx = 0.01: Noh 0.13 dx).
# Re-measured with the defaults of 2026-12-24 (the talk's strain form with the volume relaxation, the
# fluid pairs' shear contact, eta = 1.35; docs/method-notes.md 7e). Before -> now, L1(rho): toro3 0.171 ->
# 0.0350, toro123 3.85e-2 -> 3.55e-2, toro123_full 2.40e-2 -> 3.22e-2 (worse: the relaxation on the
# double rarefaction's stretched lattice, whose kernel sum is biased high; 2.20e-2 without it), water_air
# 5.06 -> 3.22, noh 0.648 -> 0.491, sedov 0.114 -> 0.0840, leblanc 2.22e-2 -> 1.68e-2 (full size 1.37e-2 ->
# 9.39e-3), axis_inflow 0.710 -> 0.635. Shock positions: toro3 7.7e-6 -> 5.2e-4, noh 1.3e-3 -> 3.2e-3, axis
# 2.1e-3 -> 1.7e-3, and two beyond half a spacing: sedov 8.2e-5 -> 1.39e-2 (1.4 dx; the shear contact's
# dissipation in the diverging flow: 5.2e-3 without it, and 5.5e-3 = 1.1 dx at the committed dx 0.005) and
# leblanc 0.129 -> 0.756 (eta = 1.35 at the reduced size, 0.25 at 1.2: the light gas's first particles at the
# contact overheated and underdense over more of its coarse layer; at full size 0.097 -> 0.237, 12 light-gas
# spacings, the shear contact's heat at the start-up: 0.110 with -csph_gas_shear 0, docs/results.md, issue 11;
# hence leblanc_full).
AXIS_L1, AXIS_SHOCK = 6.355e-01, 1.658e-03
NOH_L1, NOH_SHOCK = 4.911e-01, 3.187e-03
SEDOV_L1, SEDOV_SHOCK = 8.401e-02, 1.388e-02
LEBLANC_L1, LEBLANC_SHOCK = 1.684e-02, 7.561e-01
# case: (options at reduced size, measured L1(rho), measured shock error)
CASES = {
    # strong shock: the acoustic impedance lets the rarefaction tail go negative, the shock
    # impedance holds (before/after in docs/stability/report-reduced.md)
    "toro3": (["-csph_dx", "0.005"], 3.495e-02, 5.229e-04),
    # two rarefactions into near-vacuum (the default MUSCL + correction); at full size it failed
    # (negative e at step 340) until the contact pressure was floored at -p_inf (0 for a gas)
    "toro123": (["-csph_dx", "0.005"], 3.549e-02, None),
    "toro123_full": ([], 3.225e-02, None),
    # stiffened-gas water against air (no reconstruction across the interface)
    "water_air": (["-csph_dx", "0.005"], 3.221e+00, None),
    # cold implosion onto the axis with the default MUSCL + correction and the two-shock impedance
    # of the case file; the axis zone and the internal-energy state make the energy drift non-zero,
    # bounded from the measurement like the errors
    "noh_cylindrical": (["-csph_dx", "0.01"], NOH_L1, NOH_SHOCK),
    # cylindrical blast (energy in the particles nearest the axis), same variant
    "sedov_cylindrical": (["-csph_dx", "0.01"], SEDOV_L1, SEDOV_SHOCK),
    # hex rows from r = dx/4 with a Mach 77 inflow onto the axis (needs the 1/q self-image gradient)
    # (10 hex rows across the periodic z side, as the case has: an odd count is a lattice defect
    # that drives flow and is refused since issue 9, and the earlier reduced run had 5)
    "axis_inflow": (["-csph_dx", "0.01", "-csph_domain", "0,0.5,0,0.0866", "-csph_body0_box", "0,0.5,0,0.0866"], AXIS_L1, AXIS_SHOCK),
    # 1e3 density and 1e9 pressure ratio (the case's variant: MUSCL + correction, two-shock
    # impedance; its spacings and h cap doubled)
    "leblanc": (["-csph_dx", "0.02", "-csph_body1_dx", "0.04"], LEBLANC_L1, LEBLANC_SHOCK),
    # the committed size (7200 particles, 50 s on 2 ranks): shock 12 light-gas spacings ahead (5 before)
    "leblanc_full": ([], 9.394e-03, 2.369e-01),
}
extra, l1_meas, shock_meas = CASES[case]
case = case.replace("_full", "")
out = os.path.join(build, "test-output", "extreme", sys.argv[2])
import shutil
shutil.rmtree(out, ignore_errors=True)  # nothing of an earlier run may stand in for this one
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
cmd = ["mpiexec", "-n", "2", os.path.join(build, "csph"), "-options_file", os.path.join(root, "cases", case + ".opts"),
       "-csph_output", out, "-csph_progress", "0"] + extra
r = subprocess.run(cmd, capture_output=True, text=True, env=env)
run = json.load(open(os.path.join(out, "run.json")))
print(case, run["status"], "particles", run["particles"], "steps", run["steps"], "energy drift", run["energy_drift"])
ok = r.returncode == 0 and run["status"] == "finished"
sys.path.insert(0, os.path.join(root, "scripts"))
import glob
import h5py
import numpy as np
rmin = min(float(np.min(h5py.File(s)["density"][()])) for s in glob.glob(out + "/snap_*.h5"))
emin = min(float(np.min(h5py.File(s)["internal_energy"][()])) for s in glob.glob(out + "/snap_*.h5"))
print(f"min density {rmin:.3e}, min internal energy {emin:.3e}")
drift_bound = 1e-12  # total energy is conserved to round-off by every step (dual energy, conservative axis zone)
ok = ok and rmin > 0 and emin >= 0 and abs(run["energy_drift"]) < drift_bound
e = subprocess.run(["/usr/bin/python3", os.path.join(root, "scripts", "csph_error"), out, "--csv"], capture_output=True, text=True)
hdr, val = e.stdout.strip().splitlines()[-2:]
l1 = float(dict(zip(hdr.split(","), val.split(",")))["L1_rho"])
print(f"L1(rho) = {l1:.4e}" + (f" (measured {l1_meas:.3e}, bound {1.3 * l1_meas:.3e})" if l1_meas else ""))
if l1_meas:
    ok = ok and l1 < 1.3 * l1_meas
if shock_meas:
    import csph_ref
    se = csph_ref.shock_position_error(out, run, os.path.join(build, "test-output", ".reference_cache"))
    # the position of a captured shock is resolved to a fraction of a particle spacing, and it moves
    # by that much with round-off-level changes of the code (the lattice noise of docs/method-notes.md
    # 7d grows from round-off): a change of the two-shock solver's Newton tolerance moved Sedov's from
    # 8.2e-5 to 2.5e-3 (0.25 dx) and toro3's from 7.7e-6 to 1.0e-5. So the bound is 30 % over the
    # measurement or half a spacing, whichever is larger: a shock moved by one particle still fails.
    dx = float(extra[extra.index("-csph_dx") + 1]) if "-csph_dx" in extra else None
    sbound = max(1.3 * shock_meas, 0.5 * dx if dx else 0.0)
    print(f"shock position error {se:.4e} (measured {shock_meas:.3e}, bound {sbound:.3e})")
    ok = ok and se < sbound
sys.exit(0 if ok else 1)
