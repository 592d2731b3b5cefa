// SPDX-License-Identifier: BSD-3-Clause
#include "Screenshot.h"

#include "fileio/AtomicFile.h"

#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <stdexcept>
#include <string>

namespace qv {

std::string renderPng(vtkRenderWindow* window) {
  window->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff(); // the frame just rendered: not a second one
  grab->Update();
  auto png = vtkSmartPointer<vtkPNGWriter>::New();
  png->SetInputConnection(grab->GetOutputPort());
  png->WriteToMemoryOn();
  png->Write();
  vtkUnsignedCharArray* bytes = png->GetResult();
  if (!bytes || bytes->GetNumberOfValues() == 0) {
    return {};
  }
  return std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                     static_cast<std::size_t>(bytes->GetNumberOfValues()));
}

void writeScreenshot(const std::string& png, const std::string& path) {
  if (png.empty()) {
    throw std::runtime_error(path + ": could not encode the screenshot as PNG");
  }
  writeFileAtomically(path, png);
}

void saveScreenshot(vtkRenderWindow* window, const std::string& path) {
  writeScreenshot(renderPng(window), path);
}

} // namespace qv
