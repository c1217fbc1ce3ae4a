#!/usr/bin/python3
"""Fault test (issue 9): a run on 2 ranks is killed with SIGKILL while it writes a checkpoint
(the moment checkpoint.h5.tmp appears, after at least one checkpoint was committed), then
restarted from checkpoint.h5. The restarted run must finish, diagnostics.csv must be well formed
(its header once, every row complete, steps consecutive from 0 to the end) and the final
snapshot bit-identical to an uninterrupted run. Usage: check_fault.py CSPH_EXE CASE OUTDIR"""
import glob
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

if len(sys.argv) != 4:
    sys.exit(__doc__)
exe, case, out = sys.argv[1:4]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
shutil.rmtree(out, ignore_errors=True)
common = ["-options_file", case, "-csph_t_end", "0.06", "-csph_progress", "0", "-csph_checkpoint_dt", "0.002",
          "-csph_reconstruction", "none", "-csph_correction", "none"]
full, cut = os.path.join(out, "full"), os.path.join(out, "cut")
subprocess.run(["mpiexec", "-n", "2", exe] + common + ["-csph_output", full], check=True, env=env, stdout=subprocess.DEVNULL)

# kill -9 while a checkpoint is being written
p = subprocess.Popen(["mpiexec", "-n", "2", exe] + common + ["-csph_output", cut], env=env, stdout=subprocess.DEVNULL,
                     stderr=subprocess.DEVNULL, start_new_session=True)
ck, tmp, during = os.path.join(cut, "checkpoint.h5"), os.path.join(cut, "checkpoint.h5.tmp"), False
deadline = time.time() + 120
while p.poll() is None and time.time() < deadline:
    if os.path.exists(ck) and os.path.exists(tmp):
        during = True
        break
if p.poll() is not None:
    sys.exit("the run ended before it could be killed during a checkpoint")
# the whole job, as a batch system kills it: Open MPI puts each rank in a process group of its own, so
# killing mpiexec's group alone left the ranks running on (into the output the restart then writes:
# a flaky "cannot rename snap_*.h5.tmp"); every process of the job's session is killed and waited for
os.killpg(p.pid, signal.SIGKILL)
p.wait()
deadline = time.time() + 30
while subprocess.run(["pkill", "-KILL", "-s", str(p.pid)]).returncode == 0 and time.time() < deadline:
    time.sleep(0.05)
with h5py.File(ck) as f:
    t_ck, step_ck = float(f.attrs["time"]), int(f.attrs["step"])
print(f"killed {'while writing a checkpoint' if during else 'between checkpoints'}; last checkpoint at t = {t_ck}, step {step_ck}")
r = subprocess.run(["mpiexec", "-n", "2", exe] + common + ["-csph_output", cut, "-csph_restart", ck], env=env, capture_output=True, text=True)
if r.returncode:
    sys.exit(f"restart failed: {r.stderr[-800:]}")

ok = True
lines = open(os.path.join(cut, "diagnostics.csv")).read().split("\n")
assert lines[-1] == "", "diagnostics.csv does not end with a newline"
header = [l for l in lines if l.startswith("step,")]
rows = [l for l in lines if l and not l.startswith("#") and not l.startswith("step,")]
steps = [int(l.split(",")[0]) for l in rows]
fields = {len(l.split(",")) for l in rows}
ref_rows = [l for l in open(os.path.join(full, "diagnostics.csv")).read().split("\n") if l and l[0].isdigit()]
if len(header) != 1 or fields != {12} or steps != list(range(len(steps))) or len(steps) != len(ref_rows):
    print(f"FAIL diagnostics.csv: {len(header)} headers, fields per row {fields}, steps {steps[:3]}...{steps[-3:]} ({len(steps)} rows, uninterrupted {len(ref_rows)})")
    ok = False
last = sorted(glob.glob(os.path.join(full, "snap_*.h5")))[-1].split("/")[-1]
a, b = h5py.File(os.path.join(full, last)), h5py.File(os.path.join(cut, last))
diff = max(float(np.max(np.abs(a[k][:].astype(float) - b[k][:].astype(float)))) for k in a.keys() if k != "rank")
print(f"diagnostics.csv: {len(steps)} rows, steps 0..{steps[-1]}, one header; final snapshot {last}: largest difference {diff:.3e}")
ok = ok and diff == 0.0 and a.attrs["time"] == b.attrs["time"]
sys.exit(0 if ok else 1)
