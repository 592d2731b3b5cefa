// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A std::streambuf that writes straight to a file and remembers the first
// write error. OpenMesh's writers report success whatever their stream's
// state (a full disk gives a silently truncated file), so saveMesh() hands
// them a stream over this buffer and asks it afterwards.
#include <array>
#include <streambuf>
#include <string>

namespace qv {

class FileOutBuf : public std::streambuf {
public:
  // Opens `path` for writing, truncating it; throws std::system_error.
  explicit FileOutBuf(const std::string& path);
  ~FileOutBuf() override;
  FileOutBuf(const FileOutBuf&) = delete;
  FileOutBuf& operator=(const FileOutBuf&) = delete;

  // Writes what is buffered, flushes the file to the disk and closes it.
  // Throws std::system_error naming the file (e.g. "No space left on
  // device") if this or any earlier write failed.
  void finish();

protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int sync() override;

private:
  bool drain();                           // the buffer to the file; false after an error
  bool put(const char* s, std::size_t n); // straight to the file

  std::string path_;
  int fd_ = -1;
  int error_ = 0; // errno of the first failure
  std::array<char, 1 << 16> buffer_{};
};

} // namespace qv
