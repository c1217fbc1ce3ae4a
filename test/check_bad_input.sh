#!/usr/bin/env bash
# Each bad input must give exit code 2, a single line "csph: error: ..." that names the option
# and the bad value, and leave an earlier run's output untouched.
set -u
exe=$1; src=$2; out=$3
case=$src/cases/sod_planar.opts
rm -rf "$out"; mkdir -p "$out/keep"
echo "earlier run" > "$out/keep/snap_0000.h5"
fail=0
check() { # expected-substring, args...
  local want=$1; shift
  local err rc
  err=$("$exe" -options_file "$case" -csph_output "$out/keep" -csph_progress 0 "$@" 2>&1 >/dev/null); rc=$?
  local lines; lines=$(printf '%s\n' "$err" | grep -c .)
  if [ $rc -ne 2 ] || [ "$lines" -ne 1 ] || ! printf '%s' "$err" | grep -qF -- "$want" || ! printf '%s' "$err" | grep -q '^csph: error: '; then
    echo "FAIL ($*): rc=$rc, $lines lines: $err"; fail=1
  else
    echo "ok   ($*): $err"
  fi
}
check "-csph_scheme: unknown value 'nonsense'" -csph_scheme nonsense
check "-csph_geometry: unknown value 'spherical'" -csph_geometry spherical
check "-csph_body0_material: unknown material 'steel'" -csph_body0_material steel
check "-csph_material_gas_eos: unknown value 'vdw'" -csph_material_gas_eos vdw
check "-csph_body1_rho: must be > 0, got -1" -csph_body1_rho -1
check "-csph_body0_p: must be > 0, got 0" -csph_body0_p 0
check "-csph_dx: must be > 0, got 0" -csph_dx 0
check "-csph_body1_dx: must be > 0, got -0.1" -csph_body1_dx -0.1
check "body 1 overlaps body 0" -csph_body1_box 0.4,1,0,0.02
check "-csph_kernel: unknown value 'gauss'" -csph_kernel gauss
check "-csph_bc_xlo: unknown value 'sticky'" -csph_bc_xlo sticky
check "-csph_output: cannot write to '$src/README.md/x'" -csph_output "$src/README.md/x"
# nothing written over
if [ "$(cat "$out/keep/snap_0000.h5")" != "earlier run" ] || [ "$(ls "$out/keep")" != "snap_0000.h5" ]; then
  echo "FAIL: earlier output was touched: $(ls "$out/keep")"; fail=1
fi
exit $fail
