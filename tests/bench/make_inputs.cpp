// SPDX-License-Identifier: BSD-3-Clause
// Writes the benchmark inputs: the noisy height field and the closed wavy
// torus of BenchInputs.h at 100k, 1M and 5M triangles as binary PLY, binary
// STL, OBJ, OFF and ASCII PLY (grid-1M.ply, torus-1M.obj, grid-1M.ascii.ply).
//   make_inputs [--out DIR] [--sizes 100k,1M,5M] [--force]
// Files that exist are kept (generate once, reuse); each is written to a
// temporary name and renamed, so an interrupted run leaves nothing half done.
#include "BenchInputs.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;
using qvbench::GridSize;

namespace {

bool littleEndian() {
  const std::uint32_t one = 1;
  unsigned char b = 0;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

// Buffered output to a FILE*, with shortest round-trip float text.
class Writer {
public:
  explicit Writer(const std::string& path) : file_(std::fopen(path.c_str(), "wb")) {
    buf_.reserve(kChunk + 256);
  }
  ~Writer() {
    if (file_) {
      std::fclose(file_);
    }
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  bool ok() const { return file_ != nullptr && !failed_; }
  void text(const char* s) { bytes(s, std::strlen(s)); }
  void text(const std::string& s) { bytes(s.data(), s.size()); }
  void bytes(const void* p, std::size_t n) {
    buf_.append(static_cast<const char*>(p), n);
    maybeFlush();
  }
  template <typename T> void raw(T v) { bytes(&v, sizeof v); }
  void number(float f) {
    char tmp[32];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, f);
    buf_.append(tmp, r.ptr);
  }
  void number(std::uint32_t u) {
    char tmp[16];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, u);
    buf_.append(tmp, r.ptr);
  }
  void ch(char c) {
    buf_ += c;
    maybeFlush();
  }
  bool close() {
    flush();
    if (file_ && std::fclose(file_) != 0) {
      failed_ = true;
    }
    file_ = nullptr;
    return !failed_;
  }

private:
  static constexpr std::size_t kChunk = 8u << 20;
  void maybeFlush() {
    if (buf_.size() >= kChunk) {
      flush();
    }
  }
  void flush() {
    if (file_ && !buf_.empty() && std::fwrite(buf_.data(), 1, buf_.size(), file_) != buf_.size()) {
      failed_ = true;
    }
    buf_.clear();
  }
  std::FILE* file_;
  std::string buf_;
  bool failed_ = false;
};

void writeVertexLines(Writer& w, const std::vector<float>& pts, const char* prefix);
void writeFaceLines(Writer& w, const std::vector<std::uint32_t>& tris);

void writePly(Writer& w, const std::vector<float>& pts, const std::vector<std::uint32_t>& tris,
              bool ascii) {
  w.text(std::string("ply\nformat ") + (ascii ? "ascii" : "binary_little_endian") +
         " 1.0\ncomment quatview benchmark mesh\n");
  w.text("element vertex " + std::to_string(pts.size() / 3) + "\n");
  w.text("property float x\nproperty float y\nproperty float z\n");
  w.text("element face " + std::to_string(tris.size() / 3) + "\n");
  w.text("property list uchar int vertex_indices\nend_header\n");
  if (!ascii) {
    w.bytes(pts.data(), pts.size() * sizeof(float));
    for (std::size_t t = 0; t < tris.size(); t += 3) {
      w.raw(static_cast<unsigned char>(3));
      w.bytes(&tris[t], 3 * sizeof(std::uint32_t));
    }
    return;
  }
  writeVertexLines(w, pts, "");
  writeFaceLines(w, tris);
}

void writeStl(Writer& w, const std::vector<float>& pts, const std::vector<std::uint32_t>& tris) {
  char header[80] = {};
  std::snprintf(header, sizeof header, "quatview benchmark height field");
  w.bytes(header, sizeof header);
  w.raw(static_cast<std::uint32_t>(tris.size() / 3));
  for (std::size_t t = 0; t < tris.size() / 3; ++t) {
    const float* a = &pts[3 * tris[3 * t]];
    const float* b = &pts[3 * tris[3 * t + 1]];
    const float* c = &pts[3 * tris[3 * t + 2]];
    const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const float v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    float n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (float& x : n) {
      x = len > 0 ? x / len : 0.0f;
    }
    w.bytes(n, sizeof n);
    w.bytes(a, 3 * sizeof(float));
    w.bytes(b, 3 * sizeof(float));
    w.bytes(c, 3 * sizeof(float));
    w.raw(static_cast<std::uint16_t>(0));
  }
}

void writeVertexLines(Writer& w, const std::vector<float>& pts, const char* prefix) {
  for (std::size_t i = 0; i < pts.size(); i += 3) {
    w.text(prefix);
    w.number(pts[i]);
    w.ch(' ');
    w.number(pts[i + 1]);
    w.ch(' ');
    w.number(pts[i + 2]);
    w.ch('\n');
  }
}

void writeObj(Writer& w, const std::vector<float>& pts, const std::vector<std::uint32_t>& tris) {
  w.text("# quatview benchmark height field\n");
  writeVertexLines(w, pts, "v ");
  for (std::size_t i = 0; i < tris.size(); i += 3) {
    w.text("f ");
    w.number(tris[i] + 1);
    w.ch(' ');
    w.number(tris[i + 1] + 1);
    w.ch(' ');
    w.number(tris[i + 2] + 1);
    w.ch('\n');
  }
}

void writeOff(Writer& w, const std::vector<float>& pts, const std::vector<std::uint32_t>& tris) {
  w.text("OFF\n" + std::to_string(pts.size() / 3) + " " + std::to_string(tris.size() / 3) + " 0\n");
  writeVertexLines(w, pts, "");
  writeFaceLines(w, tris);
}

// "3 a b c" per triangle, 0-based: ASCII PLY's and OFF's face lines.
void writeFaceLines(Writer& w, const std::vector<std::uint32_t>& tris) {
  for (std::size_t i = 0; i < tris.size(); i += 3) {
    w.text("3 ");
    w.number(tris[i]);
    w.ch(' ');
    w.number(tris[i + 1]);
    w.ch(' ');
    w.number(tris[i + 2]);
    w.ch('\n');
  }
}

int usage() {
  std::fprintf(stderr, "usage: make_inputs [--out DIR] [--sizes 100k,1M,5M] [--force]\n");
  return 2;
}

} // namespace

int main(int argc, char** argv) {
  std::string out = qvbench::inputDir();
  std::string sizeList = "100k,1M,5M";
  bool force = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--sizes" && i + 1 < argc) {
      sizeList = argv[++i];
    } else if (a == "--force") {
      force = true;
    } else {
      return usage();
    }
  }
  if (!littleEndian()) {
    std::fprintf(stderr, "make_inputs: writes binary files in host order; needs little endian\n");
    return 1;
  }
  const auto sizes = qvbench::parseSizes(sizeList);
  if (sizes.empty()) {
    return usage();
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "make_inputs: cannot create %s: %s\n", out.c_str(), ec.message().c_str());
    return 1;
  }
  const char* const formats[] = {"ply", "stl", "obj", "off", "ascii.ply"};
  for (const GridSize& g : sizes) {
    for (const bool torus : {false, true}) {
      std::vector<float> pts;
      std::vector<std::uint32_t> tris;
      for (const char* ext : formats) {
        const std::string path =
            torus ? qvbench::torusPath(out, g, ext) : qvbench::inputPath(out, g, ext);
        if (!force && fs::exists(path)) {
          continue;
        }
        if (pts.empty()) {
          if (torus) {
            qvbench::torusArrays(g, pts, tris);
          } else {
            qvbench::gridArrays(g, pts, tris);
          }
        }
        const std::string tmp = path + ".partial";
        Writer w(tmp);
        if (!w.ok()) {
          std::fprintf(stderr, "make_inputs: cannot write %s\n", tmp.c_str());
          return 1;
        }
        const std::string e = ext;
        if (e == "ply" || e == "ascii.ply") {
          writePly(w, pts, tris, e == "ascii.ply");
        } else if (e == "stl") {
          writeStl(w, pts, tris);
        } else if (e == "obj") {
          writeObj(w, pts, tris);
        } else {
          writeOff(w, pts, tris);
        }
        if (!w.close()) {
          std::fprintf(stderr, "make_inputs: writing %s failed\n", tmp.c_str());
          return 1;
        }
        fs::rename(tmp, path, ec);
        if (ec) {
          std::fprintf(stderr, "make_inputs: cannot rename %s: %s\n", tmp.c_str(),
                       ec.message().c_str());
          return 1;
        }
        std::printf("make_inputs: wrote %s (%zu vertices, %zu triangles)\n", path.c_str(),
                    pts.size() / 3, tris.size() / 3);
      }
    }
  }
  return 0;
}
