// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Time series written the way simulations write them, by VTK's own writers:
// a unit sheet in z = 0 whose point array "temp" is the step's time
// everywhere (so a colour tells the step), with a finer grid at each step
// (the counts differ), and "TimeValue" field data when asked.
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace qvtest {

enum class StepWriter { XmlAppended, XmlAscii, XmlBinaryInline, Legacy, LegacyBinary };

// Step `k` of a series: the sheet at resolution k + 2, "temp" = value.
inline void writeStep(const std::string& path, int k, double value,
                      StepWriter writer = StepWriter::XmlAppended, bool timeValue = false) {
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-0.5, -0.5, 0.0);
  plane->SetPoint1(0.5, -0.5, 0.0);
  plane->SetPoint2(-0.5, 0.5, 0.0);
  plane->SetResolution(k + 2, k + 2);
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(plane->GetOutputPort());
  tri->Update();
  vtkNew<vtkPolyData> pd;
  pd->DeepCopy(tri->GetOutput());
  pd->GetPointData()->Initialize(); // no normals, no texture coordinates
  vtkNew<vtkDoubleArray> temp;
  temp->SetName("temp");
  temp->SetNumberOfValues(pd->GetNumberOfPoints());
  temp->Fill(value);
  pd->GetPointData()->AddArray(temp);
  if (timeValue) {
    vtkNew<vtkDoubleArray> t;
    t->SetName("TimeValue");
    t->InsertNextValue(value);
    pd->GetFieldData()->AddArray(t);
  }
  if (writer == StepWriter::Legacy || writer == StepWriter::LegacyBinary) {
    vtkNew<vtkPolyDataWriter> w;
    w->SetInputData(pd);
    w->SetFileName(path.c_str());
    if (writer == StepWriter::LegacyBinary) {
      w->SetFileTypeToBinary();
    }
    w->Write();
    return;
  }
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(pd);
  w->SetFileName(path.c_str());
  if (writer == StepWriter::XmlAscii) {
    w->SetDataModeToAscii();
  } else if (writer == StepWriter::XmlBinaryInline) {
    w->SetDataModeToBinary();
    w->SetCompressorTypeToNone();
  }
  w->Write();
}

// run_0000.vtp ... in `dir`, step k at time times[k].
inline std::vector<std::string> writeNumbered(const std::string& dir,
                                              const std::vector<double>& times,
                                              bool timeValue = false,
                                              const std::string& stem = "run_") {
  std::vector<std::string> files;
  for (std::size_t k = 0; k < times.size(); ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "%s%04zu.vtp", stem.c_str(), k);
    files.push_back(dir + "/" + name);
    writeStep(files.back(), static_cast<int>(k), times[k], StepWriter::XmlAppended, timeValue);
  }
  return files;
}

// A .pvd naming `files` (relative) at `times`, one part.
inline std::string pvdText(const std::vector<std::string>& names, const std::vector<double>& times,
                           const std::vector<std::string>& parts = {}) {
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
                  "  <Collection>\n";
  for (std::size_t i = 0; i < names.size(); ++i) {
    s += "    <DataSet timestep=\"" + std::to_string(times[i]) + "\" group=\"\" part=\"" +
         (parts.empty() ? std::string("0") : parts[i]) + "\" file=\"" + names[i] + "\"/>\n";
  }
  return s + "  </Collection>\n</VTKFile>\n";
}

inline std::string seriesText(const std::vector<std::string>& names,
                              const std::vector<double>& times) {
  std::string s = "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
  for (std::size_t i = 0; i < names.size(); ++i) {
    s += "    { \"name\" : \"" + names[i] + "\", \"time\" : " + std::to_string(times[i]) + " }" +
         (i + 1 < names.size() ? ",\n" : "\n");
  }
  return s + "  ]\n}\n";
}

inline void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

} // namespace qvtest
