#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# quatview's one entry point for a fresh Debian 12 machine.
#   ./dev.sh run [FILE...]     install what is missing, build, open quatview
#   ./dev.sh test [--sanitize] install what is missing, build, run every test
#   ./dev.sh build [--sanitize]
#   ./dev.sh setup             only install what is missing
#   ./dev.sh bench             the benchmark table (tests/bench)
set -euo pipefail
cd "$(dirname "$0")"

# Debian packages the build, the tests and the benchmarks need.
PACKAGES=(
  cmake ninja-build g++ make pkg-config git
  libvtk9-dev libvtk9-qt-dev qtbase5-dev libglm-dev libopenmesh-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
  xvfb xauth xdotool x11-apps libgl1-mesa-dri mesa-utils imagemagick clang-format
  clang libclang-rt-14-dev time python3
  help2man librsvg2-bin desktop-file-utils shared-mime-info man-db dpkg-dev file binutils
  gzip appstream lintian
)

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "dev.sh: installing ${missing[*]}"
    as_root apt-get update -q
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
}

build() {
  local dir=build flags=()
  if [ "${1:-}" = "--sanitize" ]; then
    dir=build-asan
    flags=(-DQUATVIEW_SANITIZE=ON -DQUATVIEW_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=Debug)
  fi
  cmake -S . -B "$dir" -G Ninja "${flags[@]}" >/dev/null
  cmake --build "$dir" -j "$(nproc)"
  BUILD_DIR=$dir
}

in_display() {
  if [ -n "${DISPLAY:-}" ] && [ "${QUATVIEW_FORCE_XVFB:-0}" != 1 ]; then
    "$@"
  else
    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$@"
  fi
}

cmd=${1:-run}
shift || true
case "$cmd" in
  run)
    install_missing
    build
    in_display "$BUILD_DIR/bin/quatview" "$@"
    ;;
  build)
    install_missing
    build "$@"
    ;;
  setup)
    install_missing
    ;;
  test)
    install_missing
    # ParaView for the hand-off tests (tests/paraview); they must not skip here.
    ./scripts/setup-paraview.sh >/dev/null
    export QUATVIEW_REQUIRE_PARAVIEW=1
    build "$@"
    export QT_QPA_PLATFORM=xcb
    export QUATVIEW_REQUIRE_DISPLAY=1 # a render test must fail, not skip, without X
    skip=()
    if [ "$BUILD_DIR" = build-asan ]; then
      # The whole-window journeys, the install checks and the ParaView
      # hand-off run once, in the normal build: under ASan they were most of
      # CI's time and check Qt, dpkg and ParaView more than our code. Parsing,
      # math, the scene, sessions, series and the VTK-level views stay.
      skip=(-LE "gui|xinput|e2e|install|paraview|soak|image|lint")
      export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0"
      export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0"
      export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$PWD/tests/sanitizer/ubsan.supp"
    fi
    # Always a private Xvfb: the tests compare images, so they need the same
    # screen depth everywhere.
    QUATVIEW_FORCE_XVFB=1 in_display ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" --timeout 300 "${skip[@]}"
    ;;
  bench)
    install_missing
    build
    tests/bench/run_benchmarks.sh "$BUILD_DIR"
    ;;
  *)
    echo "usage: ./dev.sh run [FILE...] | test [--sanitize] | build [--sanitize] | setup | bench" >&2
    exit 2
    ;;
esac
