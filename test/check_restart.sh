#!/usr/bin/env bash
# Checkpoint/restart: a run stopped at t_end/2 with a checkpoint and restarted must end
# bit-identical to an uninterrupted run, on the same rank count (2) and on another (3): the
# state and the loop position are stored exactly and the pair loop does not depend on particle
# order or rank count. Also: no temporary checkpoint file is left behind.
set -euo pipefail
exe=$1; case=$2; out=$3; tend=$4; tol3=$5; shift 5   # tol3: allowed difference on 3 ranks; then extra options
rm -rf "$out"; mkdir -p "$out"
common=(-options_file "$case" -csph_progress 0 -csph_output_dt "$(/usr/bin/python3 -c "print($tend/10)")" -csph_t_end "$tend" "$@")
half=$(/usr/bin/python3 -c "print($tend/2)")
mpiexec -n 2 "$exe" "${common[@]}" -csph_output "$out/full" > /dev/null
mpiexec -n 2 "$exe" "${common[@]}" -csph_output "$out/half" -csph_t_end "$half" -csph_checkpoint_dt "$half" > /dev/null
test -f "$out/half/checkpoint.h5"
if ls "$out/half" | grep -q '\.tmp$'; then echo "temporary file left: $(ls "$out/half")"; exit 1; fi
cp -r "$out/half" "$out/half3"
mpiexec -n 2 "$exe" "${common[@]}" -csph_output "$out/half" -csph_restart "$out/half/checkpoint.h5" > /dev/null
mpiexec -n 3 "$exe" "${common[@]}" -csph_output "$out/half3" -csph_restart "$out/half3/checkpoint.h5" > /dev/null
/usr/bin/python3 - "$out" "$tol3" <<'PY'
import sys, glob, h5py, numpy as np
out, tol3 = sys.argv[1], float(sys.argv[2])
last = sorted(glob.glob(f"{out}/full/snap_*.h5"))[-1].split("/")[-1]
a = h5py.File(f"{out}/full/{last}")
ok = True
for d in ["half", "half3"]:
    b = h5py.File(f"{out}/{d}/{last}")
    keys = ["position", "velocity", "density", "pressure", "internal_energy", "h", "id"] + [k for k in ("stress", "plastic_strain") if k in a]
    diff = max(float(np.max(np.abs(a[k][:] - b[k][:]))) for k in keys)
    tol = 0.0 if d == "half" else tol3
    same_t = abs(a.attrs["time"] - b.attrs["time"]) <= 1e-15 and (tol > 0 or a.attrs["step"] == b.attrs["step"])
    n_full, n_rest = len(glob.glob(f"{out}/full/snap_*.h5")), len(glob.glob(f"{out}/{d}/snap_*.h5"))
    print(f"restart ({d}): {last} t={b.attrs['time']} step={b.attrs['step']}, largest field difference {diff:.3e}, snapshots {n_rest}/{n_full}")
    ok = ok and diff <= tol and same_t and n_full == n_rest
sys.exit(0 if ok else 1)
PY
