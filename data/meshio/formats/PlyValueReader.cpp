// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/PlyValueReader.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace qv {
namespace {

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

std::uint64_t loadUnsigned(const unsigned char* p, std::size_t n, bool bigEndian) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t shift = 8 * (bigEndian ? (n - 1 - i) : i);
    v |= static_cast<std::uint64_t>(p[i]) << shift;
  }
  return v;
}

} // namespace

std::string PlyValue::text() const {
  if (!token.empty()) {
    return printable(token);
  }
  if (std::isnan(real)) {
    return "nan";
  }
  if (std::isinf(real)) {
    return real > 0 ? "inf" : "-inf";
  }
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, real);
  return std::string(buf, r.ptr);
}

PlyValueReader::PlyValueReader(std::string_view body, PlyEncoding encoding)
    : body_(body), encoding_(encoding) {
  if (!binary()) {
    bool inToken = false;
    for (char c : body_) {
      const bool blank = isBlank(c);
      if (!blank && !inToken) {
        ++tokensLeft_;
      }
      inToken = !blank;
    }
  }
}

std::uint64_t PlyValueReader::remaining() const {
  return binary() ? body_.size() - pos_ : tokensLeft_;
}

bool PlyValueReader::nextToken(std::string_view& token) {
  while (pos_ < body_.size() && isBlank(body_[pos_])) {
    ++pos_;
  }
  if (pos_ >= body_.size()) {
    return false;
  }
  const std::size_t start = pos_;
  while (pos_ < body_.size() && !isBlank(body_[pos_])) {
    ++pos_;
  }
  token = body_.substr(start, pos_ - start);
  --tokensLeft_;
  return true;
}

bool PlyValueReader::read(PlyType type, PlyValue& out) {
  out = PlyValue{};
  if (!binary()) {
    if (!nextToken(out.token)) {
      return false;
    }
    std::string_view t = out.token;
    if (!t.empty() && t[0] == '+') {
      t.remove_prefix(1);
    }
    const char* end = t.data() + t.size();
    if (plyTypeIsInteger(type)) {
      auto r = std::from_chars(t.data(), end, out.integer);
      out.status = (r.ec == std::errc() && r.ptr == end && !t.empty()) ? NumberStatus::Ok
                                                                       : NumberStatus::Invalid;
      out.real = static_cast<double>(out.integer);
    } else {
      auto r = std::from_chars(t.data(), end, out.real, std::chars_format::general);
      if (r.ptr != end || t.empty()) {
        out.status = NumberStatus::Invalid;
      } else if (r.ec == std::errc::result_out_of_range) {
        out.status = NumberStatus::OutOfRange;
      } else if (r.ec != std::errc()) {
        out.status = NumberStatus::Invalid;
      } else if (!std::isfinite(out.real)) {
        out.status = NumberStatus::NonFinite;
      }
    }
    return true;
  }
  const std::size_t n = plyTypeSize(type);
  if (body_.size() - pos_ < n) {
    return false;
  }
  const auto* p = reinterpret_cast<const unsigned char*>(body_.data() + pos_);
  pos_ += n;
  const std::uint64_t u = loadUnsigned(p, n, encoding_ == PlyEncoding::BinaryBigEndian);
  switch (type) {
  case PlyType::Int8:
    out.integer = static_cast<std::int8_t>(u);
    break;
  case PlyType::UInt8:
  case PlyType::UInt16:
  case PlyType::UInt32:
    out.integer = static_cast<long long>(u);
    break;
  case PlyType::Int16:
    out.integer = static_cast<std::int16_t>(u);
    break;
  case PlyType::Int32:
    out.integer = static_cast<std::int32_t>(u);
    break;
  case PlyType::Float32: {
    const auto bits = static_cast<std::uint32_t>(u);
    float f = 0.0f;
    std::memcpy(&f, &bits, sizeof f);
    out.real = f;
    break;
  }
  case PlyType::Float64: {
    double d = 0.0;
    std::memcpy(&d, &u, sizeof d);
    out.real = d;
    break;
  }
  }
  if (plyTypeIsInteger(type)) {
    out.real = static_cast<double>(out.integer);
  } else if (!std::isfinite(out.real)) {
    out.status = NumberStatus::NonFinite;
  }
  return true;
}

bool PlyValueReader::skip(PlyType type, std::uint64_t count) {
  if (binary()) {
    const std::uint64_t n = plyTypeSize(type);
    if (count > (body_.size() - pos_) / n) {
      pos_ = body_.size();
      return false;
    }
    pos_ += static_cast<std::size_t>(count * n);
    return true;
  }
  if (count > tokensLeft_) {
    pos_ = body_.size();
    tokensLeft_ = 0;
    return false;
  }
  std::string_view token;
  for (std::uint64_t i = 0; i < count; ++i) {
    nextToken(token);
  }
  return true;
}

} // namespace qv
