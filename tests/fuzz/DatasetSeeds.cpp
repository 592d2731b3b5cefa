// SPDX-License-Identifier: BSD-3-Clause
#include "DatasetSeeds.h"

#include "CorpusSeeds.h"
#include "MeshFiles.h"
#include "VtkTestDatasets.h"

#include <vtkDataSetWriter.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataSetWriter.h>

#include <fstream>
#include <sstream>

namespace qvfuzz {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Small lattices (3 x 3 x 2 points), so the seeds stay a few KB.
std::vector<std::pair<std::string, vtkSmartPointer<vtkDataSet>>> lattices() {
  return {{"vti", qvtest::testImage(3, 3, 2)},
          {"vts", qvtest::testCurvilinear(3, 3, 2)},
          {"vtr", qvtest::testRectilinear({0, 1, 3}, {0, 0.5, 1.5}, {0, 2})}};
}

const char* kParallel[][3] = {{"pvtu", "PUnstructuredGrid", "piece_0.vtu"},
                              {"pvtp", "PPolyData", "piece_0.vtp"},
                              {"pvti", "PImageData", "piece_0.vti"}};

} // namespace

std::vector<std::pair<std::string, std::string>> datasetSeedFiles() {
  std::vector<std::pair<std::string, std::string>> out;
  qvtest::TempDir dir;
  for (const auto& [ext, data] : lattices()) {
    for (const bool binary : {false, true}) {
      const std::string path = dir.file("legacy.vtk");
      vtkNew<vtkDataSetWriter> w;
      w->SetInputData(data);
      w->SetFileName(path.c_str());
      binary ? w->SetFileTypeToBinary() : w->SetFileTypeToASCII();
      if (w->Write() == 1) {
        out.emplace_back(std::string("legacy-") + ext + (binary ? "-binary" : "-ascii") + ".vtk",
                         readFile(path));
      }
    }
    for (const int mode : {vtkXMLWriter::Ascii, vtkXMLWriter::Binary, vtkXMLWriter::Appended}) {
      for (const bool compress : {false, true}) {
        const std::string path = dir.file("lattice." + ext);
        vtkNew<vtkXMLDataSetWriter> w;
        w->SetInputData(data);
        w->SetFileName(path.c_str());
        w->SetDataMode(mode);
        w->SetEncodeAppendedData(0); // raw: the shape the 79 TB request came from
        if (!compress) {
          w->SetCompressorTypeToNone();
        }
        if (w->Write() == 1) {
          out.emplace_back("xml-" + std::to_string(mode) + (compress ? "-zlib." : ".") + ext,
                           readFile(path));
        }
      }
    }
  }
  for (const auto& p : kParallel) {
    out.emplace_back(std::string("parallel.") + p[0],
                     std::string("<?xml version=\"1.0\"?>\n<VTKFile type=\"") + p[1] +
                         "\" version=\"0.1\"><" + p[1] + " GhostLevel=\"0\"><Piece Source=\"" +
                         p[2] + "\"/></" + p[1] + "></VTKFile>\n");
  }
  out.emplace_back("two-pieces.pvtu",
                   "<VTKFile type=\"PUnstructuredGrid\"><PUnstructuredGrid>"
                   "<Piece Source=\"piece_0.vtu\"/><Piece Source=\"piece_1.vtu\"/>"
                   "</PUnstructuredGrid></VTKFile>\n");
  out.emplace_back("blocks.vtm",
                   "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\"><vtkMultiBlockDataSet>"
                   "<Block index=\"0\" name=\"parts\"><DataSet index=\"0\" name=\"grid\" "
                   "file=\"piece_0.vtu\"/><DataSet index=\"1\" name=\"skin\" file=\"piece_0.vtp\"/>"
                   "</Block><DataSet index=\"1\" name=\"image\" file=\"piece_0.vti\"/>"
                   "<Piece index=\"2\"><DataSet index=\"0\" file=\"piece_1.vtu\"/></Piece>"
                   "</vtkMultiBlockDataSet></VTKFile>\n");
  return out;
}

std::vector<Seed> seriesSeeds(const std::string& extension) {
  std::vector<Seed> out;
  if (extension == "pvd") {
    const std::string head =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">"
        "<Collection>";
    const std::string tail = "</Collection></VTKFile>\n";
    out.push_back(
        Seed{"steps.pvd", head +
                              "<DataSet timestep=\"0\" part=\"0\" file=\"piece_0.vtp\"/>"
                              "<DataSet timestep=\"0.5\" part=\"0\" file=\"piece_0.vtu\"/>" +
                              tail});
    out.push_back(
        Seed{"parts.pvd", head +
                              "<DataSet timestep=\"1\" part=\"0\" file=\"piece_0.vtu\"/>"
                              "<DataSet timestep=\"1\" part=\"1\" file=\"piece_0.vti\"/>"
                              "<DataSet timestep=\"0\" part=\"0\" file=\"piece_1.vtu\"/>" +
                              tail});
    out.push_back(Seed{"missing-step.pvd", head +
                                               "<DataSet timestep=\"0\" file=\"gone.vtp\"/>"
                                               "<DataSet timestep=\"2\" file=\"piece_0.vtp\"/>"
                                               "<DataSet timestep=\"2\" file=\"piece_1.vtu\"/>" +
                                               tail});
  } else {
    out.push_back(Seed{"steps.series", "{\"file-series-version\": \"1.0\", \"files\": ["
                                       "{\"name\": \"piece_0.vtp\", \"time\": 0},"
                                       "{\"name\": \"piece_0.vtu\", \"time\": 1.5}]}\n"});
    out.push_back(Seed{"unsorted.series", "{\"file-series-version\": \"1.0\", \"files\": ["
                                          "{\"name\": \"piece_1.vtu\", \"time\": 3},"
                                          "{\"name\": \"piece_0.vti\", \"time\": -1},"
                                          "{\"name\": \"piece_1.vtu\", \"time\": 3}]}\n"});
    out.push_back(Seed{"outside.series", "{\"file-series-version\": \"1.0\", \"files\": ["
                                         "{\"name\": \"../x.vtp\", \"time\": 0},"
                                         "{\"name\": \"piece_0.vtp\", \"time\": 1e300}]}\n"});
  }
  return out;
}

} // namespace qvfuzz
