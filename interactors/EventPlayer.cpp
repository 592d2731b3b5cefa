// SPDX-License-Identifier: BSD-3-Clause
#include "EventPlayer.h"

#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

namespace qv {

void playEvents(vtkRenderWindowInteractor* interactor, const std::vector<LoggedEvent>& events) {
  for (const LoggedEvent& e : events) {
    const unsigned long id = vtkCommand::GetEventIdFromString(e.name.c_str());
    if (id == vtkCommand::NoEvent) {
      continue; // parseEventLog only lets known names through
    }
    interactor->SetEventInformation(
        e.x, e.y, e.control() ? 1 : 0, e.shift() ? 1 : 0, static_cast<char>(e.keyCode),
        e.repeatCount,
        // "0" is the recorder's "no keysym", unless the key is the digit 0
        (e.keySym == "0" && e.keyCode != '0') ? nullptr : e.keySym.c_str());
    interactor->SetAltKey(e.alt() ? 1 : 0);
    interactor->InvokeEvent(id, nullptr);
  }
}

} // namespace qv
