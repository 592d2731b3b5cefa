// SPDX-License-Identifier: BSD-3-Clause
#include "fileio/ScratchFile.h"

#include <cerrno>
#include <fcntl.h>
#include <stdlib.h>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace qv {
namespace {
[[noreturn]] void fail(const std::string& what) {
  throw std::system_error(errno, std::generic_category(), what);
}
} // namespace

ScratchFile::ScratchFile(const std::filesystem::path& dir, const std::string& prefix,
                         const std::string& suffix) {
  const std::string pattern = (dir / (prefix + "XXXXXX" + suffix)).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd < 0) {
    fail("cannot create a temporary file in " + dir.string());
  }
  ::close(fd);
  path_ = name.data();
}

ScratchFile::~ScratchFile() {
  if (!released_ && !path_.empty()) {
    ::unlink(path_.c_str());
  }
}

void ScratchFile::write(std::string_view bytes) {
  const int fd = ::open(path_.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) {
    fail("cannot open " + path_);
  }
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      const int saved = errno;
      ::close(fd);
      errno = saved;
      fail("cannot write " + path_);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    fail("cannot write " + path_);
  }
}

void ScratchFile::sync() {
  const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    fail("cannot open " + path_);
  }
  const int r = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  if (r != 0) {
    errno = saved;
    fail("cannot flush " + path_);
  }
}

} // namespace qv
