#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes what a release says of itself from CHANGELOG.md (Keep a Changelog):

  make_release_files.py CHANGELOG.md VERSION DESKTOP METAINFO_IN OUT_DIR W H

OUT_DIR/changelog             Debian's changelog (the package gzips it)
OUT_DIR/io.github.quatview.metainfo.xml
                              AppStream metadata: the releases from the
                              changelog, the MIME types from the desktop entry
                              the build wrote (so from the format table), the
                              screenshot's size W x H.

VERSION is CMake's project version; the newest release in the changelog must
be that version, or nothing is written (one place for the version). The
Debian entries are dated at noon UTC of the release day, so the files are
the same on every build.
"""
import datetime
import re
import sys
import textwrap
from xml.sax.saxutils import escape

MAINTAINER = "quatview developers <maintainers@quatview.invalid>"


def fail(message):
    sys.exit("make_release_files: " + message)


def releases(changelog_path):
    """[(version, date, [(section, [item, ...]), ...]), ...], newest first."""
    out = []
    section = None
    item = None
    for line in open(changelog_path, encoding="utf-8"):
        line = line.rstrip("\n")
        m = re.match(r"^## \[(\d+\.\d+\.\d+)\] - (\d{4}-\d{2}-\d{2})$", line)
        if m:
            out.append((m.group(1), m.group(2), []))
            section = item = None
            continue
        if line.startswith("## "):  # [Unreleased] and anything else: not a release
            section = item = None
            if out:
                out.append(None)
            continue
        if not out or out[-1] is None:
            continue
        m = re.match(r"^### (\w+)$", line)
        if m:
            section = (m.group(1), [])
            out[-1][2].append(section)
            item = None
            continue
        if section and line.startswith("- "):
            item = [line[2:].strip()]
            section[1].append(item)
        elif item is not None and line.startswith("  ") and line.strip():
            item.append(line.strip())
        elif not line.strip():
            item = None
    found = [r for r in out if r is not None]
    for version, _, sections in found:
        for _, items in sections:
            items[:] = [" ".join(i) for i in items]
    return found


def debian_changelog(found):
    text = []
    for version, date, sections in found:
        day = datetime.datetime.strptime(date, "%Y-%m-%d").replace(
            hour=12, tzinfo=datetime.timezone.utc)
        text.append("quatview (%s) unstable; urgency=medium\n\n" % version)
        for name, items in sections:
            for item in items:
                wrapped = textwrap.wrap("%s: %s" % (name, item), 74)
                text.append("  * " + "\n    ".join(wrapped) + "\n")
        text.append("\n -- %s  %s\n\n" % (MAINTAINER, day.strftime("%a, %d %b %Y %H:%M:%S +0000")))
    return "".join(text).rstrip("\n") + "\n"


def metainfo_releases(found):
    out = []
    for version, date, sections in found:
        out.append('    <release version="%s" date="%s">' % (version, date))
        out.append("      <description>")
        for name, items in sections:
            out.append("        <p>%s:</p>" % escape(name))
            out.append("        <ul>")
            for item in items:
                plain = item.replace("`", "")
                out.append("          <li>%s</li>" % escape(plain))
            out.append("        </ul>")
        out.append("      </description>")
        out.append("    </release>")
    return "\n".join(out)


def mediatypes(desktop_path):
    for line in open(desktop_path, encoding="utf-8"):
        if line.startswith("MimeType="):
            types = [t for t in line.strip()[len("MimeType="):].split(";") if t]
            return "\n".join("    <mediatype>%s</mediatype>" % escape(t) for t in types)
    fail(desktop_path + " has no MimeType line")


def main():
    if len(sys.argv) != 8:
        fail("usage: CHANGELOG.md VERSION DESKTOP METAINFO_IN OUT_DIR WIDTH HEIGHT")
    changelog, version, desktop, template, out_dir, width, height = sys.argv[1:]
    found = releases(changelog)
    if not found:
        fail(changelog + " names no release ('## [X.Y.Z] - YYYY-MM-DD')")
    if found[0][0] != version:
        fail("%s's newest release is %s, but CMakeLists.txt's project version is %s"
             % (changelog, found[0][0], version))
    with open(out_dir + "/changelog", "w", encoding="utf-8") as f:
        f.write(debian_changelog(found))
    text = open(template, encoding="utf-8").read()
    for marker, value in (("@MEDIATYPES@", mediatypes(desktop)),
                          ("@RELEASES@", metainfo_releases(found)),
                          ("@VERSION@", version),
                          ("@SCREENSHOT_WIDTH@", width),
                          ("@SCREENSHOT_HEIGHT@", height)):
        if marker not in text:
            fail(template + " has no " + marker)
        text = text.replace(marker, value)
    with open(out_dir + "/io.github.quatview.metainfo.xml", "w", encoding="utf-8") as f:
        f.write(text)


main()
