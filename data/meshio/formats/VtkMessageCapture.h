// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Held around a VTK read on one thread: what VTK would print there (errors,
// warnings) is kept instead, so a hostile file makes one clear message, not
// pages of stderr, and the first error becomes that message. Other threads
// (the window rendering while a file loads) print as before.
#include <vtkObject.h>
#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

#include <string>
#include <utility>
#include <vector>

class vtkCallbackCommand;

namespace qv {

class VtkMessageCapture {
public:
  VtkMessageCapture();
  ~VtkMessageCapture();
  VtkMessageCapture(const VtkMessageCapture&) = delete;
  VtkMessageCapture& operator=(const VtkMessageCapture&) = delete;

  bool failed() const { return !error_.empty(); }
  // The first error, without VTK's "ERROR: In file, line N / vtkClass (0x..):" prefix.
  const std::string& error() const { return error_; }
  void take(const char* text, bool isError);
  // Also takes the error events `object` fires: readers that run another
  // reader inside (vtkGenericDataObjectReader) pass its errors on as events
  // on themselves, which nothing prints.
  void watch(vtkObject* object);

private:
  VtkMessageCapture* previous_;
  std::vector<vtkSmartPointer<vtkCallbackCommand>> callbacks_;
  std::vector<std::pair<vtkWeakPointer<vtkObject>, unsigned long>> watched_;
  std::string error_;
};

} // namespace qv
