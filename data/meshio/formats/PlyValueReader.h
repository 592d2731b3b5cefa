// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reads the values of a PLY body one at a time, ASCII or binary (either byte
// order), never past the end of the data.
#include "meshio/formats/PlyHeader.h"
#include "meshio/formats/TextScan.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace qv {

struct PlyValue {
  NumberStatus status = NumberStatus::Ok;
  double real = 0.0;        // every type
  long long integer = 0;    // integer types
  std::string_view token;   // ASCII: the text read
  std::string text() const; // for messages: the token, or the binary value printed
};

class PlyValueReader {
public:
  PlyValueReader(std::string_view body, PlyEncoding encoding);

  // Reads one value; false at the end of the data.
  bool read(PlyType type, PlyValue& out);
  // Skips `count` values; false when the data ends first.
  bool skip(PlyType type, std::uint64_t count);

  bool binary() const { return encoding_ != PlyEncoding::Ascii; }
  // What is left: bytes (binary) or whitespace-separated tokens (ASCII).
  std::uint64_t remaining() const;

private:
  bool nextToken(std::string_view& token);
  std::string_view body_;
  PlyEncoding encoding_;
  std::size_t pos_ = 0;
  std::uint64_t tokensLeft_ = 0;
};

} // namespace qv
