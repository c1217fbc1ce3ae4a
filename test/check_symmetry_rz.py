#!/usr/bin/python3
"""A plane of symmetry makes half an r-z scene the whole one (issue 15, set-up 2): cases/sand_sphere.opts (100 g TNT
lit at its centre in a sand sphere, air beyond, graded lattice) as the half z > 0 with -csph_bc_ylo symmetry and as
the whole sphere (z from -L to L, the lattice the mirror of the half's), to 20 us (about 80 steps) on 2 ranks. The
half's particles must match the whole sphere's in z > 0 to round-off: velocities within 1e-9 of the largest speed,
densities within 1e-9 relative (measured: 5.7e-13 m/s of 541 m/s, 1.1e-15). The same half with the plane a rigid
wall (-csph_bc_ylo wall, the wall's first-order pair of a particle with its own image) must differ by more than 1e-4
of the largest speed (measured 11.8 m/s, density 0.94 %): the check can tell the two apart.
Usage: check_symmetry_rz.py CSPH_EXE CASE OUTDIR"""
import glob
import os
import subprocess
import sys

import h5py
import numpy as np

if len(sys.argv) != 4:
    sys.exit(__doc__)
exe, case, out = sys.argv[1:]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
L = [l.split()[1] for l in open(case) if l.startswith("-csph_domain")][0].split(",")[3]
common = ["mpiexec", "-n", "2", exe, "-options_file", case, "-csph_t_end", "2e-5", "-csph_snapshots", "1",
          "-csph_progress", "0"]
whole = ["-csph_domain", f"0,{L},-{L},{L}", "-csph_body0_box", "0,0.03,-0.03,0.03", "-csph_body1_box",
         "0,0.11,-0.11,0.11", "-csph_body2_box", f"0,{L},-{L},{L}"]
runs = (("half", ["-csph_bc_ylo", "symmetry"]), ("whole", whole), ("wall", ["-csph_bc_ylo", "wall"]))
for name, extra in runs:
    subprocess.run(common + ["-csph_output", os.path.join(out, name)] + extra, check=True, env=env,
                   stdout=subprocess.DEVNULL)


def last(name, field):
    return h5py.File(sorted(glob.glob(os.path.join(out, name, "snap_*.h5")))[-1])[field][()]


def first(name, field):
    return h5py.File(sorted(glob.glob(os.path.join(out, name, "snap_*.h5")))[0])[field][()]


# match the particles by their ids at t = 0, where the lattices are the same points
x0w, idw = first("whole", "position"), first("whole", "id")
where = {(round(x[0], 9), round(x[1], 9)): i for x, i in zip(x0w, idw)}
diff = {}
for name in ("half", "wall"):
    idmap = {i: where[(round(x[0], 9), round(x[1], 9))] for x, i in zip(first(name, "position"), first(name, "id"))}
    row = {i: k for k, i in enumerate(last("whole", "id"))}
    k = np.array([row[idmap[i]] for i in last(name, "id")])
    uw, rw = last("whole", "velocity")[k], last("whole", "density")[k]
    diff[name] = (np.abs(last(name, "velocity") - uw).max(), np.abs(last(name, "density") / rw - 1).max(),
                  np.abs(last("whole", "velocity")).max())
for name, (du, dr, umax) in diff.items():
    print(f"{name} ({'symmetry' if name == 'half' else 'wall'} at z = 0) against the whole sphere at 20 us: largest "
          f"velocity difference {du:.2e} m/s (of {umax:.0f}), density {dr:.2e} relative")
ok = diff["half"][0] < 1e-9 * diff["half"][2] and diff["half"][1] < 1e-9 and diff["wall"][0] > 1e-4 * diff["wall"][2]
sys.exit(0 if ok else 1)
