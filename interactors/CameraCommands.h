// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The camera's commands (CommandRegistry.h), registered by the trackball
// style on itself: reset_camera, toggle_projection, view +x|-x|+y|-y|+z|-z|iso,
// turn left|right|up|down, roll ccw|cw.
class vtkQuatviewTrackballStyle;

namespace qv {

class CommandRegistry;

void addCameraCommands(CommandRegistry& commands, vtkQuatviewTrackballStyle& style);

} // namespace qv
