// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Compares a rendered PNG with a baseline in tests/baselines using VTK's
// vtkImageDifference (thresholded, tolerant of a pixel's shift). A failing
// run keeps its image under build/tests/failed/ and prints the path;
// QUATVIEW_UPDATE_BASELINES=1 writes the baseline instead.
#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

namespace qvtest {

// `keepAs` names the kept image (default: the baseline's name), so a check
// that is meant to fail does not overwrite a real failure's image.
inline ::testing::AssertionResult matchesBaseline(const std::string& rendered,
                                                  const std::string& name, double threshold = 15.0,
                                                  const std::string& keepAs = "") {
  namespace fs = std::filesystem;
  const fs::path baseline = fs::path(QUATVIEW_SOURCE_DIR) / "tests" / "baselines" / (name + ".png");
  if (std::getenv("QUATVIEW_UPDATE_BASELINES")) {
    fs::create_directories(baseline.parent_path());
    fs::copy_file(rendered, baseline, fs::copy_options::overwrite_existing);
    return ::testing::AssertionSuccess() << "baseline written: " << baseline;
  }
  const fs::path failedDir = fs::path(QUATVIEW_BINARY_DIR) / "tests" / "failed";
  auto keep = [&]() {
    fs::create_directories(failedDir);
    const fs::path kept = failedDir / ((keepAs.empty() ? name : keepAs) + ".png");
    fs::copy_file(rendered, kept, fs::copy_options::overwrite_existing);
    return kept.string();
  };
  if (!fs::exists(baseline)) {
    return ::testing::AssertionFailure() << "no baseline " << baseline << "; the render is at "
                                         << keep() << " (QUATVIEW_UPDATE_BASELINES=1 creates it)";
  }
  vtkNew<vtkPNGReader> a, b;
  a->SetFileName(rendered.c_str());
  b->SetFileName(baseline.string().c_str());
  a->Update();
  b->Update();
  int da[3], db[3];
  a->GetOutput()->GetDimensions(da);
  b->GetOutput()->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1]) {
    return ::testing::AssertionFailure()
           << "size " << da[0] << "x" << da[1] << " differs from baseline " << db[0] << "x" << db[1]
           << "; render kept at " << keep();
  }
  vtkNew<vtkImageDifference> diff;
  diff->SetInputConnection(a->GetOutputPort());
  diff->SetImageConnection(b->GetOutputPort());
  diff->Update();
  const double error = diff->GetThresholdedError();
  if (error > threshold) {
    return ::testing::AssertionFailure()
           << "image differs from " << baseline << " by " << error << " (threshold " << threshold
           << "); render kept at " << keep();
  }
  return ::testing::AssertionSuccess() << "error " << error;
}

} // namespace qvtest
