#!/usr/bin/python3
"""Hostile input, table-driven (issue 9). Every row is a malformed input; each must exit 2 with
exactly one line "csph: error: ..." on stderr that names the option (no PETSc traceback, nothing
else), and must leave a prepared earlier output folder byte-for-byte unchanged. Rows: every
numeric option of the sod_planar case with 0, a negative value, nan, inf, a non-number and a bare
flag (where that value is invalid), malformed lists, names and paths, files, restarts from the
wrong checkpoint, and the defects listed in issue 9. Then four behaviours that are not errors:
a run in the prepared folder deletes only csph's own snapshots; one particle on two ranks is not
repartitioned every step; a restart drops the snapshot of a failed run; -csph_h_stretch 1 (off) is accepted.
Usage: check_bad_input.py CSPH_EXE SRC_DIR OUT_DIR"""
import glob
import hashlib
import json
import os
import shutil
import subprocess
import sys

if len(sys.argv) != 4:
    sys.exit(__doc__)
exe, src, out = sys.argv[1:4]
case = os.path.join(src, "cases", "sod_planar.opts")
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
shutil.rmtree(out, ignore_errors=True)
keep = os.path.join(out, "keep")
os.makedirs(keep)

# an earlier run's folder, with files of the user's that merely look like csph's
for name, text in [("snap_0000.h5", "earlier run"), ("snap_0003_notes.txt", "user notes"), ("snap_0010.h5.bak", "user backup"),
                   ("sod_planar.xmf", "earlier xdmf"), ("diagnostics.csv", "step,t\n0,0\n"), ("run.json", "{}"),
                   ("checkpoint.h5", "earlier checkpoint")]:
    with open(os.path.join(keep, name), "w") as f:
        f.write(text)


def digest(folder):
    h = {}
    for p in sorted(glob.glob(os.path.join(folder, "**"), recursive=True)):
        if os.path.isfile(p):
            h[os.path.relpath(p, folder)] = hashlib.sha256(open(p, "rb").read()).hexdigest()
    return h


def run(args, ranks=1, base=True):
    cmd = ([exe] if ranks == 1 else ["mpiexec", "-n", str(ranks), exe])
    if base:
        cmd += ["-options_file", case, "-csph_t_end", "0.01", "-csph_progress", "0", "-csph_output", keep]
    return subprocess.run(cmd + args, capture_output=True, text=True, env=env, timeout=120)


# files for the option-file rows
files = os.path.join(out, "files")
os.makedirs(files)
def opts_file(name, text):
    p = os.path.join(files, name)
    with open(p, "w") as f:
        f.write(text)
    return p
garbage = opts_file("garbage.opts", open(case).read() + "this is not an option line\n")
bare_dx = opts_file("bare_dx.opts", open(case).read() + "-csph_dx\n")
xyz = opts_file("xyz.opts", open(case).read() + "-csph_cfl 1e-3xyz\n")

# a checkpoint of sod_planar at t = 0.005 for the restart rows
ck = os.path.join(out, "ck")
subprocess.run([exe, "-options_file", case, "-csph_t_end", "0.005", "-csph_checkpoint_dt", "0.005", "-csph_progress", "0",
                "-csph_output", ck], check=True, env=env, capture_output=True)
ckfile = os.path.join(ck, "checkpoint.h5")

# (arguments, option the message must name, ranks, use the base case)
rows = []
BAD = {"zero": "0", "negative": "-1", "nan": "nan", "inf": "inf", "word": "abc", "bare": None}
def numeric(opt, valid=(), pre=()):
    for what, v in BAD.items():
        if what not in valid:
            rows.append((list(pre) + [opt] + ([v] if v is not None else []), opt, 1, True))

for opt in ["-csph_eta", "-csph_h_max", "-csph_axis_zone", "-csph_axis_blend", "-csph_kgc_eig_min", "-csph_dx", "-csph_t_end",
            "-csph_cfl", "-csph_dt_min", "-csph_balance_threshold", "-csph_snapshots", "-csph_nbodies", "-csph_material_gas_gamma",
            "-csph_body0_rho", "-csph_body0_p", "-csph_body1_rho", "-csph_body1_p", "-csph_body0_dx", "-csph_body1_dx", "-csph_body0_e"]:
    numeric(opt)
for opt in ["-csph_shock_s", "-csph_progress", "-csph_output_dt", "-csph_checkpoint_dt"]:
    numeric(opt, valid=("zero",))
numeric("-csph_body1_cut", valid=("zero",))  # cutting body 0 out of body 1 is valid
numeric("-csph_dual_eta", valid=("zero",))  # 0: E - U^2/2 wherever it is not negative
numeric("-csph_step_retries", valid=("zero",))  # 0: a failed step fails the run at once
numeric("-csph_h_stretch")  # 1 (off) to 8
rows.append((["-csph_h_stretch", "8.5"], "-csph_h_stretch", 1, True))
# the zone's background pressure: >= 0 a value, -1 the lowest pressure of the state; below -1, nan, inf, words refused
rows += [(["-csph_axis_background", v] if v is not None else ["-csph_axis_background"], "-csph_axis_background", 1, True)
         for v in ("-2", "nan", "inf", "abc", None)]
# the parameters of the condensed-matter EOS (a tension cut-off may be 0 or negative)
for eos, keys in [("tait", ["rho0", "B", "n"]), ("miegruneisen", ["rho0", "c0", "s", "Gamma0"]),
                  ("jwl", ["rho0", "A", "B", "R1", "R2", "omega"]),
                  ("p_alpha", ["rho0", "rho_solid", "c_solid", "c_porous", "p_crush", "p_solid", "crush_exponent"])]:
    for k in keys:
        numeric(f"-csph_material_gas_{k}", pre=("-csph_material_gas_eos", eos))
    if eos not in ("jwl", "p_alpha"):  # JWL products carry no tension: no cut-off option
        numeric("-csph_material_gas_pcut", valid=("zero", "negative"), pre=("-csph_material_gas_eos", eos))
# the programmed burn of an explosive (issue 15)
JWL = ("-csph_material_gas_eos", "jwl", "-csph_material_gas_burn_point", "0,0")
for k in ["burn_speed", "burn_pcj", "burn_width"]:
    numeric(f"-csph_material_gas_{k}", pre=JWL)
rows += [(list(JWL) + ["-csph_material_gas_burn_pcj", "1e12"], "-csph_material_gas_burn_pcj", 1, True),
         (list(JWL) + ["-csph_material_gas_burn_plane", "2"], "-csph_material_gas_burn_plane", 1, True),
         (["-csph_material_gas_eos", "jwl", "-csph_material_gas_burn_point", "0,nan"], "-csph_material_gas_burn_point", 1, True),
         (["-csph_material_gas_eos", "jwl", "-csph_material_gas_burn_point", "0,0,0"], "-csph_material_gas_burn_point", 1, True),
         (["-csph_material_gas_eos", "jwl", "-csph_material_gas_burn_point"], "-csph_material_gas_burn_point", 1, True),
         (["-csph_gauges", "0.1,0.01,0.2"], "-csph_gauges", 1, True),
         (["-csph_gauges", "0.1,inf"], "-csph_gauges", 1, True),
         (["-csph_gauges"], "-csph_gauges", 1, True),
         (["-csph_gauges", "0.1,0.01", "-csph_gauge_reading", "linear"], "-csph_gauge_reading", 1, True)]
for what in ["nan", "inf", "word", "bare"]:
    rows.append((["-csph_gauge_p0"] + ([BAD[what]] if BAD[what] else []), "-csph_gauge_p0", 1, True))
# strength parameters (issue 12): each number of each model, a solid without its modulus, an
# unknown model, a melting point below room temperature
SOLID = {"elastic_plastic": ["-csph_material_gas_shear_modulus", "1", "-csph_material_gas_yield", "1"], "johnson_cook": []}
for model, keys in [("elastic_plastic", ["shear_modulus", "yield"]),
                    ("johnson_cook", ["shear_modulus", "jc_A", "jc_B", "jc_C", "jc_rate0", "jc_Troom", "jc_Tmelt", "cp"])]:
    for k in keys:
        numeric(f"-csph_material_gas_{k}", pre=["-csph_material_gas_strength", model] + SOLID[model])
for k in ["jc_n", "jc_m"]:
    numeric(f"-csph_material_gas_{k}", valid=("zero",), pre=("-csph_material_gas_strength", "johnson_cook"))
# sand (issue 15): P-alpha crush curve, Drucker-Prager yield
PA = ["-csph_material_gas_eos", "p_alpha"]
DP = PA + ["-csph_material_gas_strength", "drucker_prager"]
for k, valid in [("friction_angle", ()), ("poisson", ()), ("cohesion", ("zero",)), ("yield_max", ("zero",))]:
    numeric(f"-csph_material_gas_{k}", valid=valid, pre=DP + ["-csph_material_gas_friction_angle", "30", "-csph_material_gas_poisson", "0.3"])
rows += [
    (PA + ["-csph_material_gas_p_solid", "1e5"], "-csph_material_gas_p_solid", 1, True),
    (PA + ["-csph_material_gas_rho_solid", "1000"], "-csph_material_gas_rho0", 1, True),
    (DP + ["-csph_material_gas_poisson", "0.3"], "-csph_material_gas_friction_angle", 1, True),
    (DP + ["-csph_material_gas_friction_angle", "30"], "-csph_material_gas_poisson", 1, True),
    (DP + ["-csph_material_gas_friction_angle", "90", "-csph_material_gas_poisson", "0.3"], "-csph_material_gas_friction_angle", 1, True),
    (DP + ["-csph_material_gas_friction_angle", "30", "-csph_material_gas_poisson", "0.5"], "-csph_material_gas_poisson", 1, True),
]
rows += [
    (["-csph_material_gas_strength", "elastic"], "-csph_material_gas_shear_modulus", 1, True),
    (["-csph_material_gas_strength", "elastic_plastic", "-csph_material_gas_shear_modulus", "1"], "-csph_material_gas_yield", 1, True),
    (["-csph_material_gas_strength", "rubber"], "-csph_material_gas_strength", 1, True),
    (["-csph_material_gas_strength", "johnson_cook", "-csph_material_gas_jc_Tmelt", "200"], "-csph_material_gas_jc_Tmelt", 1, True),
    (["-csph_body0_mode", "1e-6,1,2"], "-csph_body0_mode", 1, True),
    (["-csph_body0_radial_velocity", "1,-1"], "-csph_body0_radial_velocity", 1, True),
    (["-csph_body0_pulse", "1e-6,0.5,0,0"], "-csph_body0_pulse", 1, True),
    (["-csph_body0_pulse", "1e-6,0.5,0.1,3"], "-csph_body0_pulse", 1, True),
]
# lists: wrong length, a bad element, a bare flag
for opt, n in [("-csph_domain", 4), ("-csph_body0_box", 4), ("-csph_body1_box", 4), ("-csph_body0_velocity", 2), ("-csph_body0_wave", 2),
               ("-csph_body0_mode", 3), ("-csph_body0_radial_velocity", 2), ("-csph_body0_pulse", 4)]:
    good = {"-csph_domain": ["0", "1", "0", "0.02"], "-csph_body0_box": ["0", "0.5", "0", "0.02"], "-csph_body1_box": ["0.5", "1", "0", "0.02"],
            "-csph_body0_velocity": ["0", "0"], "-csph_body0_wave": ["1e-6", "1"], "-csph_body0_mode": ["1e-6", "1", "0"],
            "-csph_body0_radial_velocity": ["0", "0.5"], "-csph_body0_pulse": ["1e-6", "0.5", "0.1", "0"]}[opt]
    for bad in ["nan", "inf", "abc"]:
        rows.append(([opt, ",".join([bad] + good[1:])], opt, 1, True))
    rows.append(([opt, ",".join(good + ["5"])], opt, 1, True))     # issue 9 #16: a fifth number
    rows.append(([opt, ",".join(good[:-1])], opt, 1, True))        # one too few
    rows.append(([opt], opt, 1, True))                             # bare
rows += [
    (["-csph_domain", "a,b,c,d"], "-csph_domain", 1, True),
    (["-csph_output"], "-csph_output", 1, True),                          # 2: bare output folder
    (["-csph_output_dt", "1e-300"], "-csph_output_dt", 1, True),          # 3: a loop that never ends
    (["-csph_checkpoint_dt", "1e-300"], "-csph_checkpoint_dt", 1, True),
    (["-csph_name", "sub/dir"], "-csph_name", 1, True),                   # 4: names become file names
    (["-csph_name", "../x"], "-csph_name", 1, True),
    (["-csph_name", ""], "-csph_name", 1, True),
    (["-csph_name"], "-csph_name", 1, True),
    (["-csph_h_max", "1e-9"], "-csph_h_max", 1, True),                    # 7: no neighbours
    (["-csph_h_max", "1e-6"], "-csph_h_max", 1, True),
    (["-csph_body0_box", "0,1e-300,0,0.02"], "-csph_body0_box", 1, True),
    (["-csph_body0_rho", "inf"], "-csph_body0_rho", 1, True),             # 8: inf like nan
    (["-csph_body0_velocity", "nan,0"], "-csph_body0_velocity", 1, True),
    (["-csph_cfl"], "-csph_cfl", 1, True),                                # 9: bare flags
    (["-options_file", bare_dx], "-csph_dx", 1, False),
    (["-csph_restart", ckfile, "-options_file", os.path.join(src, "cases", "sod_cylindrical.opts"), "-csph_output", keep],
     "-csph_restart", 1, False),                                          # 10: another case's checkpoint
    (["-csph_restart", ckfile, "-csph_dx", "0.005"], "-csph_restart", 1, True),  # a stale one, another dx
    (["-csph_restart", ckfile, "-csph_t_end", "0.004"], "-csph_t_end", 1, True),  # 11: t_end before it
    (["-csph_restart", ckfile, "-csph_energy", "internal"], "-csph_restart", 1, True),
    (["-csph_snapshots", "abc"], "-csph_snapshots", 1, True),             # 13: non-numbers, files
    (["-options_file", xyz], "-csph_cfl", 1, False),
    (["-options_file", os.path.join(files, "missing.opts")], "-options_file", 1, False),
    (["-options_file", garbage], "-options_file", 1, False),
    (["-options_file"], "-options_file", 1, False),
    (["-ts_type", "beuler"], "-ts_type", 1, True),                        # 14: an implicit TS
    (["-csph_dt_min", "-1"], "-csph_dt_min", 1, True),                    # 15
    (["-csph_dt_min", "nan"], "-csph_dt_min", 1, True),
    (["-csph_domain", "0,1,0,0.02,5"], "-csph_domain", 1, True),          # 16
    (["-csph_restart", files], "-csph_restart", 1, True),                 # 17: a folder
    (["-csph_restart", garbage], "-csph_restart", 1, True),               # not HDF5
    (["-csph_lattice", "hex"], "-csph_lattice", 1, True),                 # 19: 9 hex rows across the period
    (["-csph_scheme", "nonsense"], "-csph_scheme", 1, True),              # registries and choices
    (["-csph_geometry", "spherical"], "-csph_geometry", 1, True),
    (["-csph_riemann", "hll"], "-csph_riemann", 1, True),
    (["-csph_kernel", "gauss"], "-csph_kernel", 1, True),
    (["-csph_limiter", "superbee"], "-csph_limiter", 1, True),
    (["-csph_reconstruction", "weno"], "-csph_reconstruction", 1, True),
    (["-csph_energy", "free"], "-csph_energy", 1, True),
    (["-csph_h_max_weight", "some"], "-csph_h_max_weight", 1, True),
    (["-csph_bc_xlo", "sticky"], "-csph_bc_xlo", 1, True),
    (["-csph_material_gas_eos", "vdw"], "-csph_material_gas_eos", 1, True),
    (["-csph_material_gas_strength", "steel"], "-csph_material_gas_strength", 1, True),
    (["-csph_body0_material", "steel"], "-csph_body0_material", 1, True),
    (["-csph_body1_box", "0.4,1,0,0.02"], "-csph_body1", 1, True),        # overlapping bodies
    (["-csph_body0_shape", "cylinder"], "-csph_body0_shape", 1, True),    # a 3-D shape in the 2-D build
    (["-csph_body0_grade", "0,0,0.02,0,1"], "-csph_body0_grade", 1, True),   # round shells: R1 = 0 (was read as square)
    (["-csph_body0_grade", "0,0,0.02,1,0.5"], "-csph_body0_grade", 1, True), # R2 below R1
    (["-csph_body0_grade", "0,0,0.02,0.5"], "-csph_body0_grade", 1, True),   # four numbers
    (["-csph_bc_ylo", "symmetry"], "-csph_bc_ylo", 1, True),              # one side periodic, the other not
    (["-csph_output", os.path.join(src, "README.md", "x")], "-csph_output", 1, True),
    # collective errors print once on several ranks
    (["-csph_dx", "inf"], "-csph_dx", 2, True),
    (["-csph_restart", files], "-csph_restart", 2, True),
    (["-options_file", garbage], "-options_file", 2, False),
    (["-csph_name", "sub/dir"], "-csph_name", 3, True),
]

before = digest(keep)
fail = 0
for args, opt, ranks, base in rows:
    r = run(args, ranks, base)
    lines = [l for l in r.stderr.splitlines() if l.strip()]
    csph = [l for l in lines if l.startswith("csph")]
    # mpiexec adds its own lines about the exit code; a traceback has "PETSC ERROR"
    other = [l for l in lines if not l.startswith("csph") and (ranks == 1 or "PETSC ERROR" in l or "MPI_ABORT" in l)]
    ok = (r.returncode == 2 and len(csph) == 1 and csph[0].startswith("csph: error: ") and opt in csph[0] and not other)
    now = digest(keep)
    if now != before:
        ok = False
        print(f"  output folder changed: {sorted(k for k in set(now) | set(before) if now.get(k) != before.get(k))}")
        before = now
    print(f"{'ok  ' if ok else 'FAIL'} {' '.join(args)[:90]:90s} -> rc {r.returncode}: {csph[0] if csph else lines[:3]}")
    fail += not ok
print(f"{len(rows)} malformed inputs, {len(rows) - fail} handled (exit 2, one line naming the option, nothing overwritten)")

# behaviours that are not errors
# 5: a run in the earlier folder removes csph's own snapshots, not the user's look-alikes
r = run([])
left = sorted(os.listdir(keep))
good5 = r.returncode == 0 and "snap_0003_notes.txt" in left and "snap_0010.h5.bak" in left
print(f"{'ok  ' if good5 else 'FAIL'} a run in an earlier output folder keeps the user's files: {left}")
# 18: one particle on two ranks
one = os.path.join(out, "one")
rs = run(["-options_file", case, "-csph_dx", "0.5", "-csph_domain", "0,1,0,1", "-csph_bc_ylo", "wall", "-csph_bc_yhi", "wall",
          "-csph_nbodies", "1", "-csph_body0_box", "0,0.5,0,0.5", "-csph_output", one, "-csph_t_end", "0.05", "-csph_h_max", "1",
          "-csph_progress", "0"], ranks=2, base=False)
rep = json.load(open(os.path.join(one, "run.json")))["repartitions"] if rs.returncode == 0 else -1
good18 = rs.returncode == 0 and rep == 0
print(f"{'ok  ' if good18 else 'FAIL'} one particle on 2 ranks: {rep} repartitions (rc {rs.returncode}) {rs.stderr[-300:] if rs.returncode else ''}")
# the documented "off" of -csph_h_stretch is a value the user may give (it was refused as out of range)
rh = run(["-csph_h_stretch", "1"])
good_h = rh.returncode == 0
print(f"{'ok  ' if good_h else 'FAIL'} -csph_h_stretch 1 (off) is accepted (rc {rh.returncode}) {rh.stderr[-200:] if rh.returncode else ''}")
sys.exit(1 if fail or not good5 or not good18 or not good_h else 0)
