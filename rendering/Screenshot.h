// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <string>

class vtkRenderWindow;

namespace qv {

// Renders the window and saves it as PNG, atomically. Throws
// std::runtime_error naming the file on failure.
void saveScreenshot(vtkRenderWindow* window, const std::string& path);
// The two halves: the window rendered and encoded as PNG bytes (empty when
// encoding failed), and those bytes written atomically.
std::string renderPng(vtkRenderWindow* window);
void writeScreenshot(const std::string& png, const std::string& path);

} // namespace qv
