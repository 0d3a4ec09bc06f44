#!/usr/bin/env bash
# ./run bench: each demo's heavy presets against the bare program that draws the same picture
# (tests/bench/bare_*.cpp), measured in one run and alternated — demo without the UI, baseline,
# demo with the UI, then the next round — so that a machine whose speed drifts (other users,
# thermal limits) moves both sides of each ratio alike. Figures are medians over the rounds.
#   tests/bench/bench.sh BUILD_DIR [--rounds R] [--frames N] [--before OLD_BUILD_DIR] [DEMO...]
#   tests/bench/bench.sh BUILD_DIR --idle [--seconds S] [--before OLD_BUILD_DIR] [DEMO...]
#   tests/bench/bench.sh BUILD_DIR --presets [--frames N] [DEMO...]
#   tests/bench/bench.sh BUILD_DIR --instructions [--before OLD_BUILD_DIR] [DEMO...]
# --presets times every preset of every demo with the UI on (the issue's "every preset <= 8 ms"),
# one run each, and marks those over 8 ms.
# --instructions counts, instead of timing: the instructions a frame executes (valgrind's
# callgrind; llvmpipe on this thread, LP_NUM_THREADS=0, shader cache off; a run of 13 frames
# minus a run of 3, over 10), demo UI off, UI on and baseline. The same count on any machine,
# whatever its load: it shows what a change to a shader or the framework saves, ~2 min a row.
# --before adds another build's demos (e.g. main's) to the same rounds: a before/after table
# measured in one run, against the same baselines.
set -euo pipefail
build="$1"
shift
rounds=5 frames=200 idle=0 seconds=10 before="" presets=0 instructions=0
demos=()
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --frames) frames="$2"; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    --idle) idle=1; shift ;;
    --presets) presets=1; shift ;;
    --instructions) instructions=1; shift ;;
    --before) before="$2"; shift 2 ;;
    -*) echo "bench: unknown flag '$1' (allowed: --rounds R, --frames N, --idle, --presets, --instructions, --seconds S, --before DIR)" >&2; exit 2 ;;
    *) demos+=("$1"); shift ;;
  esac
done
bin="$build/bin"

# demo | preset name | demo arguments | baseline | baseline arguments
cases=(
  "homogeneous|default||bare_homogeneous|"
  "transforms|default||bare_transforms|"
  "projections|perspective|--preset perspective|bare_projections|--preset perspective"
  "rotations|interpolate-all|--preset interpolate-all|bare_rotations|--preset interpolate-all"
  "lighting|default|--preset default|bare_lighting|--preset default"
  "lighting|four-panels|--preset four-panels|bare_lighting|--preset four-panels"
  "shading|phong single|--set layout=single --set shading=phong|bare_shading|"
)
wanted() { [ ${#demos[@]} -eq 0 ] || [[ " ${demos[*]} " == *" $1 "* ]]; }

machine() {
  local cpu renderer
  cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
  echo "machine: $cpu, $(nproc) cores available, load average $(cut -d' ' -f1-3 /proc/loadavg)"
}

if [ "$idle" -eq 1 ]; then
  # Idle CPU: each demo in a window under Xvfb, left alone; the CPU time it uses between
  # 4 s after its start (set-up and first frames done, even on a loaded machine) and 4 + S s,
  # from /proc/PID/stat.
  command -v xvfb-run >/dev/null || { echo "bench: --idle needs xvfb-run (apt-get install xvfb xauth)" >&2; exit 1; }
  machine
  printf '%-8s %-12s %10s %16s\n' build demo "idle CPU" "frames drawn"
  tick=$(getconf CLK_TCK)
  for d in homogeneous transforms projections rotations lighting shading; do
    wanted "$d" || continue
    for b in "$build" ${before:+"$before"}; do
      log=$(mktemp)
      quit=1  # an older build without --quit-after runs until it is killed
      "$b/bin/$d" --help | grep -q -- --quit-after || quit=0
      xvfb-run -a -s "-screen 0 1280x720x24" bash -c '
        if [ "$4" = 1 ]; then "$1" --quit-after "$(( $2 + 5 ))" --size 1280x720 > "$3" 2>&1 &
        else "$1" --size 1280x720 > "$3" 2>&1 & fi
        pid=$!
        sleep 4
        t0=$(awk "{print \$14 + \$15}" /proc/$pid/stat)
        sleep "$2"
        t1=$(awk "{print \$14 + \$15}" /proc/$pid/stat)
        [ "$4" = 1 ] || kill $pid
        wait $pid
        echo "ticks $t0 $t1" >> "$3"' _ "$b/bin/$d" "$seconds" "$log" "$quit" || true
      read -r _ t0 t1 < <(grep '^ticks' "$log")
      drawn=$(sed -n 's/.*: \([0-9]*\) frames drawn.*/\1/p' "$log")
      awk -v w="$([ "$b" = "$build" ] && echo after || echo before)" -v d="$d" -v a="$t0" -v b="$t1" -v hz="$tick" -v s="$seconds" -v n="${drawn:-?}" \
        'BEGIN { printf "%-8s %-12s %9.1f%% %16s\n", w, d, 100 * (b - a) / hz / s, n " in " s + 5 " s" }'
      rm -f "$log"
    done
  done
  exit 0
fi

if [ "$presets" -eq 1 ]; then
  # Every preset, UI on, 1280x720, one run of N frames each (default 100).
  [ "$frames" -eq 200 ] && frames=100
  machine
  printf '%-12s %-22s %9s %9s %9s\n' demo preset median p95 CPU
  over=0 total=0
  for d in homogeneous transforms projections rotations lighting shading; do
    wanted "$d" || continue
    while read -r p _; do
      [ -n "$p" ] || continue
      read -r m p95 c < <("$bin/$d" --preset "$p" --bench "$frames" --size 1280x720 |
        awk '/frame time median/ {m = $4} /frame time p95/ {q = $4} /CPU per frame/ {c = $6} END {print m, q, c}')
      total=$((total + 1))
      flag=""
      if awk -v m="$m" 'BEGIN { exit !(m > 8.0) }'; then flag="  over 8 ms"; over=$((over + 1)); fi
      printf '%-12s %-22s %6.2f ms %6.2f ms %6.2f ms%s\n' "$d" "$p" "$m" "$p95" "$c" "$flag"
    done < <("$bin/$d" --list-presets)
  done
  echo "$over of $total presets over 8 ms (median, UI on)"
  exit 0
fi

if [ "$instructions" -eq 1 ]; then
  command -v valgrind >/dev/null || { echo "bench: --instructions needs valgrind (apt-get install valgrind)" >&2; exit 1; }
  # Instructions per frame of one command: callgrind's total for 13 frames minus that for 3, over 10.
  count() {
    local n a b
    for n in 3 13; do
      MESA_SHADER_CACHE_DISABLE=true LP_NUM_THREADS=0 valgrind --tool=callgrind --smc-check=all-non-file \
        --callgrind-out-file=/dev/null "$@" --bench "$n" 2>&1 >/dev/null | sed -n 's/.*Collected : *//p'
    done | { read -r a; read -r b; echo $(((b - a) / 10)); }
  }
  machine
  echo "instructions a frame (millions; callgrind, llvmpipe on one thread), 1280x720; ratio: demo / baseline"
  printf '%-7s %-12s %-16s %9s %9s %9s %7s %9s\n' build demo preset "UI off" "UI on" baseline ratio "UI cost"
  for c in "${cases[@]}"; do
    IFS='|' read -r demo preset dargs base bargs <<<"$c"
    wanted "$demo" || continue
    # shellcheck disable=SC2086  # the arguments are words
    bare=$(count "$bin/$base" $bargs)
    for b in "$build" ${before:+"$before"}; do
      # shellcheck disable=SC2086
      off=$(count "$b/bin/$demo" --offscreen $dargs --no-ui)
      # shellcheck disable=SC2086
      on=$(count "$b/bin/$demo" --offscreen $dargs)
      awk -v w="$([ "$b" = "$build" ] && echo after || echo before)" -v d="$demo" -v p="$preset" -v o="$off" -v u="$on" -v r="$bare" \
        'BEGIN { printf "%-7s %-12s %-16s %8.1fM %8.1fM %8.1fM %6.2fx %8.1fM\n", w, d, p, o / 1e6, u / 1e6, r / 1e6, o / r, (u - o) / 1e6 }'
    done
  done
  exit 0
fi

# One run: "median p95 startup rss cpu" from a --bench table.
measure() {
  "$@" --bench "$frames" | awk '/frame time median/ {m = $4} /frame time p95/ {p = $4}
    /startup to first frame/ {s = $5} /peak memory/ {r = $4} /CPU per frame/ {c = $6} END {print m, p, s, r, (c == "" ? 0 : c)}'
}
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

machine
echo "renderer: $("$bin/lighting" --offscreen --bench 1 --no-ui | sed -n 's/^lighting bench: [^,]*, \(.*\), [0-9]*x[0-9]*, UI.*/\1/p'), 1280x720, $frames frames a run, $rounds rounds (each: demo UI off, baseline, demo UI on${before:+, then the same two for the build before})"
echo "median and p95: of the frame times in a run, then the median over the rounds; ratio: demo UI off / baseline, pair by pair;"
echo "CPU: CPU time per frame of every thread (llvmpipe's too): on a shared machine it moves less than the wall clock;"
echo "UI cost: UI on - UI off, pair by pair (the panel also narrows the scene view); startup: to the first frame, UI on"
printf '%-7s %-12s %-16s %9s %8s %9s %7s %9s %7s %9s %8s %9s %8s %8s %8s\n' build demo preset median p95 baseline ratio \
  "CPU" "ratio" "UI on" "UI cost" "p95 UI" startup RSS "RSS bare"
for c in "${cases[@]}"; do
  IFS='|' read -r demo preset dargs base bargs <<<"$c"
  wanted "$demo" || continue
  [ -x "$bin/$base" ] || { echo "bench: $bin/$base is missing (build the project first)" >&2; exit 1; }
  tmp=$(mktemp)
  for ((r = 0; r < rounds; ++r)); do
    # shellcheck disable=SC2086  # the arguments are words
    off=$(measure "$bin/$demo" $dargs --no-ui)
    # shellcheck disable=SC2086
    bare=$(measure "$bin/$base" $bargs)
    # shellcheck disable=SC2086
    on=$(measure "$bin/$demo" $dargs)
    old="0 0 0 0 0 0 0 0 0 0"
    # shellcheck disable=SC2086
    [ -n "$before" ] && old="$(measure "$before/bin/$demo" $dargs --no-ui) $(measure "$before/bin/$demo" $dargs)"
    echo "$off $bare $on $old" >>"$tmp"
  done
  # five columns a run (median p95 startup rss cpu): 1 UI off, 6 baseline, 11 UI on, 16 and 21 the same before
  col() { awk -v c="$1" '{print $c}' "$tmp" | median; }
  row() {  # row LABEL OFF ON: the columns where UI off and UI on start
    local ratio cost cpu
    ratio=$(awk -v o="$2" '{print $o / $6}' "$tmp" | median)
    cpu=$(awk -v o="$2" '{print ($10 > 0 && $(o + 4) > 0) ? $(o + 4) / $10 : 0}' "$tmp" | median)
    cost=$(awk -v o="$2" -v n="$3" '{print $n - $o}' "$tmp" | median)
    local cpuMs cpuRatio  # a build whose --bench does not print its CPU time shows "-"
    cpuMs=$(awk -v v="$(col $(($2 + 4)))" 'BEGIN { if (v > 0) printf "%6.2f ms", v; else printf "%9s", "-" }')
    cpuRatio=$(awk -v v="$cpu" 'BEGIN { if (v > 0) printf "%6.2fx", v; else printf "%7s", "-" }')
    printf '%-7s %-12s %-16s %6.2f ms %5.2f ms %6.2f ms %6.2fx %s %s %6.2f ms %5.2f ms %6.2f ms %5.0f ms %4.0f MiB %4.0f MiB\n' \
      "$1" "$demo" "$preset" "$(col "$2")" "$(col $(($2 + 1)))" "$(col 6)" "$ratio" "$cpuMs" "$cpuRatio" "$(col "$3")" "$cost" \
      "$(col $(($3 + 1)))" "$(col $(($3 + 2)))" "$(col $(($3 + 3)))" "$(col 9)"
  }
  row after 1 11
  [ -z "$before" ] || row before 16 21
  rm -f "$tmp"
done
