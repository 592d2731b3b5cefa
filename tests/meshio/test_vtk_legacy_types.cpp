// SPDX-License-Identifier: BSD-3-Clause
// Legacy .vtk data types (issue 29): the fixed-width vtktype* names that VTK
// 9.1+ and meshio 7 write in 5.1 files are read in every section, ASCII and
// binary; an array quatview does not take is skipped with a warning naming
// it, and the geometry and the other arrays load.
#include "MeshFiles.h"
#include "fields/FieldStats.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <gtest/gtest.h>

namespace {

using qvtest::TempDir;

struct TypeCase {
  const char* name;
  int bytes;
  bool isSigned, isFloat;
  double values[3]; // one per point of the triangle
};

const TypeCase kTypes[] = {
    {"vtktypeint8", 1, true, false, {-3, 0, 5}},
    {"vtktypeuint8", 1, false, false, {0, 7, 250}},
    {"vtktypeint16", 2, true, false, {-300, 1, 30000}},
    {"vtktypeuint16", 2, false, false, {0, 2, 65000}},
    {"vtktypeint32", 4, true, false, {-70000, 3, 2000000000}},
    {"vtktypeuint32", 4, false, false, {0, 4, 4000000000.0}},
    {"vtktypeint64", 8, true, false, {-5000000000.0, 5, 6}},
    {"vtktypeuint64", 8, false, false, {0, 6, 9000000000.0}},
    {"vtktypefloat32", 4, true, true, {-1.5, 0.25, 3.75}},
    {"vtktypefloat64", 8, true, true, {-2.125, 0.5, 1e300}},
};

// A value as the legacy binary format stores it: big-endian.
std::string bigEndian(const TypeCase& t, double v) {
  qvtest::Bytes b(true);
  if (t.isFloat) {
    t.bytes == 4 ? b.f32(static_cast<float>(v)) : b.f64(v);
  } else {
    b.raw(t.isSigned ? static_cast<std::uint64_t>(static_cast<std::int64_t>(v))
                     : static_cast<std::uint64_t>(v),
          t.bytes);
  }
  return b.str();
}

std::string ascii(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A 5.1 polydata triangle whose offsets and point ids are `cellType`, with
// one point array per type (SCALARS and FIELD alternately) and a cell FIELD
// array of vtktypeint32, as meshio 7 writes them.
std::string triangleWithEveryType(bool binary, const TypeCase& cellType) {
  const auto values = [&](const TypeCase& t, std::initializer_list<double> vs) {
    std::string s;
    for (double v : vs) {
      s += binary ? bigEndian(t, v) : ascii(v) + " ";
    }
    return s + "\n";
  };
  const TypeCase f64 = kTypes[9];
  std::string s = "# vtk DataFile Version 5.1\nwritten by hand\n";
  s += binary ? "BINARY\n" : "ASCII\n";
  s += "DATASET POLYDATA\nPOINTS 3 vtktypefloat64\n" + values(f64, {0, 0, 0, 1, 0, 0, 0, 1, 0});
  s += "POLYGONS 2 3\nOFFSETS " + std::string(cellType.name) + "\n" + values(cellType, {0, 3});
  s += "CONNECTIVITY " + std::string(cellType.name) + "\n" + values(cellType, {0, 1, 2});
  s += "POINT_DATA 3\n";
  for (std::size_t i = 0; i < std::size(kTypes); ++i) {
    const TypeCase& t = kTypes[i];
    const std::string name = std::string("p_") + t.name;
    if (i % 2 == 0) {
      s += "SCALARS " + name + " " + t.name + " 1\nLOOKUP_TABLE default\n";
    } else {
      s += "FIELD FieldData 1\n" + name + " 1 3 " + t.name + "\n";
    }
    s += values(t, {t.values[0], t.values[1], t.values[2]});
  }
  s += "CELL_DATA 1\nFIELD FieldData 1\nmaterial 1 1 vtktypeint32\n" + values(kTypes[4], {7});
  return s;
}

const qv::FieldArray* field(const qv::LoadedMesh& m, const std::string& name) {
  return qv::findField(m.fields, name);
}

// "1 2 ... n\n"
std::string counting(int n) {
  std::string s;
  for (int i = 1; i <= n; ++i) {
    s += std::to_string(i) + (i < n ? " " : "\n");
  }
  return s;
}

std::string warnings(const qv::LoadedMesh& m) {
  std::string all;
  for (const std::string& w : m.warnings) {
    all += w + "\n";
  }
  return all;
}

} // namespace

TEST(VtkLegacyTypes, EveryFixedWidthTypeNameIsReadAsciiAndBinary) {
  for (const bool binary : {false, true}) {
    for (const TypeCase& cellType : kTypes) {
      if (cellType.isFloat) {
        continue; // offsets and ids are integers (a float type is refused below)
      }
      SCOPED_TRACE(std::string(binary ? "binary" : "ASCII") + ", cells as " + cellType.name);
      TempDir dir;
      const qv::LoadedMesh m =
          qv::loadMesh(dir.write("types.vtk", triangleWithEveryType(binary, cellType)));
      EXPECT_EQ(m.mesh->n_faces(), 1u);
      EXPECT_EQ(warnings(m), "");
      for (const TypeCase& t : kTypes) {
        const qv::FieldArray* f = field(m, std::string("p_") + t.name);
        ASSERT_NE(f, nullptr) << t.name;
        ASSERT_EQ(f->values.size(), 3u) << t.name;
        for (int i = 0; i < 3; ++i) {
          const double want =
              t.isFloat && t.bytes == 4 ? static_cast<float>(t.values[i]) : t.values[i];
          EXPECT_EQ(f->values[static_cast<std::size_t>(i)], want) << t.name << "[" << i << "]";
        }
      }
      const qv::FieldArray* material = field(m, "material");
      ASSERT_NE(material, nullptr);
      EXPECT_EQ(material->association, qv::FieldAssociation::Cell);
      EXPECT_EQ(material->values, std::vector<double>{7});
    }
  }
}

TEST(VtkLegacyTypes, FloatOffsetsAreRefusedNamingTheSection) {
  TempDir dir;
  const std::string path = dir.write("float-ids.vtk", triangleWithEveryType(false, kTypes[8]));
  try {
    qv::loadMesh(path);
    FAIL() << "loaded";
  } catch (const qv::MeshLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("POLYGONS OFFSETS has data type 'float'"),
              std::string::npos)
        << e.what();
  }
}

// ParaView drops an array it cannot read and keeps the rest; so does quatview,
// saying which and why.
TEST(VtkLegacyTypes, AnArrayThatCannotBeReadIsSkippedAndTheRestLoads) {
  const std::string head = "# vtk DataFile Version 5.1\nx\nASCII\nDATASET POLYDATA\n"
                           "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n";
  struct Case {
    const char* file;
    std::string bytes;
    const char* skipped; // the array the warning names
    const char* why;
  };
  const Case cases[] = {
      {"bit.vtk",
       head + "POINT_DATA 3\nSCALARS flags bit 1\nLOOKUP_TABLE default\n1 0 1\n"
              "SCALARS t float 1\nLOOKUP_TABLE default\n1 2 3\n",
       "flags", "its data type 'bit' is not one quatview reads"},
      {"components.vtk",
       head + "POINT_DATA 3\nSCALARS wide float 17\nLOOKUP_TABLE default\n" + counting(51) +
           "SCALARS t float 1\nLOOKUP_TABLE default\n1 2 3\n",
       "wide", "17 components (1 to 16 are read)"},
      {"field-tuples.vtk",
       head + "POINT_DATA 3\nFIELD f 2\nshort 1 2 double\n5 6\nt 1 3 double\n1 2 3\n", "short",
       "2 tuples of 1 for 3 points"},
      {"string.vtk",
       head + "CELL_DATA 1\nFIELD f 1\nlabel 1 1 string\nwall\nPOINT_DATA 3\n"
              "SCALARS t vtktypefloat32 1\nLOOKUP_TABLE default\n1 2 3\n",
       "label", "its data type 'string' is not one quatview reads"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    TempDir dir;
    qv::LoadedMesh m;
    ASSERT_NO_THROW(m = qv::loadMesh(dir.write(c.file, c.bytes)));
    EXPECT_EQ(m.mesh->n_faces(), 1u);
    EXPECT_EQ(field(m, c.skipped), nullptr);
    const qv::FieldArray* t = field(m, "t");
    ASSERT_NE(t, nullptr) << "the array after the skipped one";
    EXPECT_EQ(t->values, (std::vector<double>{1, 2, 3}));
    const std::string w = warnings(m);
    EXPECT_NE(w.find(std::string("'") + c.skipped + "' is not read (" + c.why + ")"),
              std::string::npos)
        << w;
  }
}

// In a binary file an array of unknown size cannot be stepped over: what
// came before it stays, and the warning says nothing after it was read.
TEST(VtkLegacyTypes, ABinaryArrayOfUnknownSizeKeepsWhatCameBefore) {
  TempDir dir;
  const TypeCase f32 = kTypes[8];
  std::string s = "# vtk DataFile Version 5.1\nx\nBINARY\nDATASET POLYDATA\nPOINTS 3 float\n";
  for (double v : {0, 0, 0, 1, 0, 0, 0, 1, 0}) {
    s += bigEndian(f32, v);
  }
  s += "\nPOLYGONS 2 3\nOFFSETS vtktypeint32\n" + bigEndian(kTypes[4], 0) +
       bigEndian(kTypes[4], 3) + "\nCONNECTIVITY vtktypeint32\n" + bigEndian(kTypes[4], 0) +
       bigEndian(kTypes[4], 1) + bigEndian(kTypes[4], 2) + "\nPOINT_DATA 3\nSCALARS t float 1\n" +
       "LOOKUP_TABLE default\n" + bigEndian(f32, 1) + bigEndian(f32, 2) + bigEndian(f32, 3) +
       "\nSCALARS flags bit 1\nLOOKUP_TABLE default\n\x05\nSCALARS after float 1\n";
  const qv::LoadedMesh m = qv::loadMesh(dir.write("bit.vtk", s));
  EXPECT_EQ(m.mesh->n_faces(), 1u);
  ASSERT_NE(field(m, "t"), nullptr);
  EXPECT_EQ(field(m, "after"), nullptr);
  EXPECT_NE(warnings(m).find("'flags' is not read (its data type 'bit' is not one quatview "
                             "reads), nor is anything after it"),
            std::string::npos)
      << warnings(m);
}

// A file meshio writes (Debian's python3-meshio), when it is installed.
TEST(VtkLegacyTypes, MeshioFilesLoadWithEveryArray) {
  if (std::system("/usr/bin/python3 -c 'import meshio' 2>/dev/null") != 0) {
    GTEST_SKIP() << "python3-meshio is not installed (apt-get install python3-meshio)";
  }
  TempDir dir;
  const std::string script = dir.write("write.py", R"(import sys, numpy as np, meshio
pts = np.array([[0,0,0],[1,0,0],[0,1,0],[0,0,1],[1,1,1]], dtype=float)
m = meshio.Mesh(pts, [("tetra", np.array([[0,1,2,3],[1,2,3,4]]))],
                point_data={"temperature": np.array([1.,2,3,4,5])},
                cell_data={"material": [np.array([7, 9], dtype=np.int32)]})
m.write(sys.argv[1] + "/ascii.vtk", binary=False)
m.write(sys.argv[1] + "/binary.vtk", binary=True)
)");
  ASSERT_EQ(std::system(("/usr/bin/python3 " + script + " " + dir.path().string()).c_str()), 0);
  for (const char* name : {"ascii.vtk", "binary.vtk"}) {
    SCOPED_TRACE(name);
    const qv::LoadedMesh m = qv::loadMesh(dir.file(name));
    EXPECT_EQ(m.mesh->n_faces(), 6u) << "the outer surface of two tetrahedra";
    const qv::FieldArray* material = field(m, "material");
    ASSERT_NE(material, nullptr) << warnings(m);
    EXPECT_EQ(qv::fieldRange(*material).min, 7.0);
    EXPECT_EQ(qv::fieldRange(*material).max, 9.0);
    ASSERT_NE(field(m, "temperature"), nullptr);
  }
}
