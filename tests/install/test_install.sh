#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The installed quatview, as a user or a package would have it (issue: a real
# install). Each check is its own CTest entry:
#   test_install.sh CHECK BUILD_DIR SOURCE_DIR
# CHECK: layout | runs-anywhere | desktop-entry | mime | man-page | appstream
#        | deb | lintian
# Exit 77 (CTest's skip code) when a display is needed and none is there.
set -euo pipefail
check=$1
build=$(cd "$2" && pwd)
source=$(cd "$3" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/quatview-install.XXXXXX")
trap 'rm -rf "$work"' EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
need_display() {
  if [ -z "${DISPLAY:-}" ]; then
    [ "${QUATVIEW_REQUIRE_DISPLAY:-0}" = 1 ] && fail "no X display (run under xvfb-run)"
    echo "SKIP: no X display for the batch screenshot" >&2
    exit 77
  fi
}
install_to() {
  cmake --install "$build" --prefix "$1" >"$work/install.log" || {
    cat "$work/install.log" >&2
    fail "cmake --install failed"
  }
}
# A tiny mesh of our own, outside both trees.
sample() {
  cat >"$1" <<'OBJ'
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0.5 0.5 1
f 1 2 5
f 2 3 5
f 3 4 5
f 4 1 5
f 1 4 3 2
OBJ
}
# png_is FILE W H [varied]: FILE is a W x H PNG; with "varied", something is
# drawn over the background: a pixel of the middle row differs from the
# row's first (the background's: its gradient is vertical).
png_is() {
  python3 - "$@" <<'PY'
import struct, sys, zlib
path, w, h = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
data = open(path, "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
assert struct.unpack(">II", data[16:24]) == (w, h), struct.unpack(">II", data[16:24])
if sys.argv[4:] == ["varied"]:
    pos, raw = 8, b""
    bpp = {2: 3, 6: 4}[data[25]]  # RGB or RGBA, 8 bits
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        if kind == b"IDAT":
            raw += data[pos + 8:pos + 8 + n]
        pos += 12 + n
    raw = zlib.decompress(raw)
    stride, prev, rows = w * bpp, bytearray(w * bpp), []
    for y in range(h):  # undo the PNG row filters
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if kind == 1: line[i] = (line[i] + a) & 255
            elif kind == 2: line[i] = (line[i] + b) & 255
            elif kind == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    mid = rows[h // 2]
    drawn = any(mid[x * bpp:x * bpp + 3] != mid[0:3] for x in range(w))
    assert drawn, "a flat image: nothing drawn across its middle"
PY
}
# Runs an installed binary from an empty folder with only PATH, HOME and the
# display: nothing of the build or the source tree is near it.
run_clean() {
  local bin=$1
  shift
  mkdir -p "$work/elsewhere" "$work/home"
  (cd "$work/elsewhere" && env -i PATH=/usr/bin:/bin HOME="$work/home" DISPLAY="${DISPLAY:-}" \
    XAUTHORITY="${XAUTHORITY:-}" ASAN_OPTIONS="${ASAN_OPTIONS:-}" "$bin" "$@")
}
# What the binary must not mention: the trees it was built in.
no_tree_paths() {
  local bin=$1
  # Into files first: with pipefail, grep -q closing a pipe early would make
  # a match look like a failed pipeline, so the check could never fail.
  readelf -d "$bin" >"$work/dynamic" || fail "readelf cannot read $bin"
  if grep -E 'R(UN)?PATH' "$work/dynamic" | grep -F -e "$build" -e "$source" >/dev/null; then
    fail "$bin has a run path into the build or source tree: $(grep PATH "$work/dynamic")"
  fi
}
# The installed program works: version, --info, a batch screenshot.
works() {
  local bin=$1
  local version
  version=$(run_clean "$bin" --version) || fail "$bin --version failed"
  [[ $version =~ ^quatview\ [0-9]+\.[0-9]+\.[0-9]+$ ]] || fail "--version printed '$version'"
  sample "$work/elsewhere/pyramid.obj"
  run_clean "$bin" --info pyramid.obj >"$work/info.json" || fail "--info failed"
  python3 - "$work/info.json" <<'PY' || fail "--info gave the wrong statistics: $(cat "$work/info.json")"
import json, sys
info = json.load(open(sys.argv[1]))[0]
assert info["vertices"] == 5 and info["faces"] == 5, info
assert info["face_sizes"] == {"3": 4, "4": 1}, info["face_sizes"]
assert info["closed"] is True, info
PY
  need_display
  run_clean "$bin" --batch --size 200x150 pyramid.obj --screenshot shot.png ||
    fail "the batch screenshot failed"
  # The same picture as the build tree's binary draws (a blank or failed
  # render would differ).
  run_clean "$build/bin/quatview" --batch --size 200x150 pyramid.obj --screenshot reference.png ||
    fail "the build tree's binary failed on the same screenshot"
  cmp -s "$work/elsewhere/shot.png" "$work/elsewhere/reference.png" ||
    fail "the installed binary's screenshot differs from the build tree's"
  png_is "$work/elsewhere/shot.png" 200 150 varied || fail "the screenshot is not a 200x150 PNG of a mesh"
  echo "$bin: $version, --info and a batch screenshot work from $work/elsewhere"
}

# gzip_n FILE: a gzip file as `gzip -9n` writes it: valid, no file name and
# no time stamp in its header (the same bytes on every build).
gzip_n() {
  gzip -t "$1" || fail "$1 is not a valid gzip file"
  python3 - "$1" <<'PY' || fail "$1 was not compressed with gzip -n (a name or a time stamp in its header)"
import sys
h = open(sys.argv[1], "rb").read(10)
assert h[3] & 0x08 == 0, "FNAME set"
assert h[4:8] == b"\0\0\0\0", "MTIME set"
PY
}
# The project version CMake configured (the one place it is set).
project_version() {
  sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt"
}
# make_deb: the .deb cpack makes of the build, as $deb.
make_deb() {
  out=$work/deb
  mkdir -p "$out"
  (cd "$build" && cpack -G DEB -B "$out" >"$work/cpack.log" 2>&1) || {
    cat "$work/cpack.log" >&2
    fail "cpack -G DEB failed"
  }
  deb=$out/quatview_$(project_version)_$(dpkg --print-architecture).deb
  [ -f "$deb" ] || fail "no $deb (cpack made: $(ls "$out"))"
}
# The copyright file is Debian's machine-readable format and names every
# licence the issue lists.
check_copyright() {
  local f=$1
  head -n 1 "$f" | grep -qx 'Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/' ||
    fail "$f is not in the machine-readable copyright format"
  for l in 'License: BSD-3-Clause' 'License: CC0-1.0' 'VTK.*BSD-3-Clause' 'Qt.*LGPL-3' \
    'OpenMesh.*BSD-3-Clause' 'GLM: MIT' 'nlohmann-json: MIT' 'Moreland'; do
    grep -q "$l" "$f" || fail "$f does not name '$l'"
  done
}

case "$check" in
  layout)
    p=$work/prefix
    install_to "$p"
    for f in bin/quatview share/applications/quatview.desktop share/mime/packages/quatview.xml \
      share/icons/hicolor/scalable/apps/quatview.svg share/man/man1/quatview.1.gz \
      share/doc/quatview/README.md share/doc/quatview/docs/architecture.md \
      share/doc/quatview/copyright share/doc/quatview/changelog.gz \
      share/metainfo/io.github.quatview.metainfo.xml share/lintian/overrides/quatview; do
      [ -f "$p/$f" ] || fail "cmake --install did not lay out $f"
    done
    for px in 16 24 32 48 64 128 256; do
      png=$p/share/icons/hicolor/${px}x${px}/apps/quatview.png
      [ -f "$png" ] || fail "no ${px}x${px} icon"
      png_is "$png" "$px" "$px" || fail "$png is not a ${px}x${px} PNG"
    done
    [ -x "$p/bin/quatview" ] || fail "bin/quatview is not executable"
    no_tree_paths "$p/bin/quatview"
    echo "layout: $(cd "$p" && find . -type f | sort | tr '\n' ' ')"
    ;;
  runs-anywhere)
    install_to "$work/prefix"
    works "$work/prefix/bin/quatview"
    ;;
  desktop-entry)
    install_to "$work/prefix"
    entry=$work/prefix/share/applications/quatview.desktop
    out=$(desktop-file-validate "$entry" 2>&1) || fail "desktop-file-validate: $out"
    # Hints are allowed (two main categories, as the issue asks); no warnings or errors.
    if grep -vE ': hint: |^$' <<<"$out" >"$work/validate"; then fail "desktop-file-validate: $out"; fi
    grep -qx 'Exec=quatview %F' "$entry" || fail "Exec is not 'quatview %F'"
    grep -qx 'Categories=Graphics;3DGraphics;Science;Viewer;' "$entry" || fail "Categories"
    # Every MIME type the entry claims is one shared-mime-info or our package defines.
    for t in $(sed -n 's/^MimeType=//p' "$entry" | tr ';' ' '); do
      grep -q "type=\"$t\"" "$work/prefix/share/mime/packages/quatview.xml" \
        /usr/share/mime/packages/freedesktop.org.xml || fail "MIME type $t is defined nowhere"
    done
    echo "desktop entry valid${out:+ ($out)}"
    ;;
  mime)
    install_to "$work/prefix"
    mime=$work/prefix/share/mime
    # update-mime-database refuses a malformed package; then the database it
    # builds from ours alone must know the types and their globs.
    cp /usr/share/mime/packages/freedesktop.org.xml "$mime/packages/" 2>/dev/null || true
    XDG_DATA_DIRS=$work/prefix/share update-mime-database "$mime" 2>&1 | (grep -v '^$' || true) >"$work/mime.log"
    [ -s "$work/mime.log" ] && fail "update-mime-database: $(cat "$work/mime.log")"
    # Every type the desktop entry claims (the format table's) is known, and
    # every extension quatview opens has its glob.
    entry=$work/prefix/share/applications/quatview.desktop
    types=$(sed -n 's/^MimeType=//p' "$entry" | tr ';' ' ')
    for t in $types; do
      [ -f "$mime/$t.xml" ] || fail "the MIME database has no $t"
    done
    grep -q 'quatview-session' "$mime/magic" || fail "no magic for a session's \"format\" field"
    globs='*.qvsession'
    # The formats --help names (its lines joined: Qt wraps them).
    formats=$(run_clean "$work/prefix/bin/quatview" --help | tr -s ' \n' ' ' |
      sed -n 's/.*Mesh files to open (\([^)]*\)).*/\1/p' | tr -d ',' | tr 'A-Z' 'a-z')
    for e in $formats; do
      globs="$globs *.$e"
    done
    [ "$globs" != '*.qvsession' ] || fail "--help names no formats"
    for g in $globs; do
      grep -qF ":$g" "$mime/globs2" || fail "no glob $g"
    done
    echo "MIME types: $(wc -w <<<"$types") known to update-mime-database, globs $globs"
    ;;
  man-page)
    install_to "$work/prefix"
    page=$work/prefix/share/man/man1/quatview.1.gz
    gzip_n "$page"
    text=$(MANWIDTH=200 man -l "$page" 2>/dev/null) || fail "man cannot read $page"
    options=$(run_clean "$work/prefix/bin/quatview" --help | grep -oE -- '--[a-z][a-z-]*' | sort -u)
    [ -n "$options" ] || fail "--help lists no options"
    for o in $options; do
      grep -qF -- "$o" <<<"$text" || fail "the man page does not mention $o"
    done
    echo "man page mentions all $(wc -w <<<"$options") options of --help"
    ;;
  appstream)
    install_to "$work/prefix"
    meta=$work/prefix/share/metainfo/io.github.quatview.metainfo.xml
    out=$(appstreamcli validate --no-net --explain "$meta" 2>&1) || fail "appstreamcli validate: $out"
    # No warnings either (infos and pedantic hints may stay).
    if grep -E '^(E|W): ' <<<"$out" >"$work/validate"; then fail "appstreamcli validate: $out"; fi
    version=$(project_version)
    grep -q "<release version=\"$version\"" "$meta" || fail "the metainfo has no release $version"
    grep -q "quatview-$version.png</image>" "$meta" || fail "the screenshot is not this version's"
    entry=$work/prefix/share/applications/quatview.desktop
    for t in $(sed -n 's/^MimeType=//p' "$entry" | tr ';' ' '); do
      grep -qF "<mediatype>$t</mediatype>" "$meta" || fail "the metainfo does not provide $t"
    done
    grep -qF '<launchable type="desktop-id">quatview.desktop</launchable>' "$meta" ||
      fail "the launchable is not the desktop entry"
    shot=$work/prefix/share/quatview/screenshots/quatview-$version.png
    png_is "$shot" 1248 702 varied || fail "$shot is not a 1248x702 picture of the sample"
    [ "$(run_clean "$work/prefix/bin/quatview" --version)" = "quatview $version" ] ||
      fail "--version is not the project version $version"
    zcat "$work/prefix/share/doc/quatview/changelog.gz" >"$work/changelog"
    [ "$(head -n 1 "$work/changelog")" = "quatview ($version) unstable; urgency=medium" ] ||
      fail "the changelog's newest entry is not $version"
    # One place for the version: a changelog whose newest release is not the
    # project's version stops the build.
    mkdir -p "$work/wrong"
    if python3 "$source/app/desktop/make_release_files.py" "$source/CHANGELOG.md" 9.9.9 "$entry" \
      "$source/app/desktop/io.github.quatview.metainfo.xml.in" "$work/wrong" 1 1 2>"$work/wrong.err"; then
      fail "make_release_files.py accepted version 9.9.9 against CHANGELOG.md's $version"
    fi
    grep -q "newest release is $version, but CMakeLists.txt's project version is 9.9.9" "$work/wrong.err" ||
      fail "the version mismatch is not explained: $(cat "$work/wrong.err")"
    echo "metainfo valid ($(grep -c '<mediatype>' "$meta") media types, release $version)${out:+: $out}"
    ;;
  deb)
    make_deb
    depends=$(dpkg-deb -f "$deb" Depends)
    for lib in libvtk9 libqt5widgets5 libopenmesh1 libc6; do
      grep -q "$lib" <<<"$depends" || fail "Depends does not name $lib: $depends"
    done
    for field in Package Version Architecture Maintainer Section Description; do
      [ -n "$(dpkg-deb -f "$deb" "$field")" ] || fail "the package has no $field"
    done
    [ "$(dpkg-deb -f "$deb" Version)" = "$(project_version)" ] || fail "the package's version"
    dpkg-deb -c "$deb" >"$work/contents"
    for f in ./usr/bin/quatview ./usr/share/applications/quatview.desktop \
      ./usr/share/man/man1/quatview.1.gz ./usr/share/mime/packages/quatview.xml \
      ./usr/share/doc/quatview/copyright ./usr/share/doc/quatview/changelog.gz \
      ./usr/share/metainfo/io.github.quatview.metainfo.xml; do
      grep -qF " $f" "$work/contents" || fail "the package lacks $f"
    done
    dpkg-deb -x "$deb" "$work/root"
    check_copyright "$work/root/usr/share/doc/quatview/copyright"
    gzip_n "$work/root/usr/share/doc/quatview/changelog.gz"
    gzip_n "$work/root/usr/share/man/man1/quatview.1.gz"
    bin=$work/root/usr/bin/quatview
    no_tree_paths "$bin"
    strings "$bin" >"$work/strings"
    if grep -qF -e "$source/" -e "$build/" "$work/strings"; then
      fail "the packaged binary names a path in the source or build tree"
    fi
    echo "$(basename "$deb"): $(du -h "$deb" | cut -f1), Depends: $depends"
    works "$bin"
    # Installed as a user installs it, `man quatview` finds the page. Only as
    # root, and only where no quatview is installed already (it is removed
    # again after).
    if [ "$(id -u)" -ne 0 ] || dpkg -s quatview >/dev/null 2>&1; then
      echo "SKIP part: apt-get install needs root and no installed quatview" >&2
    elif grep -rqs 'path-exclude=/usr/share/man' /etc/dpkg/dpkg.cfg.d/; then
      echo "SKIP part: this system's dpkg leaves man pages out (path-exclude)" >&2
    else
      trap 'DEBIAN_FRONTEND=noninteractive apt-get purge -y -q quatview >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
      DEBIAN_FRONTEND=noninteractive apt-get install -y -q "$deb" >"$work/apt.log" 2>&1 || {
        cat "$work/apt.log" >&2
        fail "apt-get install $deb failed"
      }
      [ "$(man -w quatview)" = /usr/share/man/man1/quatview.1.gz ] ||
        fail "man -w quatview finds '$(man -w quatview 2>&1)'"
      MANWIDTH=100 man quatview >"$work/man.txt" 2>/dev/null || fail "man quatview failed"
      grep -q -- '--batch' "$work/man.txt" || fail "man quatview does not show the page"
      [ "$(quatview --version)" = "quatview $(project_version)" ] || fail "the installed quatview's version"
      echo "apt-get install: man quatview finds /usr/share/man/man1/quatview.1.gz"
    fi
    ;;
  lintian)
    command -v lintian >/dev/null || {
      echo "SKIP: lintian is not installed (apt-get install lintian; dev.sh does)" >&2
      exit 77
    }
    make_deb
    # lintian warns that it runs as root on stderr; the tags go to stdout.
    lintian --display-info --pedantic --show-overrides "$deb" >"$work/lintian" 2>"$work/lintian.err" || true
    if grep -E '^(E|W): ' "$work/lintian" >"$work/bad"; then
      fail "lintian: $(cat "$work/bad")"
    fi
    grep -q '^E\|^W' "$work/lintian.err" && fail "lintian: $(cat "$work/lintian.err")"
    echo "lintian: no errors, no warnings; left: $(grep -E '^(I|O|P): ' "$work/lintian" | tr '\n' ';')"
    ;;
  *)
    fail "unknown check '$check'"
    ;;
esac
