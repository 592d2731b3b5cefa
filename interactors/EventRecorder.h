// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Records the interactor's events to a log in vtkInteractorEventRecorder's
// format. Unlike the stock recorder it does not stop at 'e' or 'q', and it
// writes the file atomically when recording stops.
#include "batch/EventLog.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkCallbackCommand;
class vtkObject;
class vtkRenderWindowInteractor;

namespace qv {

class EventRecorder {
public:
  EventRecorder(vtkRenderWindowInteractor* interactor, std::string path);
  ~EventRecorder(); // stops (and writes) if still recording
  EventRecorder(const EventRecorder&) = delete;
  EventRecorder& operator=(const EventRecorder&) = delete;

  // Writes the log (temp file + rename); throws std::runtime_error naming the
  // file if it cannot.
  void stop();
  std::size_t eventCount() const { return events_.size(); }

private:
  static void onEvent(vtkObject* caller, unsigned long eventId, void* clientData, void* callData);

  vtkRenderWindowInteractor* interactor_;
  std::string path_;
  vtkSmartPointer<vtkCallbackCommand> callback_;
  unsigned long tag_ = 0;
  bool recording_ = true;
  std::vector<LoggedEvent> events_;
};

} // namespace qv
