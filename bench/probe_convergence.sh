#!/usr/bin/env bash
# Error against run time for the probe: k_x, k_y, z_min at several system sizes and
# Coulomb settings against wall time, with the paper-size DSF run and a PPPM run as
# references. Prints a Markdown table (docs/probe-convergence.md holds a copy).
#   bash bench/probe_convergence.sh [build/bin/oxfric] [ranks]
# FULL=1 adds PPPM at the paper size (~10 min); ONLY=<run name> runs one row.
set -euo pipefail
OXFRIC=${1:-build/bin/oxfric}
RANKS=${2:-1}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
LAUNCH=""
[ "$RANKS" -gt 1 ] && LAUNCH="mpirun --allow-run-as-root --oversubscribe -np $RANKS"

scene() {  # name upper lower coulomb-yaml
  cat > "$WORK/$1.yaml" <<YAML
schema: oxfric/probe-scene
version: 1
name: $1
cif: $ROOT/data/crystals/corundum.cif
forcefield: $ROOT/data/forcefields/clayff.yaml
upper_cells: $2
lower_cells: $3
z_scan: {start: 0.40, stop: 0.80, step: 0.01}
lateral_scan: {half_range: 0.50, step: 0.02}
fit_window: 0.50
fit_windows: [0.20, 0.50]
interaction: $4
YAML
}
val() { sed -n "s/^$2: {value: \([^,]*\), error: \([^,]*\),.*/\1 \2/p" "$1"; }
percell() { sed -n "/^per_surface_cell:/,/^[a-z]/s/^  $2: {value: \([^,]*\), error: \([^,]*\),.*/\1 \2/p" "$1"; }

echo "| run | upper / lower cells | Coulomb | atoms evaluated | k_x per cell (eV/A^2) | k_y per cell (eV/A^2) | z_min (A) | wall (s) |"
echo "|---|---|---|---|---|---|---|---|"
run() {  # name upper lower coulomb-yaml label
  if [ -n "${ONLY:-}" ] && [ "$1" != "$ONLY" ]; then return; fi
  scene "$1" "$2" "$3" "$4"
  local t0 t1
  t0=$(date +%s.%N)
  $LAUNCH "$OXFRIC" -q probe --scene "$WORK/$1.yaml" --out "$WORK/$1" >/dev/null 2>"$WORK/$1.err" || { echo "| $1 | failed: $(tail -1 "$WORK/$1.err") |"; return; }
  t1=$(date +%s.%N)
  local p="$WORK/$1/probe.yaml"
  read -r kx kxe < <(percell "$p" k_x)
  read -r ky kye < <(percell "$p" k_y)
  read -r z ze < <(sed -n "s/^  atom_planes: {value: \([^,]*\), error: \([^,]*\),.*/\1 \2/p" "$p")
  local n; n=$(sed -n 's/^  lower_atoms_evaluated: //p' "$p"); local u; u=$(sed -n 's/^  upper_atoms: //p' "$p")
  printf "| %s | %s / %s | %s | %s | %.4f ± %.4f | %.4f ± %.4f | %.3f ± %.3f | %.1f |\n" \
    "$1" "$2" "$3" "$5" "$((n + u))" "$kx" "$kxe" "$ky" "$kye" "$z" "$ze" "$(echo "$t1 - $t0" | bc)"
}
DSF12='{lj_cutoff: 12.0, coulomb: {method: dsf, cutoff: 12.0, alpha: 0.2}}'
run s1-dsf12 "[2, 1, 1]" "[6, 3, 2]" "$DSF12" "DSF 12 A"
run s2-dsf12 "[4, 2, 1]" "[12, 6, 2]" "$DSF12" "DSF 12 A"
run s3-dsf12 "[10, 5, 2]" "[40, 20, 8]" "$DSF12" "DSF 12 A (paper size)"
run s2-dsf8 "[4, 2, 1]" "[12, 6, 2]" '{lj_cutoff: 8.0, coulomb: {method: dsf, cutoff: 8.0, alpha: 0.25}}' "DSF 8 A"
run s2-dsf10 "[4, 2, 1]" "[12, 6, 2]" '{lj_cutoff: 10.0, coulomb: {method: dsf, cutoff: 10.0, alpha: 0.2}}' "DSF 10 A"
run s2-dsf16 "[4, 2, 1]" "[12, 6, 2]" '{lj_cutoff: 12.0, coulomb: {method: dsf, cutoff: 16.0, alpha: 0.15}}' "DSF 16 A"
run s2-dsf24 "[4, 2, 1]" "[12, 6, 2]" '{lj_cutoff: 12.0, coulomb: {method: dsf, cutoff: 24.0, alpha: 0.1}}' "DSF 24 A"
run s2-pppm "[4, 2, 1]" "[12, 6, 2]" '{lj_cutoff: 12.0, coulomb: {method: pppm, cutoff: 12.0, accuracy: 1.0e-5}}' "PPPM 1e-5 (reference)"
if [ "${FULL:-0}" = 1 ]; then
  # ~10 minutes: PPPM on the full 390 000-atom paper-size system (no trimming possible).
  run s3-pppm "[10, 5, 2]" "[40, 20, 8]" '{lj_cutoff: 12.0, coulomb: {method: pppm, cutoff: 12.0, accuracy: 1.0e-5}}' "PPPM 1e-5, paper size"
fi
