// SPDX-License-Identifier: BSD-3-Clause
#include "EventRecorder.h"

#include "fileio/AtomicFile.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

#include <cstdio>
#include <stdexcept>

namespace qv {

EventRecorder::EventRecorder(vtkRenderWindowInteractor* interactor, std::string path)
    : interactor_(interactor), path_(std::move(path)),
      callback_(vtkSmartPointer<vtkCallbackCommand>::New()) {
  callback_->SetClientData(this);
  callback_->SetCallback(&EventRecorder::onEvent);
  callback_->SetPassiveObserver(1); // see events before the style, change nothing
  tag_ = interactor_->AddObserver(vtkCommand::AnyEvent, callback_, 10.0f);
}

EventRecorder::~EventRecorder() {
  try {
    stop();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quatview: %s\n", e.what());
  }
}

void EventRecorder::onEvent(vtkObject*, unsigned long eventId, void* clientData, void*) {
  auto* self = static_cast<EventRecorder*>(clientData);
  const char* name = vtkCommand::GetStringFromEventId(eventId);
  if (!self->recording_ || !name || !isPlayedEvent(name)) {
    return;
  }
  vtkRenderWindowInteractor* i = self->interactor_;
  LoggedEvent e;
  e.name = name;
  e.x = i->GetEventPosition()[0];
  e.y = i->GetEventPosition()[1];
  e.modifiers =
      (i->GetShiftKey() ? 1 : 0) | (i->GetControlKey() ? 2 : 0) | (i->GetAltKey() ? 4 : 0);
  e.keyCode = static_cast<unsigned char>(i->GetKeyCode());
  e.repeatCount = i->GetRepeatCount();
  const char* sym = i->GetKeySym();
  e.keySym = (sym && *sym) ? sym : "0";
  self->events_.push_back(std::move(e));
}

void EventRecorder::stop() {
  if (!recording_) {
    return;
  }
  recording_ = false;
  interactor_->RemoveObserver(tag_);
  std::string text = std::string(kEventLogHeader) + "\n";
  for (const auto& e : events_) {
    text += formatEvent(e);
    text += '\n';
  }
  writeFileAtomically(path_, text);
}

} // namespace qv
