// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A PNG read back through VTK's reader, for the end-to-end image checks.
// Header-only; link VTK::IOImage.
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace qvtest {

struct Png {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb; // row 0 at the bottom, as VTK reads it
  const unsigned char* at(int x, int y) const { return &rgb[3 * (std::size_t(y) * w + x)]; }
};

inline Png readPng(const std::string& path) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  Png p;
  int dims[3];
  img->GetDimensions(dims);
  p.w = dims[0];
  p.h = dims[1];
  const int comps = img->GetNumberOfScalarComponents();
  const auto* data = static_cast<const unsigned char*>(img->GetScalarPointer());
  for (int i = 0; i < p.w * p.h; ++i) {
    for (int c = 0; c < 3; ++c) {
      p.rgb.push_back(data[i * comps + c]);
    }
  }
  return p;
}

// A pixel that is not the background gradient: it differs from the first
// column of its row (the background there) by more than a rounding step.
inline bool isMesh(const Png& p, int x, int y) {
  const unsigned char* a = p.at(x, y);
  const unsigned char* b = p.at(0, y);
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 6;
}

} // namespace qvtest
