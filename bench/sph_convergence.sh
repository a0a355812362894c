#!/usr/bin/env bash
# Error against run time for the SPH stage: the friction coefficient (mean of F_fri/F_nor
# with its block-averaging error), the RMS friction force and the mean normal force against
# wall time, for the time step, the kernel cut-off, the run length and the resolution
# (A3000 -> A1500). Uses the paper's own k (data/presets/paper-k.yaml). Prints Markdown.
#   bash bench/sph_convergence.sh [build/bin/oxfric]      (~15-30 min on 2 cores)
set -euo pipefail
OXFRIC=${1:-build/bin/oxfric}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
for sys in A3000 A1500; do
  "$OXFRIC" -q coarsegrain --k "$ROOT/data/presets/paper-k.yaml" --system "$ROOT/data/systems/$sys.yaml" \
    --out "$WORK/$sys.yaml"
done
get() {  # file block key -> value
  sed -n "/^$2:/,/^[a-z_]*:/s/^  $3: //p" "$1" | head -n 1
}
echo "| run | system | setting | COF (mean of ratios) | COF (ratio of means) | F_fri rms (N) | F_nor mean (N) | steps | wall (s) |"
echo "|---|---|---|---|---|---|---|---|---|"
run() {  # name system label --set ...
  local name=$1 sys=$2 label=$3
  shift 3
  local sets=()
  for s in "$@"; do sets+=(--set "$s"); done
  if ! "$OXFRIC" -q sph --params "$WORK/$sys.yaml" --scene "$ROOT/data/scenes/sph-default.yaml" \
      --out "$WORK/$name" --set progress=false "${sets[@]}" 2>"$WORK/$name.err"; then
    echo "| $name | $sys | $label | failed: $(tail -n 1 "$WORK/$name.err") |"
    return
  fi
  local f="$WORK/$name/summary.yaml"
  printf "| %s | %s | %s | %.3e ± %.1e | %.3e ± %.1e | %.3e | %.4e ± %.1e | %s | %.0f |\n" "$name" "$sys" "$label" \
    "$(get "$f" friction_coefficient value)" "$(get "$f" friction_coefficient error)" \
    "$(get "$f" friction_coefficient ratio_of_means)" "$(get "$f" friction_coefficient ratio_of_means_error)" \
    "$(get "$f" friction_force rms)" "$(get "$f" normal_force value)" "$(get "$f" normal_force error)" \
    "$(sed -n 's/^integration_steps: //p' "$f")" "$(sed -n 's/^wall_time: {value: \([^,]*\),.*/\1/p' "$f")"
}
SHORT=(settle_distance=2e-6 slide_distance=5e-6)
run ref        A3000 "default (cfl 0.35, cut-off 2.5 h), 5 um" "${SHORT[@]}"
run dt-half    A3000 "cfl 0.175 (half the step)" "${SHORT[@]}" cfl=0.175
run cut-2.0    A3000 "cut-off 2.0 h" "${SHORT[@]}" cutoff=2.0
run cut-3.0    A3000 "cut-off 3.0 h" "${SHORT[@]}" cutoff=3.0
run len-2.5    A3000 "2.5 um slid" settle_distance=2e-6 slide_distance=2.5e-6
run len-10     A3000 "10 um slid" settle_distance=2e-6 slide_distance=1e-5
run len-20     A3000 "20 um slid" settle_distance=2e-6 slide_distance=2e-5
run res-A1500  A1500 "finer particles (A1500), 5 um" "${SHORT[@]}"
