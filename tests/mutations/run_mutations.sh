#!/usr/bin/env bash
# Deliberate bugs as a standing check: applies each tests/mutations/*.patch to a
# scratch git worktree, rebuilds what the patch names incrementally, runs the tests it names,
# and prints a table: patch, killed or survived, by which test. Every patch must be killed.
#
#   tests/mutations/run_mutations.sh [NAME...]   (./run mutations calls it)
#
# A patch starts with a header that `git apply` ignores (it stops at the first "diff --git"):
#   Mutation: what mistake it plants, in a few words
#   Build: the targets to rebuild (unit_tests, render_tests, a demo...), or none (a shader)
#   Tests: a ctest -R regular expression (the tests that should kill it)
#
# The scratch tree is build/mutations/src (a detached worktree of HEAD plus the uncommitted
# changes to tracked files), built in build/mutations/build. Both are kept between runs, so
# only the first run builds everything; after that each patch costs the files it touches.
# MUTATIONS_NO_BASELINE=1 skips the check that the selected tests pass without any patch.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
dir="$root/tests/mutations"
work="$root/build/mutations"
src="$work/src"
bld="$work/build"
jobs="$(nproc)"

header() { sed -n "s/^$2: *//p" "$1" | head -n 1; }

patches=()
if [ $# -eq 0 ]; then
  for p in "$dir"/*.patch; do patches+=("$p"); done
else
  for n in "$@"; do
    p="$dir/${n%.patch}.patch"
    [ -f "$p" ] || { echo "mutations: no patch $p (see ls tests/mutations)" >&2; exit 2; }
    patches+=("$p")
  done
fi
for p in "${patches[@]}"; do
  for field in Mutation Build Tests; do
    [ -n "$(header "$p" "$field")" ] || { echo "mutations: $(basename "$p") has no '$field:' header line" >&2; exit 2; }
  done
done

# The scratch worktree, at HEAD plus the working tree's changes to tracked files.
rev="$(git -C "$root" stash create 2>/dev/null || true)"
rev="${rev:-$(git -C "$root" rev-parse HEAD)}"
mkdir -p "$work"
if [ ! -e "$src/.git" ]; then
  git -C "$root" worktree prune  # a scratch tree removed with build/ leaves its registration behind
  git -C "$root" worktree add -q --detach "$src" "$rev"
else
  git -C "$src" checkout -q --detach -f "$rev"
fi
if [ ! -f "$bld/CMakeCache.txt" ]; then
  cmake -S "$src" -B "$bld" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
echo "mutations: building the scratch tree ($src, $(git -C "$src" rev-parse --short HEAD))"
cmake --build "$bld" -j"$jobs" -- --no-print-directory >/dev/null || cmake --build "$bld" -j1

log="$work/logs"
rm -rf "$log"
mkdir -p "$log"

# The selected tests pass on the unpatched tree, or a "killed" would mean nothing.
if [ "${MUTATIONS_NO_BASELINE:-0}" != 1 ]; then
  union="$(for p in "${patches[@]}"; do header "$p" Tests; done | sort -u | paste -sd '|')"
  echo "mutations: baseline, the selected tests without any patch"
  if ! ctest --test-dir "$bld" -R "$union" -j"$jobs" >"$log/baseline.log" 2>&1; then
    echo "mutations: the unpatched tree fails its own tests; see $log/baseline.log" >&2
    grep -A100 'The following tests FAILED' "$log/baseline.log" >&2 || true
    exit 1
  fi
fi

rows=()
survived=0
failed=0
for p in "${patches[@]}"; do
  name="$(basename "$p" .patch)"
  what="$(header "$p" Mutation)"
  targets="$(header "$p" Build)"
  tests="$(header "$p" Tests)"
  echo "mutations: $name — $what"
  verdict="" by=""
  if ! git -C "$src" apply "$p" 2>"$log/$name.apply.log"; then
    verdict="DOES NOT APPLY"
    failed=$((failed + 1))
  else
    if [ "$targets" != none ] && ! cmake --build "$bld" -j"$jobs" --target $targets >"$log/$name.build.log" 2>&1; then
      verdict="BUILD FAILED"  # a mutation must compile: fix the patch
      failed=$((failed + 1))
    elif ctest --test-dir "$bld" -R "$tests" -j"$jobs" --timeout 600 >"$log/$name.log" 2>&1; then
      if grep -q 'No tests were found' "$log/$name.log"; then
        verdict="NO TESTS"  # the Tests: expression matches nothing: fix the patch's header
        failed=$((failed + 1))
      else
        verdict="SURVIVED"
        survived=$((survived + 1))
      fi
    else
      verdict="killed"
      by="$(sed -n '/The following tests FAILED/,$p' "$log/$name.log" |
            sed -nE 's/^[[:space:]]*[0-9]+ - ([^ ]+).*/\1/p' | paste -sd ' ')"
      [ -n "$by" ] || by="(ctest failed: see $log/$name.log)"
    fi
    git -C "$src" apply -R "$p"
    # Put the unpatched binaries back before the next patch runs its tests.
    if [ "$targets" != none ]; then cmake --build "$bld" -j"$jobs" --target $targets >>"$log/$name.build.log" 2>&1; fi
  fi
  rows+=("$name"$'\t'"$verdict"$'\t'"$by")
done

echo
printf '%-40s %-15s %s\n' "patch" "verdict" "killed by"
printf '%-40s %-15s %s\n' "-----" "-------" "---------"
for r in "${rows[@]}"; do
  IFS=$'\t' read -r n v b <<<"$r"
  printf '%-40s %-15s %s\n' "$n" "$v" "$b"
done
echo
total=${#patches[@]}
echo "mutations: $((total - survived - failed)) of $total killed, $survived survived, $failed broken (logs in $log)"
[ "$survived" -eq 0 ] && [ "$failed" -eq 0 ]
