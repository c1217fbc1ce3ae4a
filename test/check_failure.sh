#!/usr/bin/env bash
# Provokes a failure (CFL = 5 on Sod, 2 ranks) and checks the failure handling: exit code 3, one
# "csph: run failed" line naming the particle (id, position, state), time and step; run.json
# marked failed; the snapshots written before the failure intact (t = 0 readable) plus a final
# snapshot in the XDMF series; a checkpoint of the last good state that restarts (CFL 0.3).
# Both provoked failures run with -csph_step_retries 0: the default redoes a failed step with half
# the step up to 4 times, which carries Sod at CFL 5 further and LeBlanc (total energy, acoustic
# solver) to its end; that LeBlanc run is checked last (it must finish and report its retries).
set -u
exe=$1; case=$2; out=$3
rm -rf "$out"
err=$(mpiexec -n 2 "$exe" -options_file "$case" -csph_cfl 5 -csph_step_retries 0 -csph_output "$out" -csph_progress 0 -csph_reconstruction none -csph_correction none 2>&1 >/dev/null); rc=$?
fail=0
echo "$err"
[ $rc -eq 3 ] || { echo "FAIL: exit code $rc, expected 3"; fail=1; }
[ "$(printf "%s\n" "$err" | grep -c "^csph")" -eq 1 ] || { echo "FAIL: expected one csph line on stderr (mpiexec adds its own)"; fail=1; }
for want in "csph: run failed at t = " "(step " "particle id " "rho = " "e = " "U = (" "checkpoint.h5"; do
  printf '%s' "$err" | grep -qF -- "$want" || { echo "FAIL: message lacks '$want'"; fail=1; }
done
grep -q '"status": "failed: ' "$out/run.json" || { echo "FAIL: run.json not marked failed"; fail=1; }
/usr/bin/python3 - "$out" <<'PY' || fail=1
import sys, glob, h5py, re
out = sys.argv[1]
snaps = sorted(glob.glob(f"{out}/snap_*.h5"))
assert len(snaps) >= 2, f"expected the t=0 snapshot and a final one, got {snaps}"
with h5py.File(snaps[0]) as f:
    assert f.attrs["time"] == 0.0 and (f["density"][:] > 0).all(), "t = 0 snapshot damaged"
xmf = open(glob.glob(f"{out}/*.xmf")[0]).read()
assert len(re.findall("<Time Value", xmf)) == len(snaps), "XDMF does not list every snapshot"
with h5py.File(f"{out}/checkpoint.h5") as f:
    assert f["state"].shape[1] == 7  # x, y, U_x, U_y, eps, E and the dual form's e (-csph_energy dual)
print(f"failure output ok: {len(snaps)} snapshots, checkpoint at t = {h5py.File(out + '/checkpoint.h5').attrs['time']}")
PY
mpiexec -n 2 "$exe" -options_file "$case" -csph_restart "$out/checkpoint.h5" -csph_output "$out" -csph_t_end 0.01 -csph_progress 0 -csph_reconstruction none -csph_correction none > /dev/null || { echo "FAIL: restart from the last good state"; fail=1; }

# The first bad state appears inside a step (LeBlanc with the total-energy form and the acoustic
# solver: e < 0 at the end of step 1). The state that ends a step is checked before it becomes
# the last good state, so the checkpoint holds the admissible start of that step (issue 9: it
# once held the bad state, and a restart with a smaller CFL failed identically); a restart from
# it with a smaller CFL runs on, and drops the failed snapshot from the series.
lb="$(dirname "$case")/leblanc.opts"
rm -rf "$out/lb"
mpiexec -n 2 "$exe" -options_file "$lb" -csph_energy total -csph_riemann acoustic -csph_step_retries 0 -csph_t_end 0.5 -csph_output "$out/lb" -csph_progress 0 > /dev/null 2>&1; rc=$?
[ $rc -eq 3 ] || { echo "FAIL: LeBlanc (total energy, acoustic) exit code $rc, expected 3"; fail=1; }
/usr/bin/python3 - "$out/lb" <<'PY' || fail=1
import sys, h5py, numpy as np
with h5py.File(sys.argv[1] + "/checkpoint.h5") as f:
    s = f["state"][:]
    e = s[:, 5] - 0.5 * (s[:, 2] ** 2 + s[:, 3] ** 2)
    print(f"LeBlanc failure: checkpoint at t = {f.attrs['time']}, min e = {e.min():.3e}, {f.attrs['snapshots']} snapshot(s) listed")
    assert e.min() >= 0 and np.isfinite(s).all(), "the checkpoint holds an inadmissible state"
PY
mpiexec -n 2 "$exe" -options_file "$lb" -csph_energy total -csph_riemann acoustic -csph_t_end 0.02 -csph_cfl 0.02 -csph_output "$out/lb" -csph_progress 0 -csph_restart "$out/lb/checkpoint.h5" > /dev/null || { echo "FAIL: restart of LeBlanc from the last good state with CFL 0.02"; fail=1; }
/usr/bin/python3 - "$out/lb" <<'PY' || fail=1
import sys, re
times = [float(t) for t in re.findall(r'<Time Value="([^"]+)"', open(sys.argv[1] + "/leblanc.xmf").read())]
print(f"after the restart the series holds {len(times)} snapshots at increasing times: {times[:3]} ...")
assert all(b > a for a, b in zip(times, times[1:])), "a snapshot time repeats (the failed snapshot stayed in the series)"
PY
rm -rf "$out/lbr"
mpiexec -n 2 "$exe" -options_file "$lb" -csph_energy total -csph_riemann acoustic -csph_t_end 0.5 -csph_output "$out/lbr" -csph_progress 0 > /dev/null 2>&1 || { echo "FAIL: LeBlanc (total energy, acoustic) with the default step retries did not finish"; fail=1; }
/usr/bin/python3 - "$out/lbr" <<'PY' || fail=1
import sys, json
r = json.load(open(sys.argv[1] + "/run.json"))
print(f"LeBlanc with step retries: {r['status']}, {r['steps']} steps, {r['step_retries']} retried")
assert r["status"] == "finished" and r["step_retries"] > 0, "expected a finished run that retried a step"
PY
exit $fail
