// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One undoable edit of the scene, given as a pair of actions. Every edit the
// document offers (matrix, visibility, colour, name, removal) is one of these.
#include <QUndoCommand>

#include <functional>

namespace qv {

class SceneEditCommand : public QUndoCommand {
public:
  // An Open adds what is on disk already: quitting loses nothing of it.
  enum class Kind { Edit, Open };

  SceneEditCommand(const QString& text, std::function<void()> redo, std::function<void()> undo,
                   Kind kind = Kind::Edit)
      : QUndoCommand(text), redo_(std::move(redo)), undo_(std::move(undo)), kind_(kind) {}
  void redo() override { redo_(); }
  void undo() override { undo_(); }
  Kind kind() const { return kind_; }

private:
  std::function<void()> redo_;
  std::function<void()> undo_;
  Kind kind_;
};

} // namespace qv
