#!/usr/bin/env bash
# Benchmarks print figures; they are never timed tests. Filled in per stage.
set -euo pipefail
echo "oxfric benchmarks: $1"
