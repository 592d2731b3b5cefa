// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The central area: one to four render views in a layout, one of them active
// (framed). Cameras are linked (every view follows a change in one) or not.
#include <QWidget>

#include <vector>

class QGridLayout;

namespace qv {

class RenderView;
class Scene;

class ViewArea : public QWidget {
  Q_OBJECT
public:
  enum class Layout { Single, SideBySide, Stacked, Quad };

  explicit ViewArea(QWidget* parent = nullptr);
  ~ViewArea() override;

  void setLayoutMode(Layout layout);
  Layout layoutMode() const { return layout_; }
  int viewCount() const { return static_cast<int>(views_.size()); }
  RenderView* view(int i) const { return views_.at(static_cast<std::size_t>(i)); }
  RenderView* activeView() const { return views_.at(static_cast<std::size_t>(active_)); }
  int activeIndex() const { return active_; }
  void setActiveView(int i);

  void setLinked(bool linked);
  bool linked() const { return linked_; }

  // Applies to every view.
  void syncScene(Scene& scene);
  void updateObject(int index);
  // Object `index` moved: every view places it again; a view that is moving
  // it (a drag or spin of its own) draws itself, the others are drawn now.
  void objectMoved(int index);
  void renderAll();

signals:
  void activeViewChanged(RenderView* view);
  void viewsRecreated(); // the set of views changed (layout)

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void rebuild();
  void onCameraChanged(RenderView* source);

  Layout layout_ = Layout::Single;
  std::vector<RenderView*> views_;
  QGridLayout* grid_;
  int active_ = 0;
  bool linked_ = true;
  bool propagating_ = false;
  Scene* scene_ = nullptr;
};

} // namespace qv
