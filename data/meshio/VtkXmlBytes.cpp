// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/VtkXmlBytes.h"

#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLRectilinearGridWriter.h>
#include <vtkXMLStructuredGridWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace qv {

const char* vtkXmlExtension(vtkDataObject* data) {
  return vtkPolyData::SafeDownCast(data)          ? ".vtp"
         : vtkImageData::SafeDownCast(data)       ? ".vti"
         : vtkStructuredGrid::SafeDownCast(data)  ? ".vts"
         : vtkRectilinearGrid::SafeDownCast(data) ? ".vtr"
                                                  : ".vtu";
}

std::string vtkXmlBytes(vtkDataObject* data) {
  // The type's own writer: vtkXMLDataSetWriter hands the work to one and
  // does not pass WriteToOutputString on (it wrote an empty string).
  vtkSmartPointer<vtkXMLWriter> writer;
  const std::string ext = vtkXmlExtension(data);
  if (ext == ".vtp") {
    writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  } else if (ext == ".vti") {
    writer = vtkSmartPointer<vtkXMLImageDataWriter>::New();
  } else if (ext == ".vts") {
    writer = vtkSmartPointer<vtkXMLStructuredGridWriter>::New();
  } else if (ext == ".vtr") {
    writer = vtkSmartPointer<vtkXMLRectilinearGridWriter>::New();
  } else {
    writer = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
  }
  writer->SetInputDataObject(data);
  writer->WriteToOutputStringOn();
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() == 0) {
    return {};
  }
  return writer->GetOutputString();
}

} // namespace qv
