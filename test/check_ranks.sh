#!/usr/bin/env bash
# Runs a case on each given rank count. The particle states must be bit-identical (the pair loop
# visits every particle's pairs in a rank-independent order, docs/method-notes.md), so the final
# snapshots must agree exactly; the diagnostics totals are global sums whose order depends on
# the decomposition, so they must agree to round-off (relative 1e-12; measured 4e-14). A run with gauges must
# write the same gauges.csv on every rank count.
# Usage: check_ranks.sh EXE CASE OUTDIR N1 N2 ... [-- extra csph options]
set -euo pipefail
exe=$1; case=$2; out=$3; shift 3
ranks=(); while [ $# -gt 0 ] && [ "$1" != "--" ]; do ranks+=("$1"); shift; done
[ $# -gt 0 ] && shift
for n in "${ranks[@]}"; do
  mpiexec -n "$n" "$exe" -options_file "$case" -csph_output "$out/n$n" -csph_progress 0 -csph_snapshots 1 "$@" > /dev/null
done
set -- "${ranks[@]}"
/usr/bin/python3 - "$out" "$@" <<'PY'
import sys, numpy as np
out, ns = sys.argv[1], sys.argv[2:]
tabs = [np.genfromtxt(f"{out}/n{n}/diagnostics.csv", delimiter=",", skip_header=3) for n in ns]
cols = [l for l in open(f"{out}/n{ns[0]}/diagnostics.csv") if not l.startswith("#")][0].strip().split(",")
ref = tabs[0]
worst = 0.0
for n, t in zip(ns[1:], tabs[1:]):
    if t.shape != ref.shape:
        print(f"ranks {ns[0]} vs {n}: different number of steps {ref.shape[0]} vs {t.shape[0]}"); sys.exit(1)
    E = cols.index("energy")
    for name in ["mass", "momentum_y", "momentum_z", "energy", "t"]:
        if name not in cols:
            continue  # 2-D: no momentum_z
        col = cols.index(name)
        scale = max(np.max(np.abs(ref[:, col])), 1e-300)
        if name.startswith("momentum"):
            scale = np.sqrt(2 * ref[0, 3] * abs(ref[0, E]))
        d = np.max(np.abs(t[:, col] - ref[:, col])) / scale
        worst = max(worst, d)
        print(f"ranks {ns[0]} vs {n}: max relative difference of {name}: {d:.2e}")
import h5py
last = sorted(__import__("glob").glob(f"{out}/n{ns[0]}/snap_*.h5"))[-1].split("/")[-1]
a = h5py.File(f"{out}/n{ns[0]}/{last}")
bit = True
for n in ns[1:]:
    b = h5py.File(f"{out}/n{n}/{last}")
    d = max(float(np.max(np.abs(a[k][:] - b[k][:]))) for k in ["position", "velocity", "density", "pressure", "internal_energy", "h"] + [k for k in ("stress", "plastic_strain") if k in a])
    print(f"ranks {ns[0]} vs {n}: largest difference of any particle field in {last}: {d:.3e}")
    bit = bit and d == 0.0
# gauges: the readings of the nearest particle (or Shepard sums of the same particles) must not depend on the ranks
import os
if os.path.exists(f"{out}/n{ns[0]}/gauges.csv"):
    g0 = open(f"{out}/n{ns[0]}/gauges.csv").read()
    for n in ns[1:]:
        same = open(f"{out}/n{n}/gauges.csv").read() == g0
        print(f"ranks {ns[0]} vs {n}: gauges.csv {'identical' if same else 'DIFFERENT'}")
        bit = bit and same
sys.exit(0 if worst < 1e-12 and bit else 1)
PY
