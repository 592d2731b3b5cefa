// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A file named inside another (a .vtm's blocks, a .pvtu's pieces): the path
// as written is taken relative to the naming file's folder and must stay in
// it, and must name a regular file. A collection someone hands you should not
// make quatview read /etc/passwd, a device (/dev/zero never ends) or a FIFO
// (a read that never returns).
#include <stdexcept>
#include <string>

namespace qv {

class ContainedPathError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// The absolute, normalised path of `written` as `namingFile` names it.
// Throws ContainedPathError saying what is wrong ("names '../x.vtu', which
// is outside its folder"; "... which does not exist"; "... which is a
// device"). The check is on the path as written (lexically), so a folder of
// symbolic links to a scratch disk still works; what the path ends on must
// still be a regular file.
std::string resolveContainedPath(const std::string& namingFile, const std::string& written);

} // namespace qv
