// SPDX-License-Identifier: BSD-3-Clause
#include "series/StepTimeValue.h"

#include "meshio/MeshLoader.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace qv {
namespace {

std::optional<double> number(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) {
    return std::nullopt;
  }
  text.remove_prefix(first);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr == text.data() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

// The value of attribute `name` in a tag's text (`name="..."`).
std::optional<std::string_view> attribute(std::string_view tag, std::string_view name) {
  for (std::size_t at = tag.find(name); at != std::string_view::npos; at = tag.find(name, at + 1)) {
    const bool starts = at > 0 && (tag[at - 1] == ' ' || tag[at - 1] == '\t' ||
                                   tag[at - 1] == '\n' || tag[at - 1] == '\r');
    std::size_t p = at + name.size();
    if (!starts || p + 1 >= tag.size() || tag[p] != '=' || tag[p + 1] != '"') {
      continue;
    }
    p += 2;
    const std::size_t end = tag.find('"', p);
    if (end == std::string_view::npos) {
      return std::nullopt;
    }
    return tag.substr(p, end - p);
  }
  return std::nullopt;
}

int base64Value(char c) {
  if (c >= 'A' && c <= 'Z') {
    return c - 'A';
  }
  if (c >= 'a' && c <= 'z') {
    return c - 'a' + 26;
  }
  if (c >= '0' && c <= '9') {
    return c - '0' + 52;
  }
  return c == '+' ? 62 : c == '/' ? 63 : -1;
}

std::string base64Decode(std::string_view text, std::size_t atMost) {
  std::string out;
  unsigned buffer = 0;
  int bits = 0;
  for (char c : text) {
    const int v = base64Value(c);
    if (v < 0) {
      continue; // white space, padding
    }
    buffer = (buffer << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((buffer >> bits) & 0xffu);
      if (out.size() == atMost) {
        break;
      }
    }
  }
  return out;
}

// A value of `type` ("Float64", "Float32") from raw bytes of the file's order.
std::optional<double> rawValue(std::string_view bytes, std::string_view type, bool bigEndian) {
  const std::size_t size = type == "Float64" ? 8 : type == "Float32" ? 4 : 0;
  if (size == 0 || bytes.size() < size) {
    return std::nullopt;
  }
  unsigned char b[8];
  std::memcpy(b, bytes.data(), size);
  const std::uint16_t probe = 1;
  const bool hostBig = *reinterpret_cast<const unsigned char*>(&probe) == 0;
  if (bigEndian != hostBig) {
    for (std::size_t i = 0; i < size / 2; ++i) {
      std::swap(b[i], b[size - 1 - i]);
    }
  }
  double v = 0.0;
  if (size == 8) {
    std::memcpy(&v, b, 8);
  } else {
    float f = 0.0f;
    std::memcpy(&f, b, 4);
    v = f;
  }
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

std::optional<double> xmlTimeValue(std::string_view head) {
  const std::size_t rootAt = head.find("<VTKFile");
  const std::size_t fieldAt = head.find("<FieldData");
  if (rootAt == std::string_view::npos || fieldAt == std::string_view::npos) {
    return std::nullopt;
  }
  const std::string_view root = head.substr(rootAt, head.find('>', rootAt) - rootAt);
  const std::size_t fieldEnd = head.find("</FieldData>", fieldAt);
  const std::string_view field = head.substr(
      fieldAt, fieldEnd == std::string_view::npos ? std::string_view::npos : fieldEnd - fieldAt);
  for (std::size_t at = field.find("<DataArray"); at != std::string_view::npos;
       at = field.find("<DataArray", at + 1)) {
    const std::size_t close = field.find('>', at);
    if (close == std::string_view::npos) {
      return std::nullopt;
    }
    const std::string_view tag = field.substr(at, close - at);
    if (attribute(tag, "Name") != std::string_view("TimeValue")) {
      continue;
    }
    const auto tuples = attribute(tag, "NumberOfTuples");
    if (tuples && number(*tuples) != 1.0) {
      return std::nullopt; // a list of times is no one step's time
    }
    const std::string_view format = attribute(tag, "format").value_or("");
    const std::size_t textEnd = field.find('<', close);
    const std::string_view text = tag.back() == '/' || textEnd == std::string_view::npos
                                      ? std::string_view()
                                      : field.substr(close + 1, textEnd - close - 1);
    if (format == "ascii") {
      return number(text);
    }
    const auto low = attribute(tag, "RangeMin");
    const auto high = attribute(tag, "RangeMax");
    if (low && high && number(*low) && number(*low) == number(*high)) {
      return number(*low);
    }
    if (format == "binary" && !attribute(root, "compressor")) {
      const std::size_t header =
          attribute(root, "header_type") == std::string_view("UInt64") ? 8 : 4;
      const std::string bytes = base64Decode(text, header + 8);
      const bool big = attribute(root, "byte_order") == std::string_view("BigEndian");
      return bytes.size() > header ? rawValue(std::string_view(bytes).substr(header),
                                              attribute(tag, "type").value_or(""), big)
                                   : std::nullopt;
    }
    return std::nullopt;
  }
  return std::nullopt;
}

std::optional<double> legacyTimeValue(std::string_view head) {
  const bool binary = head.substr(0, 512).find("\nBINARY") != std::string_view::npos;
  const std::size_t field = head.find("FIELD ");
  if (field == std::string_view::npos) {
    return std::nullopt;
  }
  const std::size_t at = head.find("\nTimeValue ", field);
  if (at == std::string_view::npos) {
    return std::nullopt;
  }
  const std::size_t lineEnd = head.find('\n', at + 1);
  if (lineEnd == std::string_view::npos) {
    return std::nullopt;
  }
  const std::string_view line = head.substr(at + 1, lineEnd - at - 1); // "TimeValue 1 1 double"
  const bool isDouble = line.find(" double") != std::string_view::npos;
  if (line.find(" 1 1 ") == std::string_view::npos ||
      (!isDouble && line.find(" float") == std::string_view::npos)) {
    return std::nullopt;
  }
  const std::string_view rest = head.substr(lineEnd + 1);
  if (binary) {
    return rawValue(rest, isDouble ? "Float64" : "Float32", true);
  }
  return number(rest.substr(0, rest.find('\n')));
}

} // namespace

std::optional<double> timeValueInHead(std::string_view head, const std::string& extension) {
  if (extension == "vtk") {
    return legacyTimeValue(head);
  }
  if (extension == "vtu" || extension == "vtp" || extension == "vts" || extension == "vtr" ||
      extension == "vti") {
    return xmlTimeValue(head);
  }
  return std::nullopt;
}

std::optional<double> stepTimeValue(const std::string& path) {
  const std::string ext = meshExtension(path);
  if (ext != "vtk" && ext != "vtu" && ext != "vtp" && ext != "vts" && ext != "vtr" &&
      ext != "vti") {
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  std::string head(kTimeValueHeadBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return timeValueInHead(head, ext);
}

} // namespace qv
