#pragma once
#include <string>

class vtkRenderWindow;

namespace qv {

// Renders the window and saves it as PNG, atomically. Throws
// std::runtime_error naming the file on failure.
void saveScreenshot(vtkRenderWindow* window, const std::string& path);

} // namespace qv
