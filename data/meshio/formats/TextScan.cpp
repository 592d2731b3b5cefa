// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/TextScan.h"

#include "meshio/formats/MeshFileScan.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace qv {

TextLines::TextLines(std::string_view text) : text_(text) {}

bool TextLines::next(std::string_view& line) {
  if (pos_ >= text_.size()) {
    return false;
  }
  std::size_t end = text_.find('\n', pos_);
  if (end == std::string_view::npos) {
    end = text_.size();
  }
  line = text_.substr(pos_, end - pos_);
  if (!line.empty() && line.back() == '\r') {
    line.remove_suffix(1);
  }
  pos_ = end + 1;
  ++line_;
  return true;
}

void splitTokens(std::string_view line, std::vector<std::string_view>& out, char commentChar) {
  out.clear();
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\f' ||
                     line[i] == '\v')) {
      ++i;
    }
    if (i >= n || (commentChar != 0 && line[i] == commentChar)) {
      return;
    }
    const std::size_t start = i;
    while (i < n && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != '\f' &&
           line[i] != '\v' && !(commentChar != 0 && line[i] == commentChar)) {
      ++i;
    }
    out.push_back(line.substr(start, i - start));
  }
}

NumberStatus parseFloat(std::string_view token, float& out) {
  if (!token.empty() && token[0] == '+') {
    token.remove_prefix(1);
  }
  if (token.empty() || token[0] == '+') {
    return NumberStatus::Invalid;
  }
  double d = 0.0;
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, d, std::chars_format::general);
  if (ptr != end) {
    return NumberStatus::Invalid;
  }
  if (ec == std::errc::result_out_of_range) {
    // Beyond double: tiny magnitudes round to zero, huge ones cannot be stored.
    long double ld = 0.0L;
    auto r = std::from_chars(token.data(), end, ld, std::chars_format::general);
    if (r.ec == std::errc() && std::fabs(ld) < 1.0L) {
      out = 0.0f;
      return NumberStatus::Ok;
    }
    return NumberStatus::OutOfRange;
  }
  if (ec != std::errc()) {
    return NumberStatus::Invalid;
  }
  if (!std::isfinite(d)) {
    return NumberStatus::NonFinite;
  }
  if (std::fabs(d) > static_cast<double>(std::numeric_limits<float>::max())) {
    return NumberStatus::OutOfRange;
  }
  out = static_cast<float>(d);
  return NumberStatus::Ok;
}

bool parseInteger(std::string_view token, long long& out) {
  if (!token.empty() && token[0] == '+') {
    token.remove_prefix(1);
  }
  if (token.empty() || token[0] == '+') {
    return false;
  }
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end;
}

std::string printable(std::string_view token, std::size_t maxLength) {
  std::string s;
  for (char c : token.substr(0, maxLength)) {
    const auto u = static_cast<unsigned char>(c);
    s += (u < 0x20 || u >= 0x7f) ? '?' : c; // keep messages printable
  }
  if (token.size() > maxLength) {
    s += "...";
  }
  return s;
}

std::string quoted(std::string_view token) {
  return "'" + printable(token) + "'";
}

std::string numberProblem(NumberStatus status, std::string_view token, const char* what) {
  switch (status) {
  case NumberStatus::NonFinite:
    return std::string("a non-finite ") + what + " (" + printable(token) + ")";
  case NumberStatus::OutOfRange:
    return std::string("a ") + what + " outside the float range (" + printable(token) + ")";
  case NumberStatus::Invalid:
  case NumberStatus::Ok:
    break;
  }
  return std::string("an invalid ") + what + " " + quoted(token);
}

std::string counted(std::size_t n, const char* singular, const char* pluralForm) {
  return std::to_string(n) + " " + (n == 1 ? singular : pluralForm);
}

std::string_view checkedText(std::string_view bytes, const char* formatName) {
  if (bytes.substr(0, 3) == "\xEF\xBB\xBF") {
    bytes.remove_prefix(3);
  }
  const std::size_t nul = bytes.find('\0');
  if (nul != std::string_view::npos) {
    throw MeshFormatError("contains a NUL byte at offset " + std::to_string(nul) +
                          ", so it is not a text " + formatName + " file");
  }
  return bytes;
}

void appendNumber(std::string& out, float value) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, r.ptr);
}

void appendNumber(std::string& out, long long value) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, r.ptr);
}

} // namespace qv
