// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Plays a parsed event log on an interactor, the way vtkInteractorEventRecorder
// does: set the event information, then invoke the event.
#include "batch/EventLog.h"

#include <vector>

class vtkRenderWindowInteractor;

namespace qv {

void playEvents(vtkRenderWindowInteractor* interactor, const std::vector<LoggedEvent>& events);

} // namespace qv
