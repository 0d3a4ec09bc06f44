#!/usr/bin/env bash
# CI check (ctest mutations.apply): every deliberate bug in tests/mutations/ still applies
# to the source tree and has its header, so `./run mutations` keeps meaning something when
# the code it mutates changes. It applies nothing (git apply --check).
#   check_apply.sh SOURCE_DIR
set -uo pipefail
root="${1:?usage: check_apply.sh SOURCE_DIR}"
dir="$root/tests/mutations"
status=0 count=0
for p in "$dir"/*.patch; do
  [ -e "$p" ] || continue
  count=$((count + 1))
  for field in Mutation Build Tests; do
    if ! grep -q "^$field: *[^ ]" "$p"; then
      echo "FAIL $(basename "$p"): no '$field:' header line"
      status=1
    fi
  done
  if out="$(cd "$root" && git apply --check "$p" 2>&1)"; then
    echo "ok   $(basename "$p")"
  else
    echo "FAIL $(basename "$p") no longer applies (refresh it against the code it mutates): $out"
    status=1
  fi
done
if [ "$count" -lt 20 ]; then
  echo "FAIL only $count patches in $dir (at least 20 expected)"
  status=1
fi
exit "$status"
