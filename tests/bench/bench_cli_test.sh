#!/usr/bin/env bash
# ./run bench's bad input: one line on stderr naming what was wrong and what is allowed, exit 2,
# before anything is measured (so this test times nothing).
#   tests/bench/bench_cli_test.sh BUILD_DIR
set -uo pipefail
bench="$(dirname "${BASH_SOURCE[0]}")/bench.sh"
build="$1"
failed=0
# expect FRAGMENT ARGS...: exit 2, exactly one line on stderr, containing FRAGMENT
expect() {
  local fragment="$1" err rc
  shift
  err=$("$bench" "$build" "$@" 2>&1 >/dev/null)
  rc=$?
  if [ "$rc" -ne 2 ] || [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ] || [[ "$err" != *"$fragment"* ]]; then
    echo "FAIL: bench.sh $* -> exit $rc, stderr: $err (expected exit 2 and one line with '$fragment')"
    failed=1
  fi
}
expect "bad value '1920' for --size: allowed WxH" --size 1920
expect "bad value '0x1080' for --size" --size 0x1080
expect "bad value '1920x99999' for --size" --size 1920x99999
expect "bad value 'axb' for --size" --presets --size axb
expect "--size needs a value" --size
expect "unknown flag '--fast' (allowed: " --window --fast
expect "bad value '0' for --seconds" --window --seconds 0
expect "bad value 'x' for --frames" --frames x
expect "unknown demo 'lightning' (allowed: " --window lightning
expect "one mode each" --window --presets
expect "--idle measures 1280x720 windows" --idle --size 1920x1080
[ "$failed" -eq 0 ] && echo "bench: every bad argument gave one line and exit 2"
exit "$failed"
