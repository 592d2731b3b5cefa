// SPDX-License-Identifier: BSD-3-Clause
#include "fileio/FileOutBuf.h"

#include <cerrno>
#include <fcntl.h>
#include <system_error>
#include <unistd.h>

namespace qv {

FileOutBuf::FileOutBuf(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd_ < 0) {
    throw std::system_error(errno, std::generic_category(), "cannot open " + path);
  }
  setp(buffer_.data(), buffer_.data() + buffer_.size());
}

FileOutBuf::~FileOutBuf() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

bool FileOutBuf::put(const char* s, std::size_t n) {
  while (n > 0 && error_ == 0) {
    const ssize_t w = ::write(fd_, s, n);
    if (w < 0) {
      if (errno != EINTR) {
        error_ = errno;
      }
      continue;
    }
    s += w;
    n -= static_cast<std::size_t>(w);
  }
  return error_ == 0;
}

bool FileOutBuf::drain() {
  const bool ok = put(pbase(), static_cast<std::size_t>(pptr() - pbase()));
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  return ok;
}

FileOutBuf::int_type FileOutBuf::overflow(int_type c) {
  if (!drain()) {
    return traits_type::eof();
  }
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

std::streamsize FileOutBuf::xsputn(const char* s, std::streamsize n) {
  if (n <= epptr() - pptr()) {
    traits_type::copy(pptr(), s, static_cast<std::size_t>(n));
    pbump(static_cast<int>(n));
    return n;
  }
  // Large blocks (binary vertex arrays) skip the buffer.
  if (!drain() || !put(s, static_cast<std::size_t>(n))) {
    return 0;
  }
  return n;
}

int FileOutBuf::sync() {
  return drain() ? 0 : -1;
}

void FileOutBuf::finish() {
  drain();
  if (error_ == 0 && ::fsync(fd_) != 0) {
    error_ = errno; // delayed allocation: the disk may say no only now
  }
  if (::close(fd_) != 0 && error_ == 0) {
    error_ = errno;
  }
  fd_ = -1;
  if (error_ != 0) {
    throw std::system_error(error_, std::generic_category(), "cannot write " + path_);
  }
}

} // namespace qv
