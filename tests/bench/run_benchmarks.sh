#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The benchmark table of issue 8: quatview against its peers on this machine.
#   tests/bench/run_benchmarks.sh BUILD_DIR      (./dev.sh bench calls it)
# Generates the inputs once (BUILD_DIR/bench-inputs), runs every case next to
# its baseline in the same run (Google Benchmark repetitions in random
# interleaved order; whole-process timings alternating ours and f3d round by
# round), and prints ONE markdown table of medians and ratios on stdout.
# Progress goes to stderr; raw results stay in BUILD_DIR/bench-results.
#
# Environment:
#   QUATVIEW_BENCH_5M=1      also the 5M-triangle cases (several minutes more)
#   QUATVIEW_BENCH_REPS=N    repetitions per micro-benchmark case (default 5;
#                            3 for the 5M cases)
#   QUATVIEW_BENCH_ROUNDS=N  rounds of whole-process timings (default 5; 3 at 5M
#                            and for STL)
#   QUATVIEW_BENCH_TUNABLES  glibc malloc tunables for the Google Benchmark
#                            programs (default: a warm heap, see below; set it
#                            empty for glibc's defaults)
#   QUATVIEW_BENCH_INPUTS    input cache (default BUILD_DIR/bench-inputs)
#   QUATVIEW_BENCH_OUT       raw results (default BUILD_DIR/bench-results)
set -euo pipefail

if [ $# -ne 1 ] || [ ! -d "$1" ]; then
  echo "usage: tests/bench/run_benchmarks.sh BUILD_DIR" >&2
  exit 2
fi

# Rendering needs an X server: one private Xvfb for the whole run.
if [ -z "${DISPLAY:-}" ]; then
  if ! command -v xvfb-run >/dev/null; then
    echo "run_benchmarks: no DISPLAY and no xvfb-run (apt-get install xvfb xauth)" >&2
    exit 1
  fi
  exec xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$0" "$@"
fi

BUILD_DIR=$(cd "$1" && pwd)
BENCH=$BUILD_DIR/bench
QUATVIEW=$BUILD_DIR/bin/quatview
INPUTS=${QUATVIEW_BENCH_INPUTS:-$BUILD_DIR/bench-inputs}
OUT=${QUATVIEW_BENCH_OUT:-$BUILD_DIR/bench-results}
REPS=${QUATVIEW_BENCH_REPS:-5}
ROUNDS=${QUATVIEW_BENCH_ROUNDS:-5}
SIZES=(100k 1M)
if [ "${QUATVIEW_BENCH_5M:-0}" = 1 ]; then
  SIZES+=(5M)
fi
export QUATVIEW_BENCH_INPUTS=$INPUTS

for exe in make_inputs bench_load bench_convert bench_transform bench_orbit bench_probe bench_first_drag bench_peak bench_report; do
  if [ ! -x "$BENCH/$exe" ]; then
    echo "run_benchmarks: $BENCH/$exe is missing; build with -DQUATVIEW_BUILD_BENCH=ON" >&2
    exit 1
  fi
done
[ -x "$QUATVIEW" ] || { echo "run_benchmarks: $QUATVIEW is missing" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "run_benchmarks: /usr/bin/time is missing (apt-get install time)" >&2; exit 1; }

rm -rf "$OUT"
mkdir -p "$OUT"
: >"$OUT/notes.txt"
note() { echo "$*" >>"$OUT/notes.txt"; }
say() { echo "run_benchmarks: $*" >&2; }
START=$SECONDS

# f3d, the peer for file-to-first-frame: installed when we may, else skipped.
if ! command -v f3d >/dev/null; then
  if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null; then
    say "installing f3d"
    apt-get update -q >&2 || true
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends f3d >&2 || true
  fi
fi
HAVE_F3D=0
if command -v f3d >/dev/null; then
  HAVE_F3D=1
else
  note "- f3d is not installed (not root, or apt-get failed): the f3d column of the first-frame rows is n/a. Install it with \`sudo apt-get install f3d\`."
fi

IFS=,
SIZE_LIST="${SIZES[*]}"
unset IFS
say "inputs for $SIZE_LIST in $INPUTS"
"$BENCH/make_inputs" --out "$INPUTS" --sizes "$SIZE_LIST" >&2

# The in-process benchmarks repeat each case many times. With glibc's default
# settings blocks above 32 MiB come fresh from the kernel every iteration,
# smaller ones are reused, so a case's time depends on its block sizes; and a
# first touch of a page can cost tens of microseconds in a virtual machine.
# A warm heap (never returned to the kernel) makes every case measure its work
# alike. Whole-process rows (first frame, peak memory) keep glibc's defaults:
# there the first touches are part of what a user waits for.
TUNABLES=${QUATVIEW_BENCH_TUNABLES-glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=68719476736}
PROBE_US=$("$BENCH/bench_peak" --fault-probe || echo "?")
if [ -n "$TUNABLES" ]; then
  note "- Micro-benchmarks ran with GLIBC_TUNABLES=$TUNABLES (a warm heap); a first touch of a fresh 4 KiB page costs $PROBE_US µs on this machine, which the whole-process rows include."
else
  note "- Micro-benchmarks ran with glibc's default malloc; a first touch of a fresh 4 KiB page costs $PROBE_US µs on this machine."
fi

reps_for() { if [ "$1" = 5M ]; then echo "${QUATVIEW_BENCH_REPS:-3}"; else echo "$REPS"; fi; }

# Google Benchmark, every repetition kept in the JSON (bench_report takes the
# medians), repetitions of all cases of a program in random interleaved order.
gbench() { # NAME SIZE PROGRAM [extra flags]
  local name=$1 size=$2 prog=$3
  shift 3
  say "$name ($size): $prog"
  GLIBC_TUNABLES=$TUNABLES QUATVIEW_BENCH_SIZES=$size "$BENCH/$prog" \
    --benchmark_repetitions="$(reps_for "$size")" \
    --benchmark_enable_random_interleaving=true \
    --benchmark_display_aggregates_only=true \
    --benchmark_min_time=0.2 \
    --benchmark_out="$OUT/$name-$size.json" --benchmark_out_format=json \
    "$@" >"$OUT/$name-$size.txt" 2>&1 || {
    say "$prog failed; see $OUT/$name-$size.txt"
    note "- $prog ($size) failed; its rows are missing (see bench-results/$name-$size.txt)."
  }
}

for size in "${SIZES[@]}"; do
  gbench load "$size" bench_load --benchmark_filter='^load/(ply|stl|obj)/'
  gbench orbit "$size" bench_orbit
  if [ "$size" != 100k ]; then
    gbench probe "$size" bench_probe
    gbench first_drag "$size" bench_first_drag --benchmark_repetitions=1
  fi
done
for size in "${SIZES[@]}"; do
  if [ "$size" != 100k ]; then gbench convert "$size" bench_convert; fi
done
gbench transform 5Mv bench_transform

# Whole processes: file to first frame (PNG written), ours vs f3d, alternating
# which goes first; wall time from the shell, max RSS from /usr/bin/time.
timed() { # KEY... -- COMMAND...
  local key=() t0 t1 rss
  while [ "$1" != -- ]; do key+=("$1"); shift; done
  shift
  t0=$EPOCHREALTIME
  if ! /usr/bin/time -f "%M %U %S" -o "$OUT/rss.tmp" "$@" >"$OUT/process.log" 2>&1; then
    say "failed: $*"
    note "- failed: \`$*\` (see bench-results/process.log)"
    return 1
  fi
  t1=$EPOCHREALTIME
  rss=$(tail -n 1 "$OUT/rss.tmp" | awk '{printf "%s %.2f", $1, $2 + $3}') # KB, CPU s
  echo "first_frame ${key[*]} $(echo "$t0 $t1" | awk '{printf "%.4f", $2 - $1}') $rss" >>"$OUT/process.tsv"
}
set_cmd() { # TOOL FILE: the command line in CMD
  case $1 in
    ours) CMD=("$QUATVIEW" --batch --size 800x600 "$2" --screenshot "$OUT/ours.png") ;;
    f3d) CMD=(f3d --output "$OUT/f3d.png" --resolution "800,600" "$2") ;;
  esac
}
# Binary PLY, STL and OBJ on the grid and on the closed torus at 1M and 5M;
# the text formats without a binary twin (ASCII PLY, OFF) at 1M. A format
# "torus.ply" is torus-SIZE.ply.
for size in "${SIZES[@]}"; do
  formats=(ply)
  if [ "$size" != 100k ]; then formats+=(stl obj torus.ply torus.stl torus.obj); fi
  if [ "$size" = 1M ]; then formats+=(ascii.ply off); fi
  rounds=$ROUNDS
  if [ "$size" = 5M ]; then rounds=${QUATVIEW_BENCH_ROUNDS:-3}; fi
  for ext in "${formats[@]}"; do
    case $ext in
      torus.*) file=$INPUTS/torus-$size.${ext#torus.} ;;
      *) file=$INPUTS/grid-$size.$ext ;;
    esac
    say "first frame ($size $ext): $rounds rounds"
    tools=(ours)
    if [ $HAVE_F3D = 1 ]; then tools+=(f3d); fi
    for tool in "${tools[@]}"; do # one untimed run each: warm caches alike
      set_cmd "$tool" "$file"
      "${CMD[@]}" >/dev/null 2>&1 || true
    done
    for ((i = 0; i < rounds; i++)); do
      order=("${tools[@]}")
      if [ $((i % 2)) = 1 ] && [ ${#tools[@]} = 2 ]; then order=(f3d ours); fi
      for tool in "${order[@]}"; do
        set_cmd "$tool" "$file"
        timed "$size" "$ext" "$tool" -- "${CMD[@]}" || true
      done
    done
  done
done

# Peak memory after loading: max RSS of a program that only loads (as
# quatview does: loadMesh, Scene::add, which makes the vtkPolyData), less its
# RSS without a file; and the same load handing LoadedMesh::mesh over without
# the copies Scene::add makes (bench_peak --handover).
say "peak memory"
base=()
for i in 1 2 3; do
  /usr/bin/time -v "$BENCH/bench_peak" 2>"$OUT/peak.tmp" >/dev/null
  base+=("$(awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2}' "$OUT/peak.tmp")")
done
BASE_KB=$(printf '%s\n' "${base[@]}" | sort -n | sed -n 2p)
for size in "${SIZES[@]}"; do
  if [ "$size" = 100k ]; then continue; fi
  formats=(ply stl obj)
  if [ "$size" = 5M ]; then formats=(ply stl); fi
  for ext in "${formats[@]}"; do
    if counts=$(/usr/bin/time -v "$BENCH/bench_peak" "$INPUTS/grid-$size.$ext" 2>"$OUT/peak.tmp"); then
      kb=$(awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2}' "$OUT/peak.tmp")
      /usr/bin/time -v "$BENCH/bench_peak" --handover "$INPUTS/grid-$size.$ext" 2>"$OUT/peak.tmp" >/dev/null
      handover=$(awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2}' "$OUT/peak.tmp")
      echo "peak $size $ext $kb $BASE_KB $counts $handover" >>"$OUT/peak.tsv"
    else
      note "- bench_peak failed on grid-$size.$ext"
    fi
  done
done
rm -f "$OUT/peak.tmp" "$OUT/rss.tmp"

if [ "${QUATVIEW_BENCH_5M:-0}" != 1 ]; then
  note "- 5M-triangle cases skipped; run with QUATVIEW_BENCH_5M=1 for them."
fi
note "- $(nproc) cores, load average at the end: $(cut -d' ' -f1-3 /proc/loadavg); $((SECONDS - START)) s for the whole run."
"$BENCH/bench_report" "$OUT"
