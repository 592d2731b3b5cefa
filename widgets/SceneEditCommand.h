#pragma once
// One undoable edit of the scene, given as a pair of actions. Every edit the
// document offers (matrix, visibility, colour, name, removal) is one of these.
#include <QUndoCommand>

#include <functional>

namespace qv {

class SceneEditCommand : public QUndoCommand {
public:
  SceneEditCommand(const QString& text, std::function<void()> redo, std::function<void()> undo)
      : QUndoCommand(text), redo_(std::move(redo)), undo_(std::move(undo)) {}
  void redo() override { redo_(); }
  void undo() override { undo_(); }

private:
  std::function<void()> redo_;
  std::function<void()> undo_;
};

} // namespace qv
