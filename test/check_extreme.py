#!/usr/bin/python3
"""Reduced-size extreme cases in ctest (the full suite is scripts/stability_report): each case
runs at twice the committed particle spacing with the variant that survives it, and must
finish with positive density and internal energy, an L1(rho) and a shock-position error below
bounds taken from the measured reduced-size figures (docs/stability/report-reduced.md) with
30 % margin, and total energy conserved to round-off where no axis is involved.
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
# measured at reduced size (docs/stability/report-reduced.md: spacings and h_max doubled, 1 rank;
# the results are the same on 2). Sedov loses 15 % of its energy at this size (6.5 % at full size):
# the near-axis zone, where the blast starts, does not conserve energy. The pressure bound of the MUSCL
# states, which LeBlanc needs, raised Noh's L1 from 2.20 and Sedov's from 6.66e-2 (and their shock
# errors from 2.2e-3, 5.6e-3): these are the figures with it (Noh's after the 1/q self-image
# gradient too, which lowered it from 2.88)
# axis_inflow remeasured with an even number of hex rows across the periodic side (issue 9: the
# earlier 5 rows were a lattice defect; L1 was 3.388, shock error 6.1e-4, drift 3.1e-4 with it)
AXIS_L1, AXIS_SHOCK, AXIS_DRIFT = 2.189e+00, 1.457e-03, 1.28e-03
NOH_L1, NOH_SHOCK, NOH_DRIFT = 2.555e+00, 7.043e-04, 1.27e-03
SEDOV_L1, SEDOV_SHOCK, SEDOV_DRIFT = 1.246e-01, 2.249e-02, 1.50e-01
LEBLANC_L1, LEBLANC_SHOCK, LEBLANC_DRIFT = 4.108e-02, 2.418e-01, 1.26e-03
# case: (options at reduced size, measured L1(rho), measured shock error)
CASES = {
    # strong shock: the acoustic impedance lets the rarefaction tail go negative, the shock
    # impedance holds (before/after in docs/stability/report-reduced.md)
    "toro3": (["-csph_riemann", "shock", "-csph_dx", "0.005"], 1.711e-01, 7.671e-06),
    # two rarefactions into near-vacuum (the default MUSCL + correction); at full size it failed
    # (negative e at step 340) until the contact pressure was floored at -p_inf (0 for a gas)
    "toro123": (["-csph_dx", "0.005", "-csph_h_max", "0.02"], 3.896e-02, None),
    "toro123_full": ([], 2.885e-02, None),
    # stiffened-gas water against air (no reconstruction across the interface)
    "water_air": (["-csph_dx", "0.005"], 7.850e+00, None),
    # cold implosion onto the axis with the default MUSCL + correction and the two-shock impedance
    # of the case file; the axis zone and the internal-energy state make the energy drift non-zero,
    # bounded from the measurement like the errors
    "noh_cylindrical": (["-csph_dx", "0.01", "-csph_h_max", "0.04"], NOH_L1, NOH_SHOCK),
    # cylindrical blast (energy in the particles nearest the axis), same variant
    "sedov_cylindrical": (["-csph_dx", "0.01", "-csph_h_max", "0.04"], SEDOV_L1, SEDOV_SHOCK),
    # hex rows from r = dx/4 with a Mach 77 inflow onto the axis (needs the 1/q self-image gradient)
    # (10 hex rows across the periodic z side, as the case has: an odd count is a lattice defect
    # that drives flow and is refused since issue 9, and the earlier reduced run had 5)
    "axis_inflow": (["-csph_dx", "0.01", "-csph_h_max", "0.04", "-csph_domain", "0,0.5,0,0.0866", "-csph_body0_box", "0,0.5,0,0.0866"], AXIS_L1, AXIS_SHOCK),
    # 1e3 density and 1e9 pressure ratio (the case's variant: MUSCL + correction, two-shock
    # impedance; its spacings and h cap doubled)
    "leblanc": (["-csph_dx", "0.02", "-csph_body1_dx", "0.04", "-csph_h_max", "0.1"], LEBLANC_L1, LEBLANC_SHOCK),
}
DRIFT = {"axis_inflow": AXIS_DRIFT, "noh_cylindrical": NOH_DRIFT, "sedov_cylindrical": SEDOV_DRIFT, "leblanc": LEBLANC_DRIFT}  # measured; every other case is planar: round-off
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
drift_bound = 1.3 * DRIFT[case] if case in DRIFT else 1e-12  # planar, total energy: exact up to round-off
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
    print(f"shock position error {se:.4e} (measured {shock_meas:.3e}, bound {1.3 * shock_meas:.3e})")
    ok = ok and se < 1.3 * shock_meas
sys.exit(0 if ok else 1)
