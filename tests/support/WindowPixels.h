// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The pixels a render window last drew, RGB, bottom row first (as VTK
// reads them back), for tests that compare frames or count colours.
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <vector>

namespace qvtest {

inline std::vector<unsigned char> windowPixels(vtkRenderWindow* w) {
  vtkNew<vtkWindowToImageFilter> f;
  f->SetInput(w);
  f->SetInputBufferTypeToRGB();
  f->ReadFrontBufferOff();
  f->Update();
  auto* a = vtkUnsignedCharArray::SafeDownCast(f->GetOutput()->GetPointData()->GetScalars());
  return std::vector<unsigned char>(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues());
}

} // namespace qvtest
