// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/PlyWriter.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <limits>

namespace qv {
namespace {

constexpr std::array<const char*, 12> kTaken = {
    "x",           "y", "z", "nx", "ny", "nz", "red", "green", "blue", "alpha", "vertex_indices",
    "vertex_index"};

template <typename T> void put(std::ostream& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T)); // x86 and ARM Linux are little-endian, as the header says
  out.write(b, sizeof(T));
}

struct Written {
  const FieldArray* field;
  std::string name;
};

std::vector<Written> writtenFields(const FieldList& fields, FieldAssociation where,
                                   std::size_t tuples) {
  std::vector<Written> out;
  for (const FieldArray& f : fields) {
    const std::string name = plyPropertyName(f);
    if (f.association == where && f.tuples() == tuples && !name.empty()) {
      out.push_back({&f, name});
    }
  }
  return out;
}

} // namespace

std::string plyPropertyName(const FieldArray& field) {
  if (field.components != 1 || field.name.empty()) {
    return {};
  }
  std::string name;
  for (const char c : field.name) {
    name += (c > ' ' && c < 0x7f) ? c : '_';
  }
  for (const char* taken : kTaken) {
    if (name == taken) {
      return {};
    }
  }
  return name;
}

bool writePly(const PolyMesh& mesh, std::ostream& out, const PlyWriteOptions& options,
              const FieldList& fields) {
  const bool normals = options.normals && mesh.has_vertex_normals();
  const bool colors = options.colors && mesh.has_vertex_colors();
  const auto pointFields = writtenFields(fields, FieldAssociation::Point, mesh.n_vertices());
  const auto faceFields = writtenFields(fields, FieldAssociation::Cell, mesh.n_faces());
  std::size_t widest = 0;
  for (const auto fh : mesh.faces()) {
    widest = std::max<std::size_t>(widest, mesh.valence(fh));
  }
  const bool wideCounts = widest > std::numeric_limits<std::uint8_t>::max();

  out << "ply\nformat " << (options.binary ? "binary_little_endian" : "ascii") << " 1.0\n"
      << "comment written by quatview\nelement vertex " << mesh.n_vertices() << "\n"
      << "property float x\nproperty float y\nproperty float z\n";
  if (normals) {
    out << "property float nx\nproperty float ny\nproperty float nz\n";
  }
  if (colors) {
    out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  }
  for (const Written& w : pointFields) {
    out << "property double " << w.name << "\n";
  }
  out << "element face " << mesh.n_faces() << "\n"
      << "property list " << (wideCounts ? "int" : "uchar") << " int vertex_indices\n";
  for (const Written& w : faceFields) {
    out << "property double " << w.name << "\n";
  }
  out << "end_header\n";
  if (!options.binary) {
    out << std::setprecision(std::numeric_limits<float>::max_digits10);
  }

  for (const auto vh : mesh.vertices()) {
    const auto i = static_cast<std::size_t>(vh.idx());
    const auto& p = mesh.point(vh);
    std::array<float, 6> v{p[0], p[1], p[2], 0, 0, 0};
    if (normals) {
      const auto& n = mesh.normal(vh);
      v[3] = n[0], v[4] = n[1], v[5] = n[2];
    }
    const std::size_t floats = normals ? 6 : 3;
    if (options.binary) {
      for (std::size_t k = 0; k < floats; ++k) {
        put(out, v[k]);
      }
      if (colors) {
        const auto& c = mesh.color(vh);
        put(out, c[0]), put(out, c[1]), put(out, c[2]);
      }
      for (const Written& w : pointFields) {
        put(out, w.field->values[i]);
      }
      continue;
    }
    for (std::size_t k = 0; k < floats; ++k) {
      out << (k ? " " : "") << v[k];
    }
    if (colors) {
      const auto& c = mesh.color(vh);
      out << ' ' << int(c[0]) << ' ' << int(c[1]) << ' ' << int(c[2]);
    }
    for (const Written& w : pointFields) {
      out << ' ' << std::setprecision(std::numeric_limits<double>::max_digits10)
          << w.field->values[i] << std::setprecision(std::numeric_limits<float>::max_digits10);
    }
    out << '\n';
  }
  for (const auto fh : mesh.faces()) {
    const auto i = static_cast<std::size_t>(fh.idx());
    const auto n = mesh.valence(fh);
    if (options.binary) {
      wideCounts ? put(out, static_cast<std::int32_t>(n)) : put(out, static_cast<std::uint8_t>(n));
      for (const auto vh : mesh.fv_range(fh)) {
        put(out, static_cast<std::int32_t>(vh.idx()));
      }
      for (const Written& w : faceFields) {
        put(out, w.field->values[i]);
      }
      continue;
    }
    out << n;
    for (const auto vh : mesh.fv_range(fh)) {
      out << ' ' << vh.idx();
    }
    for (const Written& w : faceFields) {
      out << ' ' << std::setprecision(std::numeric_limits<double>::max_digits10)
          << w.field->values[i];
    }
    out << '\n';
  }
  return static_cast<bool>(out);
}

} // namespace qv
