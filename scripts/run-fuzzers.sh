#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Fuzzes quatview's parsers with libFuzzer (docs/fuzzing.md): the mesh
# loader, sessions, event logs, and one target per VTK dataset type:
#   scripts/run-fuzzers.sh [SECONDS_PER_TARGET]      (default 60)
# 1. configures (once) and builds build-fuzz with clang-14, quatview_data
#    instrumented with -fsanitize=fuzzer-no-link,address,undefined;
# 2. replays every input kept in tests/fuzz/regressions/<target>/;
# 3. writes the seed corpora (gen_corpus) into build-fuzz/corpus/<target>;
# 4. runs each target for SECONDS_PER_TARGET (a target whose regression
#    input still fails is not fuzzed: it would stop on that input at once).
# Exits non-zero on any crash, sanitizer report, leak, timeout or OOM, in the
# replay or the fuzzing. A new finding is minimized and kept as
# tests/fuzz/regressions/<target>/<kind>-<sha1> (commit it with the fix).
# Environment: QUATVIEW_FUZZ_BUILD_DIR (build-fuzz), QUATVIEW_FUZZ_JOBS (build
# jobs, default nproc), QUATVIEW_FUZZ_FRESH=1 (drop the grown corpus first),
# QUATVIEW_FUZZ_TARGETS (default: all thirteen, fuzz_mesh_loader first),
# QUATVIEW_FUZZ_ARGS (extra libFuzzer flags, e.g. "-jobs=4 -workers=4").
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD

SECONDS_PER_TARGET=${1:-60}
if ! [[ $SECONDS_PER_TARGET =~ ^[0-9]+$ ]] || [ "$SECONDS_PER_TARGET" -lt 1 ]; then
  echo "usage: scripts/run-fuzzers.sh [SECONDS_PER_TARGET]" >&2
  exit 2
fi
BUILD=${QUATVIEW_FUZZ_BUILD_DIR:-build-fuzz}
case $BUILD in /*) ;; *) BUILD=$ROOT/$BUILD ;; esac
JOBS=${QUATVIEW_FUZZ_JOBS:-$(nproc)}
DATASET_TARGETS="fuzz_vtp fuzz_vtu fuzz_vti fuzz_vts fuzz_vtr fuzz_pvtu fuzz_vtm fuzz_pvd fuzz_series fuzz_vtk_structured"
read -r -a TARGETS <<<"${QUATVIEW_FUZZ_TARGETS:-fuzz_mesh_loader fuzz_session_parser fuzz_event_log $DATASET_TARGETS}"
read -r -a EXTRA_ARGS <<<"${QUATVIEW_FUZZ_ARGS:-}"
REGRESSIONS=$ROOT/tests/fuzz/regressions
SAN_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer"

# Inputs longer than this are not generated (the seeds are all shorter).
max_len() {
  case $1 in
    fuzz_mesh_loader) echo 65536 ;;    # the PLY header limit is 64 KiB
    fuzz_session_parser) echo 65536 ;;
    fuzz_event_log) echo 16384 ;;      # several 4096-character lines
    *) echo 65536 ;;
  esac
}
dict_of() {
  case $1 in
    fuzz_mesh_loader) echo "$ROOT/tests/fuzz/dict/mesh.dict" ;;
    fuzz_session_parser) echo "$ROOT/tests/fuzz/dict/session.dict" ;;
    fuzz_event_log) echo "$ROOT/tests/fuzz/dict/event_log.dict" ;;
    *) echo "$ROOT/tests/fuzz/dict/mesh.dict" ;; # the dataset targets: VTK XML and legacy words
  esac
}

# Another engineer may be editing a CMakeLists.txt: a failed configure or
# build is retried once after 30 s.
retry() {
  if "$@"; then return 0; fi
  echo "run-fuzzers: '$*' failed; retrying in 30 s" >&2
  sleep 30
  "$@"
}

configure() {
  cmake -S "$ROOT" -B "$BUILD" -G Ninja \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS="$SAN_FLAGS" -DCMAKE_C_FLAGS="$SAN_FLAGS" \
    -DQUATVIEW_FUZZ=ON -DQUATVIEW_BUILD_BENCH=OFF -DQUATVIEW_DESKTOP_FILES=OFF >/dev/null
}
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  retry configure
fi
retry cmake --build "$BUILD" -j "$JOBS" --target "${TARGETS[@]}" gen_corpus

# Full stacks for every allocation: VTK's libraries have no frame pointers,
# and a leak inside VTK's XML readers (lsan.supp) is only known as such when
# the stack reaches them.
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:fast_unwind_on_malloc=0:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$ROOT/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$ROOT/tests/sanitizer/ubsan.supp"
# The mesh target writes every input to a file: keep those in memory.
SCRATCH=$(mktemp -d "${QUATVIEW_FUZZ_TMP:-/dev/shm}/quatview-fuzz.XXXXXX" 2>/dev/null || mktemp -d)
trap 'rm -rf "$SCRATCH"' EXIT
export TMPDIR=$SCRATCH

LIMITS=(-malloc_limit_mb=1024 -rss_limit_mb=2048 -timeout=10)
LOGS=$BUILD/fuzz-logs
mkdir -p "$LOGS"
failed=0
summary=()
declare -A replay_failed=()

# Keeps a finding: minimized when libFuzzer can, named by its content.
keep_finding() {
  local target=$1 artifact=$2 bin=$3
  local kind dest min how="minimized"
  kind=$(basename "$artifact" | cut -d- -f1) # crash, leak, timeout, oom, slow-unit
  min=$SCRATCH/minimized
  rm -f "$min"
  "$bin" "${LIMITS[@]}" -minimize_crash=1 -max_total_time=60 -runs=100000 \
    -exact_artifact_path="$min" "$artifact" >"$LOGS/$target-minimize.log" 2>&1 || true
  if [ ! -s "$min" ]; then
    cp "$artifact" "$min" # it did not reproduce alone, or would not shrink: keep it as found
    how="as found"
  fi
  mkdir -p "$REGRESSIONS/$target"
  dest=$REGRESSIONS/$target/$kind-$(sha1sum "$min" | cut -c1-16)
  cp "$min" "$dest"
  echo "run-fuzzers: $target: kept $kind input $how as ${dest#"$ROOT"/} (from $(basename "$artifact"))"
}

# 1. The kept regression inputs, each run once.
for target in "${TARGETS[@]}"; do
  bin=$BUILD/tests/fuzz/$target
  dir=$REGRESSIONS/$target
  [ -d "$dir" ] || continue
  mapfile -d '' inputs < <(find "$dir" -type f ! -name '.*' -print0 | sort -z)
  [ ${#inputs[@]} -gt 0 ] || continue
  echo "run-fuzzers: $target: replaying ${#inputs[@]} regression inputs"
  if ! "$bin" "${LIMITS[@]}" "${inputs[@]}" >"$LOGS/$target-replay.log" 2>&1; then
    echo "run-fuzzers: $target: a regression input fails again:" >&2
    tail -n 60 "$LOGS/$target-replay.log" >&2
    failed=1
    replay_failed[$target]=1
    summary+=("$target: a kept regression input still fails (${LOGS#"$ROOT"/}/$target-replay.log); not fuzzed")
  fi
done

# 2. The seed corpora; the corpus folders keep what earlier runs added.
if [ "${QUATVIEW_FUZZ_FRESH:-0}" = 1 ]; then
  rm -rf "$BUILD/corpus"
fi
"$BUILD/tests/fuzz/gen_corpus" "$BUILD/corpus"

# A final statistic libFuzzer printed (-print_final_stats=1), or nothing.
fuzz_stat() { grep -a "stat::$1" "$log" | tail -n 1 | awk '{print $2}' || true; }

# 3. Fuzzing.
for target in "${TARGETS[@]}"; do
  if [ -n "${replay_failed[$target]:-}" ]; then
    # It would stop at once on the known input: fix that first.
    echo "run-fuzzers: $target: not fuzzed while a regression input fails"
    continue
  fi
  bin=$BUILD/tests/fuzz/$target
  artifacts=$BUILD/fuzz-artifacts/$target
  rm -rf "$artifacts"
  mkdir -p "$artifacts"
  corpora=("$BUILD/corpus/$target")
  [ -d "$REGRESSIONS/$target" ] && corpora+=("$REGRESSIONS/$target")
  log=$LOGS/$target.log
  echo "run-fuzzers: $target: fuzzing for ${SECONDS_PER_TARGET} s (log: ${log#"$ROOT"/})"
  status=0
  started=$SECONDS
  "$bin" "${LIMITS[@]}" -max_total_time="$SECONDS_PER_TARGET" -max_len="$(max_len "$target")" \
    -dict="$(dict_of "$target")" -artifact_prefix="$artifacts/" -print_final_stats=1 \
    -print_pcs=0 "${EXTRA_ARGS[@]}" "${corpora[@]}" >"$log" 2>&1 || status=$?
  execs=$(fuzz_stat number_of_executed_units)
  speed=$(fuzz_stat average_exec_per_sec)
  rss=$(fuzz_stat peak_rss_mb)
  last=$(grep -a -E '^#[0-9]+' "$log" | tail -n 1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9A-Za-z]*\).*/\1/p' <<<"$last")
  line="$target: $((SECONDS - started)) s, ${execs:-?} execs (${speed:-?}/s), cov ${cov:-?}, ft ${ft:-?}, corpus ${corp:-?}, peak RSS ${rss:-?} MB"
  mapfile -t found < <(find "$artifacts" -type f | sort)
  if [ "$status" -ne 0 ] || [ ${#found[@]} -gt 0 ]; then
    failed=1
    echo "run-fuzzers: $target: FAILED (exit $status):" >&2
    grep -a -E -A40 '==ERROR|ERROR: libFuzzer|runtime error|deadly signal|terminate called|SUMMARY' "$log" | head -n 80 >&2 || tail -n 60 "$log" >&2
    for a in "${found[@]}"; do
      keep_finding "$target" "$a" "$bin"
    done
    line="$line — FAILED"
  fi
  summary+=("$line")
  echo "run-fuzzers: $line"
done

echo
echo "run-fuzzers: summary"
printf '  %s\n' "${summary[@]}"
if [ "$failed" -ne 0 ]; then
  echo "run-fuzzers: FAILED; findings are in tests/fuzz/regressions/ (replayed by test_fuzz_regressions)" >&2
  exit 1
fi
echo "run-fuzzers: no crash, leak, timeout or OOM"
