#!/usr/bin/env bash
# The mutation check (docs/testing.md "Mutation check"): one deliberate mistake at a time from
# tests/mutation/mutants.tsv, an incremental rebuild in a dedicated build folder, the tests the
# row names (or --fast / --full), and a markdown table mistake -> failing tests. Not part of CI.
#
#   tests/mutation/run.sh                     # every mutant, each with its own ctest regex
#   tests/mutation/run.sh kernel_norm ...     # the named mutants only
#   tests/mutation/run.sh --fast --first      # the 'fast' label per mutant, stop at the first failure
#   tests/mutation/run.sh --full              # build everything and run the whole suite per mutant
#   tests/mutation/run.sh --list              # check that every row applies exactly once
#   tests/mutation/run.sh --in-place ...      # mutate this checkout instead of a scratch copy
#
# By default the mutants are applied to a scratch git worktree of HEAD in
# build-mutation/tree (built in build-mutation/tree/build-mutation, the same layout as a
# checkout, so a compiler cache hits), never to this checkout: commit what should be checked.
# With --in-place the checkout itself is changed, one file at a time, and always put back: the
# file is backed up under the build folder first and the trap below restores any backup a killed
# run left. Either way the run ends by checking that git diff, git status and every mutated
# file are what they were before. Other options go to tests/mutation/mutate.py (--help): --out
# FILE (default BUILD/mutation/results.md), --jobs N, --timeout S, --no-baseline, --first.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
case " $* " in
  *" --help "*|*" -h "*|*" --list "*) exec python3 "$here/mutate.py" "$@" ;;
esac

in_place=0
args=()
for a in "$@"; do
  if [[ "$a" == --in-place ]]; then in_place=1; else args+=("$a"); fi
done

configure() {  # configure SOURCE BUILD
  [[ -f "$2/CMakeCache.txt" ]] && return 0
  local launcher=()
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S "$1" -B "$2" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
}

if ((in_place)); then
  tree="$root"
  build="$root/build-mutation"
else
  tree="$root/build-mutation/tree"
  build="$tree/build-mutation"
  head="$(git -C "$root" rev-parse HEAD)"
  if [[ ! -e "$tree/.git" ]]; then
    mkdir -p "$root/build-mutation"
    git -C "$root" worktree add --detach "$tree" "$head" >/dev/null
  else
    git -C "$tree" checkout --quiet --force --detach "$head"
  fi
  git -C "$tree" clean -fdq -e build-mutation
  if [[ -n "$(git -C "$root" status --porcelain --untracked-files=no)" ]]; then
    echo "note: uncommitted changes in $root are not in the check (it runs on HEAD $(git -C "$root" rev-parse --short HEAD))" >&2
  fi
fi

restore() { python3 "$here/mutate.py" --tree "$tree" --build "$build" --restore; }
trap restore EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
restore  # a previous run that was killed left its backup: put it back first
configure "$tree" "$build"
python3 "$here/mutate.py" --tree "$tree" --build "$build" "${args[@]}"
