// SPDX-License-Identifier: BSD-3-Clause
// Parallel VTK files (.pvtu, .pvts, .pvti, .pvtr, .pvtp) load as one object
// whose surface is the whole dataset's, as VTK's serial reader and
// vtkDataSetSurfaceFilter give it for the dataset before it was cut into
// pieces; a multiblock .vtm opens as one object per dataset, named by its
// block path. The hostile cases are in CollectionCases.cpp.
#include "HostileCases.h"
#include "MeshFiles.h"
#include "VtkReference.h"
#include "VtkTestDatasets.h"
#include "fields/FieldStats.h"
#include "meshio/MeshInfo.h"
#include "meshio/MeshInfoJson.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "scene/FileObjects.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkCubeSource.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkDoubleArray.h>
#include <vtkExtractCells.h>
#include <vtkExtractGrid.h>
#include <vtkExtractRectilinearGrid.h>
#include <vtkExtractVOI.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkSphereSource.h>
#include <vtkStructuredGrid.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataSetWriter.h>
#include <vtkXMLMultiBlockDataWriter.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

using qvtest::TempDir;

vtkSmartPointer<vtkImageData> image() {
  return qvtest::testImage(6, 5, 4);
}

vtkSmartPointer<vtkStructuredGrid> curvilinear() {
  return qvtest::testCurvilinear(6, 5, 4);
}

vtkSmartPointer<vtkRectilinearGrid> rectilinear() {
  return qvtest::testRectilinear({0, 1, 3, 3.5, 5, 8}, {0, 2, 2.5, 3, 6}, {0, 0.5, 1.5, 4});
}

// Tetrahedra of the image, its arrays recomputed on them.
vtkSmartPointer<vtkUnstructuredGrid> tetrahedra() {
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(image());
  tets->Update();
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  g->ShallowCopy(tets->GetOutput());
  g->GetPointData()->Initialize();
  g->GetCellData()->Initialize();
  qvtest::addTemperatureAndMat(g);
  return g;
}

void write(vtkDataObject* data, const std::string& path, int mode, bool compress) {
  vtkNew<vtkXMLDataSetWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->SetDataMode(mode);
  writer->SetEncodeAppendedData(0);
  if (!compress) {
    writer->SetCompressorTypeToNone();
  }
  ASSERT_EQ(writer->Write(), 1) << path;
}

std::string extentText(const int e[6]) {
  std::string s;
  for (int i = 0; i < 6; ++i) {
    s += (i ? " " : "") + std::to_string(e[i]);
  }
  return s;
}

// A parallel header as VTK's parallel writers write it, naming `pieces`.
std::string header(const std::string& type, const std::string& whole,
                   const std::vector<std::pair<std::string, std::string>>& pieces) {
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"P" + type +
                  "\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <P" + type +
                  " GhostLevel=\"0\"" + whole +
                  ">\n    <PPointData><PDataArray type=\"Float64\" Name=\"temperature\"/>"
                  "</PPointData>\n    <PCellData><PDataArray type=\"Int32\" Name=\"mat\"/>"
                  "</PCellData>\n";
  if (type == "UnstructuredGrid" || type == "StructuredGrid" || type == "PolyData") {
    s += "    <PPoints><PDataArray type=\"Float32\" NumberOfComponents=\"3\"/></PPoints>\n";
  }
  for (const auto& [extent, source] : pieces) {
    s += "    <Piece" + (extent.empty() ? "" : " Extent=\"" + extent + "\"") + " Source=\"" +
         source + "\"/>\n";
  }
  return s + "  </P" + type + ">\n</VTKFile>\n";
}

// The three sub-extents of a 6x5x4 lattice a parallel writer would make
// (sharing their boundary layer of points).
const std::array<std::array<int, 6>, 3> kExtents = {
    {{0, 2, 0, 4, 0, 3}, {2, 5, 0, 2, 0, 3}, {2, 5, 2, 4, 0, 3}}};

template <typename Extract>
vtkSmartPointer<vtkDataObject> cut(vtkDataObject* whole, const std::array<int, 6>& e) {
  vtkNew<Extract> extract;
  extract->SetInputData(whole);
  extract->SetVOI(e[0], e[1], e[2], e[3], e[4], e[5]);
  extract->Update();
  vtkSmartPointer<vtkDataObject> out = extract->GetOutputDataObject(0);
  return out;
}

// `samePoints`: VTK's surface of a lattice gives each side its own points;
// quatview's (of the merged grid) shares them along the edges.
void expectWhole(const qv::LoadedMesh& m, vtkDataObject* whole, const std::string& kind,
                 bool samePoints = true) {
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(whole);
  surface->Update();
  const qvtest::MeshSummary vtk = qvtest::summaryOf(surface->GetOutput());
  const qvtest::MeshSummary ours = qvtest::summarize(m);
  EXPECT_GT(vtk.polygons, 0u);
  EXPECT_EQ(ours.polygons, vtk.polygons);
  if (samePoints) {
    EXPECT_EQ(ours.points, vtk.points);
  }
  EXPECT_NEAR(ours.area, vtk.area, 1e-6 * vtk.area);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(ours.bounds[i], vtk.bounds[i], 1e-6);
  }
  EXPECT_NE(m.formatDetail.find(kind), std::string::npos) << m.formatDetail;
  const qv::FieldArray* t = qv::findField(m.fields, "temperature");
  const qv::FieldArray* mat = qv::findField(m.fields, "mat");
  ASSERT_NE(t, nullptr);
  ASSERT_NE(mat, nullptr);
  double range[2];
  surface->GetOutput()->GetPointData()->GetArray("temperature")->GetRange(range);
  EXPECT_NEAR(qv::fieldRange(*t).min, range[0], 1e-9);
  EXPECT_NEAR(qv::fieldRange(*t).max, range[1], 1e-9);
  EXPECT_EQ(mat->association, qv::FieldAssociation::Cell);
  EXPECT_EQ(qv::fieldRange(*mat).min, 1.0);
  EXPECT_EQ(qv::fieldRange(*mat).max, 3.0);
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

constexpr int kModes[] = {vtkXMLWriter::Ascii, vtkXMLWriter::Binary, vtkXMLWriter::Appended};

} // namespace

TEST(VtkParallel, StructuredPiecesMergeIntoTheWholeLatticesSurfaceInEveryEncoding) {
  struct Kind {
    vtkSmartPointer<vtkDataObject> whole;
    const char* type;
    const char* ext;
    const char* detail;
    vtkSmartPointer<vtkDataObject> (*cut)(vtkDataObject*, const std::array<int, 6>&);
    std::string whole_attributes;
  };
  const Kind kinds[] = {
      {image(), "ImageData", "vti", "parallel image data of 3 pieces", cut<vtkExtractVOI>,
       " WholeExtent=\"0 5 0 4 0 3\" Origin=\"1 2 3\" Spacing=\"0.5 1 2\""},
      {curvilinear(), "StructuredGrid", "vts", "parallel structured grid of 3 pieces",
       cut<vtkExtractGrid>, " WholeExtent=\"0 5 0 4 0 3\""},
      {rectilinear(), "RectilinearGrid", "vtr", "parallel rectilinear grid of 3 pieces",
       cut<vtkExtractRectilinearGrid>, " WholeExtent=\"0 5 0 4 0 3\""}};
  for (const Kind& k : kinds) {
    for (const int mode : kModes) {
      for (const bool compress : {false, true}) {
        SCOPED_TRACE(std::string(k.ext) + " mode " + std::to_string(mode) +
                     (compress ? " zlib" : ""));
        TempDir dir;
        std::vector<std::pair<std::string, std::string>> pieces;
        for (std::size_t p = 0; p < kExtents.size(); ++p) {
          const std::string name = "grid_" + std::to_string(p) + "." + k.ext;
          write(k.cut(k.whole, kExtents[p]), dir.file(name), mode, compress);
          pieces.emplace_back(extentText(kExtents[p].data()), name);
        }
        const std::string path =
            dir.write(std::string("grid.p") + k.ext, header(k.type, k.whole_attributes, pieces));
        const qv::LoadedMesh m = qv::loadMesh(path);
        EXPECT_EQ(m.format, std::string("p") + k.ext);
        expectWhole(m, k.whole, k.detail, false);
      }
    }
  }
}

TEST(VtkParallel, UnstructuredPiecesMergeAtTheirSharedPoints) {
  const vtkSmartPointer<vtkUnstructuredGrid> whole = tetrahedra();
  const vtkIdType cells = whole->GetNumberOfCells();
  for (const int mode : kModes) {
    for (const bool compress : {false, true}) {
      SCOPED_TRACE("mode " + std::to_string(mode) + (compress ? " zlib" : ""));
      TempDir dir;
      std::vector<std::pair<std::string, std::string>> pieces;
      for (vtkIdType p = 0; p < 3; ++p) { // a third of the cells each, their points copied
        vtkNew<vtkExtractCells> extract;
        extract->SetInputData(whole);
        extract->AddCellRange(p * cells / 3, (p + 1) * cells / 3 - 1);
        extract->Update();
        vtkUnstructuredGrid* piece = extract->GetOutput();
        piece->GetCellData()->RemoveArray("vtkOriginalCellIds");
        piece->GetPointData()->RemoveArray("vtkOriginalPointIds");
        const std::string name = "tets/part_" + std::to_string(p) + ".vtu";
        std::filesystem::create_directories(dir.path() / "tets");
        write(piece, dir.file(name), mode, compress);
        pieces.emplace_back("", name);
      }
      const qv::LoadedMesh m =
          qv::loadMesh(dir.write("tets.pvtu", header("UnstructuredGrid", "", pieces)));
      expectWhole(m, whole, "parallel unstructured grid of 3 pieces, its outer surface");
    }
  }
}

TEST(VtkParallel, PolyDataPiecesAreJoinedAsTheyAre) {
  TempDir dir;
  vtkNew<vtkSphereSource> ball;
  ball->Update();
  vtkNew<vtkCubeSource> box;
  box->SetCenter(3, 0, 0);
  box->Update();
  std::vector<std::pair<std::string, std::string>> pieces;
  double area = 0;
  std::size_t faces = 0;
  for (vtkPolyData* pd : {ball->GetOutput(), box->GetOutput()}) {
    vtkNew<vtkPolyData> piece;
    piece->ShallowCopy(pd);
    piece->GetPointData()->Initialize();
    qvtest::addTemperatureAndMat(piece);
    const std::string name = "part_" + std::to_string(pieces.size()) + ".vtp";
    write(piece, dir.file(name), vtkXMLWriter::Appended, true);
    pieces.emplace_back("", name);
    const qvtest::MeshSummary s = qvtest::summaryOf(piece);
    area += s.area;
    faces += s.polygons;
  }
  const qv::LoadedMesh m = qv::loadMesh(dir.write("parts.pvtp", header("PolyData", "", pieces)));
  const qvtest::MeshSummary ours = qvtest::summarize(m);
  EXPECT_EQ(ours.polygons, faces);
  EXPECT_NEAR(ours.area, area, 1e-6 * area);
  EXPECT_NE(m.formatDetail.find("parallel polydata of 2 pieces"), std::string::npos);
  ASSERT_NE(qv::findField(m.fields, "mat"), nullptr);
}

// A parallel writer given a dataset without a pipeline that splits it writes
// the whole into every piece (VTK 9.1's do): each cell is drawn once, and the
// user is told.
TEST(VtkParallel, PiecesThatRepeatTheWholeGridAreDrawnOnce) {
  TempDir dir;
  const vtkSmartPointer<vtkUnstructuredGrid> whole = tetrahedra();
  write(whole, dir.file("a.vtu"), vtkXMLWriter::Binary, true);
  write(whole, dir.file("b.vtu"), vtkXMLWriter::Binary, true);
  const qv::LoadedMesh m = qv::loadMesh(
      dir.write("twice.pvtu", header("UnstructuredGrid", "", {{"", "a.vtu"}, {"", "b.vtu"}})));
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(whole);
  surface->Update();
  EXPECT_EQ(qvtest::summarize(m).polygons, qvtest::summaryOf(surface->GetOutput()).polygons);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find(std::to_string(whole->GetNumberOfCells()) +
                               " cells are in more than one piece; each is drawn once"),
            std::string::npos)
      << m.warnings[0];
  EXPECT_EQ(qv::findField(m.fields, "vtkOriginalCellIds"), nullptr);
}

TEST(VtkParallel, AnArrayMissingFromOnePieceIsLeftOutWithAWarning) {
  TempDir dir;
  const vtkSmartPointer<vtkImageData> whole = image();
  write(cut<vtkExtractVOI>(whole, kExtents[0]), dir.file("p0.vti"), vtkXMLWriter::Ascii, false);
  vtkSmartPointer<vtkDataObject> second = cut<vtkExtractVOI>(whole, kExtents[1]);
  vtkDataSet::SafeDownCast(second)->GetCellData()->RemoveArray("mat");
  write(second, dir.file("p1.vti"), vtkXMLWriter::Ascii, false);
  const qv::LoadedMesh m = qv::loadMesh(
      dir.write("img.pvti", header("ImageData", "", {{"", "p0.vti"}, {"", "p1.vti"}})));
  EXPECT_EQ(qv::findField(m.fields, "mat"), nullptr);
  ASSERT_NE(qv::findField(m.fields, "temperature"), nullptr);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("cell array 'mat' is not in every piece"), std::string::npos)
      << m.warnings[0];
}

namespace {

// case.vtm: parts/{ball, box}, an empty block, grid (tetrahedra), image, and
// an unnamed block, as VTK's multiblock writer lays them out.
std::string writeMultiBlock(const TempDir& dir) {
  vtkNew<vtkSphereSource> ball;
  ball->Update();
  vtkNew<vtkCubeSource> box;
  box->Update();
  vtkNew<vtkMultiBlockDataSet> parts;
  parts->SetBlock(0, ball->GetOutput());
  parts->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "ball");
  parts->SetBlock(1, box->GetOutput());
  parts->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "box");
  parts->SetBlock(2, nullptr);
  vtkNew<vtkMultiBlockDataSet> root;
  root->SetBlock(0, parts);
  root->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "parts");
  root->SetBlock(1, tetrahedra());
  root->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "grid");
  root->SetBlock(2, image());
  root->GetMetaData(2u)->Set(vtkCompositeDataSet::NAME(), "image");
  root->SetBlock(3, curvilinear());
  vtkNew<vtkXMLMultiBlockDataWriter> writer;
  writer->SetInputData(root);
  const std::string path = dir.file("case.vtm");
  writer->SetFileName(path.c_str());
  EXPECT_EQ(writer->Write(), 1);
  return path;
}

} // namespace

TEST(VtkMultiBlock, EachDatasetIsAnObjectNamedByItsBlockPath) {
  TempDir dir;
  const std::string path = writeMultiBlock(dir);
  const std::vector<qv::MeshEntry> objects = qv::objectsInFile(path);
  std::vector<std::string> names;
  for (const qv::MeshEntry& o : objects) {
    names.push_back(o.name);
    EXPECT_TRUE(std::filesystem::path(o.path).is_absolute()) << o.path;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"case/parts/ball", "case/parts/box", "case/grid",
                                             "case/image", "case/block 3"}));
  const std::size_t faces[] = {96, 6, 0, 0, 0};
  for (std::size_t i = 0; i < objects.size(); ++i) {
    SCOPED_TRACE(objects[i].name);
    const qv::LoadedMesh m = qv::loadMesh(objects[i].path);
    if (faces[i] > 0) {
      EXPECT_EQ(m.mesh->n_faces(), faces[i]);
    }
  }
  expectWhole(qv::loadMesh(objects[2].path), tetrahedra(), "unstructured grid");
  expectWhole(qv::loadMesh(objects[3].path), image(), "image data", false);
}

TEST(VtkMultiBlock, OpeningKeepsTheBlocksThatLoadAndNamesTheOneThatDoesNot) {
  TempDir dir;
  const std::string path = writeMultiBlock(dir);
  const std::string box = qv::objectsInFile(path)[1].path;
  std::ofstream(box, std::ios::trunc) << "<VTKFile type=\"PolyData\"><PolyData/></VTKFile>\n";
  const qv::OpenedFiles opened = qv::openFiles({path, dir.file("absent.ply")});
  EXPECT_EQ(opened.meshes.size(), 4u);
  EXPECT_EQ(opened.names.size(), 4u);
  EXPECT_EQ(opened.names[1], "case/grid");
  EXPECT_EQ(opened.files, std::vector<std::string>{path});
  ASSERT_EQ(opened.errors.size(), 2u);
  EXPECT_EQ(opened.errors[0].rfind(box + ": ", 0), 0u) << opened.errors[0];
  EXPECT_EQ(opened.errors[1], dir.file("absent.ply") + ": no such file");
}

TEST(VtkMultiBlock, AMeshFileIsOneObjectNamedAfterIt) {
  TempDir dir;
  const std::string ply = dir.write("bunny.ply", "not read here");
  const std::vector<qv::MeshEntry> objects = qv::objectsInFile(ply);
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].name, "bunny");
  EXPECT_EQ(objects[0].path, ply);
}

TEST(VtkMultiBlock, LoadingTheVtmAsOneMeshSaysItOpensAsBlocks) {
  TempDir dir;
  const std::string path = writeMultiBlock(dir);
  EXPECT_NE(qvtest::loadError(path).find("each of its blocks opens as an object of its own"),
            std::string::npos);
}

// Raw appended data starts right after the '_': an array of 800 bytes has
// the size word 20 03 00 00, whose first byte is a blank. The prechecks once
// skipped it as one and refused VTK's own file.
TEST(VtkXmlPrecheck, RawAppendedSizeWordStartingWithABlankByte) {
  TempDir dir;
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> tris;
  for (int i = 0; i < 100; ++i) {
    pts->InsertNextPoint(i, i % 7, i % 3);
  }
  for (vtkIdType i = 0; i + 2 < 100; i += 3) {
    const vtkIdType t[3] = {i, i + 1, i + 2};
    tris->InsertNextCell(3, t);
  }
  pd->SetPoints(pts);
  pd->SetPolys(tris);
  vtkNew<vtkDoubleArray> values; // 100 doubles: 800 bytes, the first 0.1 (9a 99 .. 3f)
  values->SetName("v");
  for (int i = 0; i < 100; ++i) {
    values->InsertNextValue(i + 0.1);
  }
  pd->GetPointData()->AddArray(values);
  const std::string path = dir.file("blank.vtp");
  write(pd, path, vtkXMLWriter::Appended, false);
  const qv::LoadedMesh m = qv::loadMesh(path);
  EXPECT_EQ(m.mesh->n_faces(), 33u);
  ASSERT_NE(qv::findField(m.fields, "v"), nullptr);
  EXPECT_EQ(qv::fieldRange(*qv::findField(m.fields, "v")).max, 99.1);
}

// The size word's bound is exact: the bytes left after it are allowed (VTK
// then reads what is there), one more is refused before VTK allocates.
TEST(VtkXmlPrecheck, ASizeWordMayClaimWhatIsLeftAndNotAByteMore) {
  TempDir dir;
  const qv::LoadedMesh valid = qv::loadMesh(dir.write("valid.vtu", qvtest::appendedVoxels(144)));
  EXPECT_EQ(valid.mesh->n_faces(), 10u) << "two voxels side by side: 10 outer quads";
  const std::string all = qvtest::loadError(dir.write("all.vtu", qvtest::appendedVoxels(257)));
  EXPECT_EQ(all.find("claims"), std::string::npos) << all;
  const std::string more = qvtest::loadError(dir.write("more.vtu", qvtest::appendedVoxels(258)));
  EXPECT_NE(more.find("claims 258 bytes, more than the 257 left"), std::string::npos) << more;
}

// Issue 30: a file with 3-D cells keeps its grid beside its outer surface,
// and --info counts it; a surface file (and a 2-D lattice) has none.
TEST(VtkVolume, AGridWithThreeDimensionalCellsKeepsThemAndInfoCountsThem) {
  TempDir dir;
  const vtkSmartPointer<vtkUnstructuredGrid> whole = tetrahedra();
  write(whole, dir.file("tets.vtu"), vtkXMLWriter::Binary, true);
  const qv::LoadedMesh grid = qv::loadMesh(dir.file("tets.vtu"));
  ASSERT_NE(grid.volume, nullptr);
  EXPECT_EQ(grid.volume->GetNumberOfCells(), whole->GetNumberOfCells());
  ASSERT_NE(grid.volume->GetPointData()->GetArray("temperature"), nullptr);
  const qv::MeshInfo info = qv::computeMeshInfo(grid);
  EXPECT_EQ(info.volumeCells, static_cast<std::size_t>(whole->GetNumberOfCells()));
  EXPECT_EQ(info.volumePoints, static_cast<std::size_t>(whole->GetNumberOfPoints()));
  EXPECT_EQ(qv::meshInfoToJson(info)["volume_cells"], whole->GetNumberOfCells());

  write(image(), dir.file("image.vti"), vtkXMLWriter::Ascii, false);
  EXPECT_NE(qv::loadMesh(dir.file("image.vti")).volume, nullptr) << "a 3-D lattice is a volume";
  write(qvtest::testImage(4, 3, 1), dir.file("flat.vti"), vtkXMLWriter::Ascii, false);
  EXPECT_EQ(qv::loadMesh(dir.file("flat.vti")).volume, nullptr) << "a 2-D lattice is a surface";
  vtkNew<vtkSphereSource> ball;
  ball->Update();
  write(ball->GetOutput(), dir.file("ball.vtp"), vtkXMLWriter::Ascii, false);
  const qv::LoadedMesh surface = qv::loadMesh(dir.file("ball.vtp"));
  EXPECT_EQ(surface.volume, nullptr);
  EXPECT_FALSE(qv::meshInfoToJson(qv::computeMeshInfo(surface)).contains("volume_cells"));
}
