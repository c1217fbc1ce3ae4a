#!/usr/bin/env bash
# disk_in_gas at half resolution (dx 0.01 / 0.005, 11880 particles, to t = 0.1): a clustered
# scene with an axis corner, repartitioned mid-run (3 ranks, METIS, threshold 1.001: measured 3
# repartitions). The final snapshot must be bit-identical to the 1-rank run (check_ranks.sh),
# the 3-rank run must have repartitioned, and the total energy drift (the near-axis zone is not
# conservative; measured 2.5e-6) must stay below 1e-5.
set -euo pipefail
exe=$1; case=$2; out=$3
here=$(dirname "$0")
"$here/check_ranks.sh" "$exe" "$case" "$out" 1 3 -- -csph_dx 0.01 -csph_body0_dx 0.005 -csph_balance_threshold 1.001
/usr/bin/python3 - "$out/n3/run.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"disk_in_gas on 3 ranks: {r['repartitions']} repartitions, imbalance {r['imbalance_initial']} -> {r['imbalance_final']} (max {r['imbalance_max']}), energy drift {r['energy_drift']:.2e}")
sys.exit(0 if r["repartitions"] >= 1 and abs(r["energy_drift"]) < 1e-5 else 1)
PY
