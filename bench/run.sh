#!/usr/bin/env bash
# Benchmarks print figures; they are never timed tests. Filled in per stage.
set -euo pipefail
echo "oxfric benchmarks: $1"
bindir="$(dirname "$1")"
# SPH: particle-steps/s, neighbours, memory and pairs/s for A3000/A1500/A1000 on 1 and 2 threads
if [ -x "$bindir/sph_bench" ]; then "$bindir/sph_bench"; fi
