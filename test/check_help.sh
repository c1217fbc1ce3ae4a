#!/usr/bin/env bash
# -help must list every -csph_ option the sources read, with its default (PETSc prints <value>).
set -u
exe=$1; src=$2
help=$("$exe" -help -options_file "$src/cases/sod_planar.opts" 2>&1)
fail=0
for opt in $(grep -rhoE '"-csph_[a-z_]+"' "$src/src" | tr -d '"' | sort -u); do
  if ! printf '%s\n' "$help" | grep -qE -- "^ *$opt <"; then echo "missing from -help: $opt"; fail=1; fi
done
# options built from a material or body name
for opt in -csph_material_gas_gamma -csph_material_gas_eos -csph_body0_rho -csph_body1_box -csph_body0_velocity; do
  printf '%s\n' "$help" | grep -qE -- "^ *$opt <" || { echo "missing from -help: $opt"; fail=1; }
done
[ $fail -eq 0 ] && echo "help: all $(grep -rhoE '"-csph_[a-z_]+"' "$src/src" | sort -u | wc -l) fixed-name options listed"
exit $fail
