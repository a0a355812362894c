#!/usr/bin/env bash
# Benchmarks print figures; they are never timed tests.
#   bash bench/run.sh build/bin/oxfric
# Longer error-against-run-time studies: bench/probe_convergence.sh, bench/sph_convergence.sh.
set -euo pipefail
OXFRIC=$1
ROOT=$(cd "$(dirname "$0")/.." && pwd)
echo "oxfric benchmarks: $OXFRIC ($("$OXFRIC" --version))"
bindir="$(dirname "$OXFRIC")"

# Probe: wall time of the paper-size scan (6000 on 384000 atoms, ~970 energy points) on 1 and
# 2 MPI ranks, and the per-point cost.
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
for np in 1 2; do
  launch=""
  [ "$np" -gt 1 ] && launch="mpirun --allow-run-as-root --oversubscribe -np $np"
  t0=$(date +%s.%N)
  $launch "$OXFRIC" -q probe --scene "$ROOT/data/scenes/probe-paper.yaml" --out "$WORK/p$np"
  t1=$(date +%s.%N)
  pts=$(sed -n 's/^  energy_evaluations: //p' "$WORK/p$np/probe.yaml")
  atoms=$(sed -n 's/^  lower_atoms_evaluated: //p' "$WORK/p$np/probe.yaml")
  printf "probe paper size, %d rank(s): %.1f s wall, %s energy points (%.1f ms each), %s lower atoms evaluated\n" \
    "$np" "$(echo "$t1 - $t0" | bc)" "$pts" "$(echo "($t1 - $t0) * 1000 / $pts" | bc -l)" "$atoms"
done

# SPH: particle-steps/s, neighbours, memory and pairs/s for A3000/A1500/A1000 on 1 and 2 threads
if [ -x "$bindir/sph_bench" ]; then "$bindir/sph_bench"; fi
