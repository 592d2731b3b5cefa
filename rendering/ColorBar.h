// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The colour bar of a view, drawn as 2-D actors laid out in pixels before
// every frame (a resize, an export's size): the ramp of the colormap over its
// scale with ticks at nice values (decades and 1-2-5 on a log scale, each at
// its place), the range's ends labelled, a marker at an end the range clips,
// a swatch per value for a few whole-number categories (a material id), and
// the NaN colour when some value has none. Everything stays inside the view:
// the column sits at the right margin as wide as its longest label, and a
// title too long for the view is shortened. VTK 9.1's vtkScalarBarActor
// spaced a log bar's labels linearly, cut its text at the view's edge and
// wrote "200." (issue 27).
#include "fields/ColorScale.h"

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkActor2D;
class vtkCallbackCommand;
class vtkColorTransferFunction;
class vtkRenderer;
class vtkTextActor;

namespace qv {

class ColorBar {
public:
  struct Content {
    std::string title;
    ColorScale scale;
    vtkSmartPointer<vtkColorTransferFunction> colors; // value -> colour, as the surface maps
    bool nanSwatch = false;                           // some value is NaN or infinite
  };

  explicit ColorBar(vtkRenderer* renderer);
  ~ColorBar();
  ColorBar(const ColorBar&) = delete;
  ColorBar& operator=(const ColorBar&) = delete;

  void show(Content content);
  void hide();
  bool visible() const { return visible_; }
  // The title as given, and as drawn (shortened with "..." to fit the view).
  const std::string& title() const { return content_.title; }
  std::string drawnTitle() const;
  // The labels drawn, bottom to top (after the last layout).
  std::vector<std::string> labels() const;
  // The box of everything drawn, in the view's pixels: x0, y0, x1, y1.
  std::array<int, 4> box() const { return box_; }
  // The ramp's (or the category swatches') box, likewise.
  std::array<int, 4> rampBox() const { return rampBox_; }

  // Lays the bar out for the renderer's size now (also run before each frame).
  void layout();

private:
  void clearLabels();
  vtkTextActor* addLabel(const std::string& text);

  vtkRenderer* renderer_;
  Content content_;
  bool visible_ = false;
  vtkSmartPointer<vtkActor2D> panel_; // the translucent backing
  vtkSmartPointer<vtkActor2D> ramp_;  // coloured quads and end markers
  vtkSmartPointer<vtkActor2D> lines_; // outline and ticks
  vtkSmartPointer<vtkTextActor> titleActor_;
  std::vector<vtkSmartPointer<vtkTextActor>> labels_;
  vtkSmartPointer<vtkCallbackCommand> beforeRender_;
  std::array<int, 4> box_{};
  std::array<int, 4> rampBox_{};
};

} // namespace qv
