// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// App-level events the interaction style re-emits instead of doing app work
// itself (f3d's pattern). Observers in widgets/ and app/ act on them. Keys
// run named commands (CommandRegistry.h) instead of events of their own.
#include <vtkCommand.h>

namespace qv {

enum QuatviewEvent : unsigned long {
  CameraChangedEvent = vtkCommand::UserEvent + 100, // the trackball state changed
  InteractionEndedEvent,                            // a drag finished (one undo step)
  ObjectChangedEvent,                               // the selected object's matrix changed
  PickModeChangedEvent,                             // camera <-> object mode
};

} // namespace qv
