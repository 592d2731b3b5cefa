// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/VtkMessageCapture.h"

#include "meshio/formats/TextScan.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <mutex>

namespace qv {
namespace {

thread_local VtkMessageCapture* tCapture = nullptr;

// VTK logs an error to stderr (through loguru) before the output window sees
// it; that stream is muted while any thread captures. Other threads' errors
// in those milliseconds still reach the output window, just not stderr's log.
std::mutex gMuteMutex;
int gMuted = 0;
vtkLogger::Verbosity gSavedVerbosity = vtkLogger::VERBOSITY_INFO;

void mute() {
  std::lock_guard<std::mutex> lock(gMuteMutex);
  if (gMuted++ == 0) {
    gSavedVerbosity = vtkLogger::GetCurrentVerbosityCutoff();
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
}

void unmute() {
  std::lock_guard<std::mutex> lock(gMuteMutex);
  if (--gMuted == 0) {
    vtkLogger::SetStderrVerbosity(gSavedVerbosity);
  }
}

// Installed once as VTK's output window: hands a capturing thread's
// messages to its capture, everything else to vtkOutputWindow as usual.
class CapturingOutputWindow : public vtkOutputWindow {
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow)
  void PrintSelf(ostream& os, vtkIndent indent) override { Superclass::PrintSelf(os, indent); }

  void DisplayErrorText(const char* text) override {
    if (tCapture != nullptr) {
      tCapture->take(text, true);
    } else {
      Superclass::DisplayErrorText(text);
    }
  }
  void DisplayWarningText(const char* text) override {
    if (tCapture != nullptr) {
      tCapture->take(text, false);
    } else {
      Superclass::DisplayWarningText(text);
    }
  }
  void DisplayGenericWarningText(const char* text) override {
    if (tCapture != nullptr) {
      tCapture->take(text, false);
    } else {
      Superclass::DisplayGenericWarningText(text);
    }
  }

protected:
  CapturingOutputWindow() = default;
  ~CapturingOutputWindow() override = default;

private:
  CapturingOutputWindow(const CapturingOutputWindow&) = delete;
  void operator=(const CapturingOutputWindow&) = delete;
};

vtkStandardNewMacro(CapturingOutputWindow);

} // namespace

VtkMessageCapture::VtkMessageCapture() : previous_(tCapture) {
  static std::once_flag installed;
  std::call_once(installed, [] {
    vtkOutputWindow* window = CapturingOutputWindow::New();
    vtkOutputWindow::SetInstance(window);
    window->Delete(); // SetInstance holds it
  });
  tCapture = this;
  mute();
}

VtkMessageCapture::~VtkMessageCapture() {
  // An object watched may outlive the capture (a writer called again): its
  // observer must not call into a capture that is gone.
  for (auto& [object, tag] : watched_) {
    if (object) {
      object->RemoveObserver(tag);
    }
  }
  unmute();
  tCapture = previous_;
}

void VtkMessageCapture::watch(vtkObject* object) {
  auto cb = vtkSmartPointer<vtkCallbackCommand>::New();
  cb->SetClientData(this);
  cb->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    static_cast<VtkMessageCapture*>(client)->take(static_cast<const char*>(call), true);
  });
  watched_.emplace_back(object, object->AddObserver(vtkCommand::ErrorEvent, cb));
  callbacks_.push_back(cb);
}

void VtkMessageCapture::take(const char* text, bool isError) {
  if (!isError || !error_.empty() || text == nullptr) {
    return;
  }
  std::string s = text;
  const std::size_t colon = s.find("): ");
  if (colon != std::string::npos) {
    s = s.substr(colon + 3);
  }
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) {
    s.pop_back();
  }
  // VTK's whole message, its line and column included ("Error parsing XML in
  // stream at line 3, column 12, byte index 57: not well-formed"), on one
  // line; a bound only against a hostile file's pages of text.
  for (char& c : s) {
    if (c == '\n' || c == '\t' || c == '\r') {
      c = ' ';
    }
  }
  constexpr std::size_t kMessageLength = 600;
  error_ = printable(s.empty() ? "unknown problem" : s, kMessageLength);
}

} // namespace qv
