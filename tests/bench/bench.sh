#!/usr/bin/env bash
# ./run bench: each demo's heavy presets against the bare program that draws the same picture
# (tests/bench/bare_*.cpp), measured in one run and alternated — demo without the UI, baseline,
# demo with the UI, then the next round — so that a machine whose speed drifts (other users,
# thermal limits) moves both sides of each ratio alike. Figures are medians over the rounds.
#   tests/bench/bench.sh BUILD_DIR [--rounds R] [--frames N] [--before OLD_BUILD_DIR] [DEMO...]
#   tests/bench/bench.sh BUILD_DIR --idle [--seconds S] [--before OLD_BUILD_DIR] [DEMO...]
#   tests/bench/bench.sh BUILD_DIR --presets [--frames N] [DEMO...]
#   tests/bench/bench.sh BUILD_DIR --instructions [--before OLD_BUILD_DIR] [DEMO...]
#   tests/bench/bench.sh BUILD_DIR --window [--seconds S] [--rounds R] [DEMO...]
# --size WxH (every mode but --idle; default 1280x720) draws at that size, e.g. 1920x1080 for a
# full-screen projector; with --size, --presets times each preset with the UI off and on too.
# --presets times every preset of every demo with the UI on, one run each, and marks those over
# 8 ms (at 1280x720) or over 16.7 ms, a 60 Hz frame (at any other --size); with --size it times
# the UI off as well, and each demo's baseline once (its first preset; "=" where it draws the
# same picture as the row), for the ratio UI off / baseline.
# --window opens each case full screen in a real window (Xvfb of --size, 1920x1080 unless given,
# when there is no DISPLAY) for S seconds (default 6), the panel shown and hidden, and prints the frames per
# second while an animation plays or while the camera orbits (--orbit-drag: a steady drag): R rounds
# (default 3) of the two runs in turn, the medians, and the median of the ratios pair by pair.
# --instructions counts, instead of timing: the instructions a frame executes (valgrind's
# callgrind; llvmpipe on this thread, LP_NUM_THREADS=0, shader cache off; one run of 13 frames,
# counted frame by frame, the mean of the last 10), demo UI off, UI on and baseline. The same count on any machine,
# whatever its load: it shows what a change to a shader or the framework saves, ~2 min a row.
# --window --instructions counts the window's cases the same way (under Xvfb, one run of 12 frames,
# the mean of frames 5 to 12), the panel shown and hidden: the window's figures on any machine.
# --before adds another build's demos (e.g. main's) to the same rounds: a before/after table
# measured in one run, against the same baselines.
set -euo pipefail
build="$1"
shift
rounds=5 rounds_given=0 frames=200 idle=0 seconds="" before="" presets=0 instructions=0 window=0 size=1280x720 sized=0
demos=()
usage="allowed: --rounds R, --frames N, --idle, --presets, --instructions, --window, --seconds S, --size WxH, --before DIR"
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds|--frames|--seconds|--size|--before)
      [ $# -ge 2 ] || { echo "bench: $1 needs a value ($usage)" >&2; exit 2; } ;;&
    --size)
      [[ "$2" =~ ^([0-9]{2,4})x([0-9]{2,4})$ ]] && [ "${BASH_REMATCH[1]}" -ge 16 ] && [ "${BASH_REMATCH[2]}" -ge 16 ] &&
        [ "${BASH_REMATCH[1]}" -le 8192 ] && [ "${BASH_REMATCH[2]}" -le 8192 ] ||
        { echo "bench: bad value '$2' for --size: allowed WxH with 16 <= W, H <= 8192, e.g. 1920x1080" >&2; exit 2; }
      size="$2" sized=1; shift 2 ;;
    --rounds|--frames|--seconds)
      [[ "$2" =~ ^[1-9][0-9]{0,5}$ ]] || { echo "bench: bad value '$2' for $1: allowed a whole number from 1" >&2; exit 2; } ;;&
    --window) window=1; shift ;;
    --rounds) rounds="$2" rounds_given=1; shift 2 ;;
    --frames) frames="$2"; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    --idle) idle=1; shift ;;
    --presets) presets=1; shift ;;
    --instructions) instructions=1; shift ;;
    --before) before="$2"; shift 2 ;;
    -*) echo "bench: unknown flag '$1' ($usage)" >&2; exit 2 ;;
    *)
      case "$1" in homogeneous|transforms|projections|rotations|lighting|shading) ;;
        *) echo "bench: unknown demo '$1' (allowed: homogeneous, transforms, projections, rotations, lighting, shading)" >&2; exit 2 ;;
      esac
      demos+=("$1"); shift ;;
  esac
done
# --window --instructions is one mode: the window's cases counted instead of timed.
[ $((idle + presets + instructions + window - instructions * window)) -le 1 ] ||
  { echo "bench: --idle, --presets, --instructions and --window are one mode each (or --window --instructions): give one" >&2; exit 2; }
[ "$idle" -eq 0 ] || [ "$sized" -eq 0 ] || { echo "bench: --idle measures 1280x720 windows: leave out --size" >&2; exit 2; }
[ -n "$seconds" ] || { seconds=10; [ "$window" -eq 0 ] || seconds=6; }
[ "$window" -eq 0 ] || [ "$sized" -eq 1 ] || size=1920x1080  # full screen on a projector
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
# The median of the numbers on stdin, one a line.
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
# callgrind_mean FIRST LAST COMMAND...: the mean instructions a frame of frames FIRST to LAST of one
# run of COMMAND under callgrind (llvmpipe on this thread, the shader cache off; inside the words
# of the array cg_wrap, e.g. xvfb-run, when set), its counters dumped after each frame
# (bench::frameDone, called after each frame's glFinish by the demos and the baselines alike).
cg_wrap=()
callgrind_mean() {
  local first=$1 last=$2 dir i sum=0 n=0 v
  shift 2
  dir=$(mktemp -d)
  MESA_SHADER_CACHE_DISABLE=true LP_NUM_THREADS=0 "${cg_wrap[@]}" valgrind --tool=callgrind --smc-check=all-non-file \
    --dump-after='*frameDone*' --callgrind-out-file="$dir/cg" "$@" >/dev/null 2>&1 ||
    { echo "bench: valgrind failed on $*" >&2; rm -rf "$dir"; exit 1; }
  for ((i = first; i <= last; ++i)); do
    v=$(sed -n 's/^totals: *//p' "$dir/cg.$i" 2>/dev/null | head -n 1)
    [ -n "$v" ] || { echo "bench: no callgrind dump for frame $i of $*" >&2; rm -rf "$dir"; exit 1; }
    sum=$((sum + v)) n=$((n + 1))
  done
  rm -rf "$dir"
  echo $((sum / n))
}

machine() {
  local cpu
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
  # Every preset, UI on (and, with --size, UI off and the demo's baseline), one run of N frames
  # each (default 100; 50 with --size, so that the whole table takes a few minutes at 1920x1080).
  if [ "$frames" -eq 200 ]; then frames=100; [ "$sized" -eq 0 ] || frames=50; fi
  limit=8.0
  [ "$size" = 1280x720 ] || limit=16.7
  # "median p95 cpu" of one --bench run
  stats() {
    "$@" --bench "$frames" --size "$size" |
      awk '/frame time median/ {m = $4} /frame time p95/ {q = $4} /CPU per frame/ {c = $6} END {print m, q, (c == "" ? 0 : c)}'
  }
  machine
  echo "$size, $frames frames a run; median, p95 and CPU per frame (every thread); ratio: UI off / baseline (median)"
  if [ "$sized" -eq 1 ]; then
    echo "baseline: tests/bench/bare_DEMO drawing the row's picture where it has that preset (marked =), else its first one"
    printf '%-12s %-22s %9s %9s %9s %9s %9s %9s %9s %7s\n' demo preset "UI on" p95 CPU "UI off" p95 CPU baseline ratio
  else
    printf '%-12s %-22s %9s %9s %9s\n' demo preset median p95 CPU
  fi
  over=0 total=0
  for d in homogeneous transforms projections rotations lighting shading; do
    wanted "$d" || continue
    bareList=""
    if [ "$sized" -eq 1 ]; then
      [ -x "$bin/bare_$d" ] || { echo "bench: $bin/bare_$d is missing (build the project first)" >&2; exit 1; }
      for c in "${cases[@]}"; do
        IFS='|' read -r cd cp _ _ _ <<<"$c"
        if [ "$cd" = "$d" ]; then bareList+="$cp"$'\n'; fi
      done
      read -r bm _ _ < <(stats "$bin/bare_$d")
    fi
    while read -r p _; do
      [ -n "$p" ] || continue
      read -r m p95 c < <(stats "$bin/$d" --preset "$p")
      total=$((total + 1))
      flag=""
      if awk -v m="$m" -v l="$limit" 'BEGIN { exit !(m > l) }'; then flag="  over $limit ms"; over=$((over + 1)); fi
      if [ "$sized" -eq 1 ]; then
        read -r om op oc < <(stats "$bin/$d" --preset "$p" --no-ui)
        same=" " bp="$bm"
        if grep -qx -- "$p" <<<"$bareList"; then same="="; read -r bp _ _ < <(stats "$bin/bare_$d" --preset "$p"); fi
        printf '%-12s %-22s %6.2f ms %6.2f ms %6.2f ms %6.2f ms %6.2f ms %6.2f ms %6.2f ms %5.2fx%s%s\n' "$d" "$p" "$m" "$p95" "$c" \
          "$om" "$op" "$oc" "$bp" "$(awk -v a="$om" -v b="$bp" 'BEGIN { print a / b }')" "$same" "$flag"
      else
        printf '%-12s %-22s %6.2f ms %6.2f ms %6.2f ms%s\n' "$d" "$p" "$m" "$p95" "$c" "$flag"
      fi
    done < <("$bin/$d" --list-presets)
  done
  echo "$over of $total presets over $limit ms (median, UI on); load average at the end $(cut -d' ' -f1-3 /proc/loadavg)"
  exit 0
fi

if [ "$window" -eq 1 ]; then
  # Full screen in a real window: frames drawn in S seconds while something moves, panel shown
  # and hidden (F1's state, --panel-hidden). An animation plays by itself; the orbit is a steady
  # drag of 4 px a frame (--orbit-drag), the same camera.orbit call a mouse drag makes.
  command -v xvfb-run >/dev/null || { echo "bench: --window needs xvfb-run (apt-get install xvfb xauth)" >&2; exit 1; }
  # demo | what moves | arguments
  moving=(
    "rotations|animation interpolate_all|--preset interpolate_all --set play=true"
    "rotations|orbit interpolate_all|--preset interpolate_all --orbit-drag 4"
    "projections|orbit perspective|--preset perspective --orbit-drag 4"
    "lighting|orbit four-lights|--preset four-lights --orbit-drag 4"
    "lighting|orbit four-panels|--preset four-panels --orbit-drag 4"
    "shading|orbit fine-mesh|--preset fine-mesh --orbit-drag 4"
    "homogeneous|orbit default|--orbit-drag 4"
    "transforms|orbit default|--orbit-drag 4"
  )
  machine
  if [ "$instructions" -eq 1 ]; then
    command -v valgrind >/dev/null || { echo "bench: --instructions needs valgrind (apt-get install valgrind)" >&2; exit 1; }
    # Instructions a frame of one window run: the mean of frames 5 to 12 (past the shader
    # compilation and the panel's first layout).
    cg_wrap=(xvfb-run -a -s "-screen 0 ${size}x24")
    wcount() { callgrind_mean 5 12 "$@" --fullscreen --size "$size" --frames 12; }
    echo "window: full screen at $size, instructions a frame (millions; callgrind, llvmpipe on one thread);"
    echo "ratio: hidden / shown, the frame rates' ratio (shown / hidden) that these counts predict"
    printf '%-12s %-26s %9s %9s %7s\n' demo moving "panel" "hidden" ratio
    for c in "${moving[@]}"; do
      IFS='|' read -r demo what dargs <<<"$c"
      wanted "$demo" || continue
      # shellcheck disable=SC2086  # the arguments are words
      shown=$(wcount "$bin/$demo" $dargs)
      # shellcheck disable=SC2086
      hidden=$(wcount "$bin/$demo" $dargs --panel-hidden)
      awk -v d="$demo" -v w="$what" -v s="$shown" -v h="$hidden" \
        'BEGIN { printf "%-12s %-26s %8.1fM %8.1fM %6.2fx\n", d, w, s / 1e6, h / 1e6, h / s }'
    done
    exit 0
  fi
  [ "$rounds_given" -eq 1 ] || rounds=3
  echo "window: full screen at $size, $seconds s each, frames per second (the panel shown, then hidden, in turn;"
  echo "the medians of $rounds rounds, and the median of the ratios shown / hidden pair by pair)"
  printf '%-12s %-26s %9s %9s %7s\n' demo moving "panel" "hidden" ratio
  # one run: the frames it drew over S seconds, as frames per second
  fps() {
    local out n
    if [ -n "${DISPLAY:-}" ]; then
      out=$("$@" --fullscreen --size "$size" --quit-after "$seconds" 2>&1 || true)
    else
      out=$(xvfb-run -a -s "-screen 0 ${size}x24" "$@" --fullscreen --size "$size" --quit-after "$seconds" 2>&1 || true)
    fi
    n=$(echo "$out" | sed -n 's/.*: \([0-9]*\) frames drawn.*/\1/p')
    [ -n "$n" ] || { echo "bench: $1 drew no frame: $(echo "$out" | tail -n 1)" >&2; exit 1; }
    awk -v n="$n" -v s="$seconds" 'BEGIN { printf "%.1f", n / s }'
  }
  for c in "${moving[@]}"; do
    IFS='|' read -r demo what dargs <<<"$c"
    wanted "$demo" || continue
    tmp=$(mktemp)
    for ((r = 0; r < rounds; ++r)); do
      # shellcheck disable=SC2086  # the arguments are words
      shown=$(fps "$bin/$demo" $dargs)
      # shellcheck disable=SC2086
      hidden=$(fps "$bin/$demo" $dargs --panel-hidden)
      echo "$shown $hidden" >>"$tmp"
    done
    printf '%-12s %-26s %5.1f fps %5.1f fps %6.2fx\n' "$demo" "$what" "$(awk '{print $1}' "$tmp" | median)" \
      "$(awk '{print $2}' "$tmp" | median)" "$(awk '{print $1 / $2}' "$tmp" | median)"
    rm -f "$tmp"
  done
  echo "load average at the end $(cut -d' ' -f1-3 /proc/loadavg)"
  exit 0
fi

if [ "$instructions" -eq 1 ]; then
  command -v valgrind >/dev/null || { echo "bench: --instructions needs valgrind (apt-get install valgrind)" >&2; exit 1; }
  # Instructions per frame of one command: one run of 13 frames (--bench 3: 10 of warm-up, 3
  # timed), callgrind's counters dumped after each (bench::frameDone, called after each frame's
  # glFinish by the demos and the baselines alike); the mean of frames 4 to 13, past the first
  # frames' shader compilation. The same figure as the difference of a 23- and a 13-frame run,
  # with one start-up under valgrind instead of two (at 1920x1080, 1.5 instead of 3.5 minutes).
  count() { callgrind_mean 4 13 "$@" --size "$size" --bench 3; }
  machine
  echo "instructions a frame (millions; callgrind, llvmpipe on one thread), $size; ratio: demo / baseline"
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
  "$@" --bench "$frames" --size "$size" | awk '/frame time median/ {m = $4} /frame time p95/ {p = $4}
    /startup to first frame/ {s = $5} /peak memory/ {r = $4} /CPU per frame/ {c = $6} END {print m, p, s, r, (c == "" ? 0 : c)}'
}

machine
echo "renderer: $("$bin/lighting" --offscreen --bench 1 --no-ui | sed -n 's/^lighting bench: [^,]*, \(.*\), [0-9]*x[0-9]*, UI.*/\1/p'), $size, $frames frames a run, $rounds rounds (each: demo UI off, baseline, demo UI on${before:+, then the same two for the build before})"
echo "median and p95: of the frame times in a run, then the median over the rounds; ratio: demo UI off / baseline, pair by pair;"
echo "CPU: CPU time per frame of every thread (llvmpipe's too): on a shared machine it moves less than the wall clock;"
echo "UI cost: UI on - UI off, pair by pair (the panel also narrows the scene view); p95 UI, CPU UI: UI on; startup: to the first frame, UI on"
printf '%-7s %-12s %-16s %9s %8s %9s %7s %9s %7s %9s %8s %9s %9s %8s %8s %8s\n' build demo preset median p95 baseline ratio \
  "CPU" "ratio" "UI on" "UI cost" "p95 UI" "CPU UI" startup RSS "RSS bare"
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
    local cpuMs cpuRatio cpuUi  # a build whose --bench does not print its CPU time shows "-"
    cpuMs=$(awk -v v="$(col $(($2 + 4)))" 'BEGIN { if (v > 0) printf "%6.2f ms", v; else printf "%9s", "-" }')
    cpuUi=$(awk -v v="$(col $(($3 + 4)))" 'BEGIN { if (v > 0) printf "%6.2f ms", v; else printf "%9s", "-" }')
    cpuRatio=$(awk -v v="$cpu" 'BEGIN { if (v > 0) printf "%6.2fx", v; else printf "%7s", "-" }')
    printf '%-7s %-12s %-16s %6.2f ms %5.2f ms %6.2f ms %6.2fx %s %s %6.2f ms %5.2f ms %6.2f ms %s %5.0f ms %4.0f MiB %4.0f MiB\n' \
      "$1" "$demo" "$preset" "$(col "$2")" "$(col $(($2 + 1)))" "$(col 6)" "$ratio" "$cpuMs" "$cpuRatio" "$(col "$3")" "$cost" \
      "$(col $(($3 + 1)))" "$cpuUi" "$(col $(($3 + 2)))" "$(col $(($3 + 3)))" "$(col 9)"
  }
  row after 1 11
  [ -z "$before" ] || row before 16 21
  rm -f "$tmp"
done
