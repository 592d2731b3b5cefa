// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Folders where writing fails, for the failed-write tests: a tiny tmpfs that
// is filled up (a full disk) or remounted read-only, and a child process with
// RLIMIT_FSIZE (a full disk without root). Tests run as root, so chmod alone
// would not stop a write.
//
// The mounts are made in a private mount namespace of the test process (when
// unshare is allowed), so nobody else sees them and they vanish with the
// process even if a test crashes; the quatview processes a test starts
// inherit the namespace.
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <sched.h>
#include <sstream>
#include <string>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace qvtest {

inline std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void putBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    throw std::runtime_error("cannot write " + path);
  }
}

// The file still holds exactly `old`; on failure, says how it differs
// (without printing megabytes of mesh).
inline ::testing::AssertionResult holdsExactly(const std::string& path, const std::string& old) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return ::testing::AssertionFailure() << path << " is gone";
  }
  const std::string now = fileBytes(path);
  if (now == old) {
    return ::testing::AssertionSuccess();
  }
  std::size_t at = 0;
  while (at < now.size() && at < old.size() && now[at] == old[at]) {
    ++at;
  }
  return ::testing::AssertionFailure()
         << path << " was changed: " << now.size() << " bytes instead of " << old.size()
         << ", first difference at byte " << at << "; now begins "
         << ::testing::PrintToString(now.substr(0, 48));
}

// The names in a folder, sorted.
inline std::vector<std::string> namesIn(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// A tmpfs of `kib` KiB mounted on `dir` (created) until destruction.
class SmallTmpfs {
public:
  SmallTmpfs(const std::filesystem::path& dir, int kib) : dir_(dir) {
    privateMountNamespace();
    std::filesystem::create_directories(dir_);
    const std::string options = "size=" + std::to_string(kib) + "k,mode=0755";
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) != 0) {
      error_ = std::string("mount -t tmpfs -o ") + options + " tmpfs " + dir_.string() + ": " +
               std::strerror(errno);
      return;
    }
    mounted_ = true;
  }
  ~SmallTmpfs() {
    if (mounted_) {
      ::umount2(dir_.c_str(), MNT_DETACH);
    }
  }
  SmallTmpfs(const SmallTmpfs&) = delete;
  SmallTmpfs& operator=(const SmallTmpfs&) = delete;

  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  const std::filesystem::path& path() const { return dir_; }

  // Fills the file system with "filler" until a write fails with ENOSPC, then
  // gives `leaveKib` KiB back. Returns false when it did not fill up.
  bool fill(int leaveKib = 0) {
    const std::string filler = file("filler");
    const int fd = ::open(filler.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
      return false;
    }
    const std::vector<char> block(4096, 'f');
    off_t size = 0;
    int err = 0;
    for (;;) {
      const ssize_t n = ::write(fd, block.data(), block.size());
      if (n <= 0) {
        err = errno;
        break;
      }
      size += n;
    }
    bool ok = err == ENOSPC;
    if (ok && leaveKib > 0) {
      ok = ::ftruncate(fd, size > leaveKib * 1024 ? size - leaveKib * 1024 : 0) == 0;
    }
    ::close(fd);
    return ok;
  }

  // Makes the mounted file system read-only.
  bool remountReadOnly() {
    return ::mount(nullptr, dir_.c_str(), nullptr, MS_REMOUNT | MS_RDONLY | MS_NOSUID | MS_NODEV,
                   nullptr) == 0;
  }

private:
  static void privateMountNamespace() {
    static const bool done = [] {
      if (::unshare(CLONE_NEWNS) != 0) {
        return false; // mounts are then visible to others until unmounted
      }
      // Our mounts must not propagate back to the parent namespace.
      return ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) == 0;
    }();
    (void)done;
  }

  std::filesystem::path dir_;
  bool mounted_ = false;
  std::string error_;
};

#define QV_REQUIRE_MOUNT(fs)                                                                       \
  do {                                                                                             \
    if (!(fs).mounted()) {                                                                         \
      GTEST_SKIP() << "cannot mount a small tmpfs (" << (fs).error()                               \
                   << "); these tests need root (CI runs as root)";                                \
    }                                                                                              \
  } while (0)

// What a child process reported.
struct ChildResult {
  int exitCode = -1; // -1: killed by a signal
  std::string message;
};

// Runs `body` in a forked child whose files may not grow beyond `limitBytes`
// (RLIMIT_FSIZE, SIGXFSZ ignored so write() fails with EFBIG: a full disk
// without root). `body` returns the exit code and fills the message.
inline ChildResult runWithFileSizeLimit(std::size_t limitBytes,
                                        const std::function<int(std::string&)>& body) {
  int fds[2];
  if (::pipe(fds) != 0) {
    return {-1, std::string("pipe: ") + std::strerror(errno)};
  }
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    return {-1, std::string("fork: ") + std::strerror(errno)};
  }
  if (pid == 0) {
    ::close(fds[0]);
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{static_cast<rlim_t>(limitBytes), static_cast<rlim_t>(limitBytes)};
    int code = 3;
    std::string message;
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) {
      message = std::string("setrlimit: ") + std::strerror(errno);
    } else {
      try {
        code = body(message);
      } catch (const std::exception& e) {
        code = 4;
        message = std::string("unexpected exception: ") + e.what();
      }
    }
    std::size_t done = 0;
    while (done < message.size()) {
      const ssize_t n = ::write(fds[1], message.data() + done, message.size() - done);
      if (n <= 0) {
        break;
      }
      done += static_cast<std::size_t>(n);
    }
    ::close(fds[1]);
    ::_exit(code); // no atexit handlers, no gtest teardown in the child
  }
  ::close(fds[1]);
  ChildResult r;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(fds[0], buf, sizeof buf)) > 0) {
    r.message.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

} // namespace qvtest
