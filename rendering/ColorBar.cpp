// SPDX-License-Identifier: BSD-3-Clause
#include "ColorBar.h"

#include "fields/ScaleTicks.h"

#include <vtkActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace qv {
namespace {
constexpr int kFont = 13;
constexpr int kMargin = 10;   // from the view's edges
constexpr int kBarWidth = 16; // the ramp's width
constexpr int kTick = 4;      // a tick's length beside the ramp
constexpr int kGap = 5;       // between a tick and its label, and between parts
constexpr int kMarker = 9;    // an end marker's height
constexpr int kRampSlices = 256;

// Pixel geometry of one 2-D actor: points and cells, colours per cell.
struct Shapes {
  vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
  vtkSmartPointer<vtkCellArray> polys = vtkSmartPointer<vtkCellArray>::New();
  vtkSmartPointer<vtkCellArray> lines = vtkSmartPointer<vtkCellArray>::New();
  vtkSmartPointer<vtkUnsignedCharArray> colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  Shapes() { colors->SetNumberOfComponents(3); }
  vtkIdType point(double x, double y) { return points->InsertNextPoint(x, y, 0.0); }
  void polygon(std::initializer_list<std::array<double, 2>> corners, const double rgb[3]) {
    std::vector<vtkIdType> ids;
    for (const auto& c : corners) {
      ids.push_back(point(c[0], c[1]));
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    const unsigned char c[3] = {static_cast<unsigned char>(std::lround(255.0 * rgb[0])),
                                static_cast<unsigned char>(std::lround(255.0 * rgb[1])),
                                static_cast<unsigned char>(std::lround(255.0 * rgb[2]))};
    colors->InsertNextTypedTuple(c);
  }
  void rect(double x0, double y0, double x1, double y1, const double rgb[3]) {
    polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, rgb);
  }
  void line(double x0, double y0, double x1, double y1) {
    const vtkIdType ids[2] = {point(x0, y0), point(x1, y1)};
    lines->InsertNextCell(2, ids);
  }
  void into(vtkActor2D* actor) const {
    auto* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0));
    data->Initialize();
    data->SetPoints(points);
    data->SetPolys(polys);
    data->SetLines(lines);
    if (colors->GetNumberOfTuples() > 0) {
      data->GetCellData()->SetScalars(colors);
    }
    data->Modified();
  }
};

vtkSmartPointer<vtkActor2D> shapesActor(vtkRenderer* renderer, bool cellColors) {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  mapper->SetInputData(data);
  mapper->SetScalarVisibility(cellColors);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUseCellData();
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  actor->PickableOff();
  actor->SetVisibility(0);
  renderer->AddActor2D(actor);
  return actor;
}

void styleText(vtkTextProperty* t) {
  t->SetFontSize(kFont);
  t->SetColor(0.93, 0.94, 0.96);
  t->SetFontFamilyToArial();
  t->BoldOff();
  t->ItalicOff();
  t->ShadowOff();
  t->SetJustificationToLeft();
  t->SetVerticalJustificationToBottom();
}

// A text's pixel box (x0, x1, y0, y1 relative to its anchor).
std::array<int, 4> textBox(vtkTextActor* a, int dpi) {
  int b[4] = {0, 0, 0, 0};
  vtkTextRenderer* tr = vtkTextRenderer::GetInstance();
  if (tr == nullptr || a->GetInput() == nullptr ||
      !tr->GetBoundingBox(a->GetTextProperty(), a->GetInput(), b, dpi)) {
    return {0, 0, 0, 0};
  }
  return {b[0], b[1], b[2], b[3]};
}
int widthOf(const std::array<int, 4>& b) {
  return b[1] - b[0] + 1;
}
int heightOf(const std::array<int, 4>& b) {
  return b[3] - b[2] + 1;
}

// Places `a` so its box's lower left corner is at (x, y).
void place(vtkTextActor* a, const std::array<int, 4>& b, double x, double y) {
  a->SetDisplayPosition(static_cast<int>(std::lround(x)) - b[0],
                        static_cast<int>(std::lround(y)) - b[2]);
  a->SetVisibility(1);
}

double valueAt(const ColorScale& s, double t) {
  return s.log ? std::pow(10.0, std::log10(s.min) + t * (std::log10(s.max) - std::log10(s.min)))
               : s.min + t * (s.max - s.min);
}

} // namespace

ColorBar::ColorBar(vtkRenderer* renderer)
    : renderer_(renderer), panel_(shapesActor(renderer, false)), ramp_(shapesActor(renderer, true)),
      lines_(shapesActor(renderer, false)), titleActor_(vtkSmartPointer<vtkTextActor>::New()),
      beforeRender_(vtkSmartPointer<vtkCallbackCommand>::New()) {
  panel_->GetProperty()->SetColor(0.08, 0.09, 0.11);
  panel_->GetProperty()->SetOpacity(0.45);
  lines_->GetProperty()->SetColor(0.85, 0.86, 0.9);
  lines_->GetProperty()->SetLineWidth(1.0);
  styleText(titleActor_->GetTextProperty());
  titleActor_->PickableOff();
  titleActor_->SetVisibility(0);
  renderer_->AddActor2D(titleActor_);
  beforeRender_->SetClientData(this);
  beforeRender_->SetCallback(
      [](vtkObject*, unsigned long, void* self, void*) { static_cast<ColorBar*>(self)->layout(); });
  renderer_->AddObserver(vtkCommand::StartEvent, beforeRender_);
}

ColorBar::~ColorBar() {
  renderer_->RemoveObserver(beforeRender_);
  clearLabels();
  for (vtkActor2D* a : {panel_.Get(), ramp_.Get(), lines_.Get()}) {
    renderer_->RemoveActor2D(a);
  }
  renderer_->RemoveActor2D(titleActor_);
}

void ColorBar::show(Content content) {
  content_ = std::move(content);
  visible_ = content_.colors != nullptr && content_.scale.valid;
  layout();
}

void ColorBar::hide() {
  visible_ = false;
  layout();
}

std::string ColorBar::drawnTitle() const {
  return titleActor_->GetInput() ? std::string(titleActor_->GetInput()) : std::string();
}

std::vector<std::string> ColorBar::labels() const {
  std::vector<std::pair<int, std::string>> byY;
  for (const auto& l : labels_) {
    if (l->GetVisibility() && l->GetInput()) {
      byY.emplace_back(l->GetPositionCoordinate()->GetValue()[1], l->GetInput());
    }
  }
  std::stable_sort(byY.begin(), byY.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (auto& [y, text] : byY) {
    out.push_back(std::move(text));
  }
  return out;
}

void ColorBar::clearLabels() {
  for (auto& l : labels_) {
    renderer_->RemoveActor2D(l);
  }
  labels_.clear();
}

vtkTextActor* ColorBar::addLabel(const std::string& text) {
  auto a = vtkSmartPointer<vtkTextActor>::New();
  styleText(a->GetTextProperty());
  a->SetInput(text.c_str());
  a->PickableOff();
  renderer_->AddActor2D(a);
  labels_.push_back(a);
  return a;
}

void ColorBar::layout() {
  clearLabels();
  const int* size = renderer_->GetSize();
  const int w = size[0], h = size[1];
  const bool show = visible_ && w >= 80 && h >= 80;
  for (vtkActor2D* a : {panel_.Get(), ramp_.Get(), lines_.Get()}) {
    a->SetVisibility(show ? 1 : 0);
  }
  titleActor_->SetVisibility(0);
  box_ = {0, 0, 0, 0};
  rampBox_ = {0, 0, 0, 0};
  if (!show) {
    return;
  }
  const int dpi = renderer_->GetRenderWindow() ? renderer_->GetRenderWindow()->GetDPI() : 72;
  const ColorScale& s = content_.scale;
  vtkColorTransferFunction* lut = content_.colors;
  const bool categorical = !s.categories.empty();
  const bool lowMarker = !categorical && s.clippedBelow;
  const bool highMarker = !categorical && s.clippedAbove;

  // What is labelled, at which place on the ramp (0 bottom, 1 top).
  struct Mark {
    double position;
    std::string text;
    bool end; // a range end: kept before any tick
  };
  std::vector<Mark> marks;
  if (categorical) {
    for (std::size_t i = 0; i < s.categories.size(); ++i) {
      marks.push_back({(i + 0.5) / static_cast<double>(s.categories.size()),
                       tickLabel(s.categories[i], 1.0), true});
    }
  } else {
    marks.push_back({0.0, endLabel(s.min), true});
    marks.push_back({1.0, endLabel(s.max), true});
    for (const ScaleTick& t : scaleTicks(s, 7)) {
      marks.push_back({t.position, t.label, false});
    }
  }
  // Sizes: the labels' column as wide as the widest.
  int labelWidth = 0, labelHeight = 0;
  std::vector<std::array<int, 4>> boxes;
  for (const Mark& m : marks) {
    vtkTextActor* a = addLabel(m.text);
    a->SetVisibility(0);
    boxes.push_back(textBox(a, dpi));
    labelWidth = std::max(labelWidth, widthOf(boxes.back()));
    labelHeight = std::max(labelHeight, heightOf(boxes.back()));
  }
  titleActor_->SetInput(content_.title.c_str());
  std::array<int, 4> titleBox = textBox(titleActor_, dpi);
  const int nanRoom = content_.nanSwatch ? kBarWidth + kGap : 0;
  const int columnWidth = kBarWidth + kTick + kGap + labelWidth;
  const double x0 = std::max<double>(kMargin, w - kMargin - columnWidth); // the ramp's left
  const double x1 = x0 + kBarWidth;
  // The ramp: about half the view's height, centred, below its title.
  const double rampHeight =
      std::clamp(0.5 * h, 50.0,
                 std::max(50.0, h - 2.0 * kMargin - heightOf(titleBox) - 2.0 * kGap - nanRoom -
                                    2.0 * (kMarker + kGap)));
  const double below = kMargin + nanRoom + (lowMarker ? kMarker + 2 : 0) + labelHeight / 2.0;
  const double y0 = std::max(below, 0.5 * (h - rampHeight) - heightOf(titleBox) / 2.0);
  const double y1 = y0 + rampHeight;

  rampBox_ = {static_cast<int>(std::lround(x0)), static_cast<int>(std::lround(y0)),
              static_cast<int>(std::lround(x1)), static_cast<int>(std::lround(y1))};
  Shapes ramp, lines;
  double rgb[3];
  if (categorical) {
    const std::size_t n = s.categories.size();
    const double gap = 3.0;
    const double cell = (rampHeight - gap * (n - 1)) / n;
    for (std::size_t i = 0; i < n; ++i) {
      const double a = y0 + i * (cell + gap);
      lut->GetColor(s.categories[i], rgb);
      ramp.rect(x0, a, x1, a + cell, rgb);
      lines.line(x0, a, x1, a);
      lines.line(x1, a, x1, a + cell);
      lines.line(x1, a + cell, x0, a + cell);
      lines.line(x0, a + cell, x0, a);
    }
  } else {
    for (int i = 0; i < kRampSlices; ++i) {
      const double t = (i + 0.5) / kRampSlices;
      lut->GetColor(valueAt(s, t), rgb);
      ramp.rect(x0, y0 + rampHeight * i / kRampSlices, x1, y0 + rampHeight * (i + 1) / kRampSlices,
                rgb);
    }
    lines.line(x0, y0, x1, y0);
    lines.line(x1, y0, x1, y1);
    lines.line(x1, y1, x0, y1);
    lines.line(x0, y1, x0, y0);
    // An end the range clips: a pointed cap in the end colour, as ParaView's
    // above- and below-range swatches (the values beyond take that colour).
    const double mid = 0.5 * (x0 + x1);
    if (lowMarker) {
      lut->GetColor(s.min, rgb);
      ramp.polygon({{x0, y0 - 2}, {mid, y0 - 2 - kMarker}, {x1, y0 - 2}}, rgb);
    }
    if (highMarker) {
      lut->GetColor(s.max, rgb);
      ramp.polygon({{x0, y1 + 2}, {x1, y1 + 2}, {mid, y1 + 2 + kMarker}}, rgb);
    }
  }
  // Labels: ends (and categories) first, then ticks where they fit.
  const double labelX = x1 + kTick + kGap;
  std::vector<std::pair<double, double>> taken; // vertical extents of placed labels
  auto fits = [&](double a, double b) {
    return std::none_of(taken.begin(), taken.end(),
                        [&](const auto& t) { return a < t.second + 2 && b > t.first - 2; });
  };
  int right = static_cast<int>(x1), top = static_cast<int>(y1), bottom = static_cast<int>(y0);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < marks.size(); ++i) {
      if (marks[i].end != (pass == 0)) {
        continue;
      }
      const double y = y0 + marks[i].position * rampHeight;
      const int lh = heightOf(boxes[i]);
      const double a = y - lh / 2.0, b = a + lh;
      if (!fits(a, b)) {
        continue;
      }
      taken.emplace_back(a, b);
      place(labels_[i], boxes[i], labelX, a);
      lines.line(x1, y, x1 + kTick, y);
      right = std::max(right, static_cast<int>(labelX) + widthOf(boxes[i]));
      top = std::max(top, static_cast<int>(b));
      bottom = std::min(bottom, static_cast<int>(a));
    }
  }
  if (highMarker) {
    top = std::max(top, static_cast<int>(y1) + 2 + kMarker);
  }
  if (lowMarker) {
    bottom = std::min(bottom, static_cast<int>(y0) - 2 - kMarker);
  }
  if (content_.nanSwatch) {
    const double b = bottom - kGap, a = b - kBarWidth;
    lut->GetColor(std::nan(""), rgb);
    ramp.rect(x0, a, x1, b, rgb);
    vtkTextActor* nan = addLabel("NaN");
    const auto nb = textBox(nan, dpi);
    place(nan, nb, labelX, 0.5 * (a + b) - heightOf(nb) / 2.0);
    right = std::max(right, static_cast<int>(labelX) + widthOf(nb));
    bottom = static_cast<int>(a);
  }
  // The title above, its right end at the margin; shortened when the view
  // is narrower than it.
  const int room = w - 2 * kMargin;
  for (std::size_t keep = content_.title.size(); widthOf(titleBox) > room && keep > 1;) {
    const std::string shortened = content_.title.substr(0, --keep) + "...";
    titleActor_->SetInput(shortened.c_str());
    titleBox = textBox(titleActor_, dpi);
  }
  const double titleX =
      std::max<double>(kMargin, std::min<double>(x0, w - kMargin - widthOf(titleBox)));
  place(titleActor_, titleBox, titleX, top + kGap);
  right = std::max(right, static_cast<int>(titleX) + widthOf(titleBox));
  top = top + kGap + heightOf(titleBox);
  const int left = std::min(static_cast<int>(x0), static_cast<int>(titleX));
  box_ = {left, bottom, right, top};
  Shapes panel;
  const double grey[3] = {0.0, 0.0, 0.0};
  panel.rect(left - 6, bottom - 5, right + 6, top + 4, grey);
  panel.into(panel_);
  ramp.into(ramp_);
  lines.into(lines_);
}

} // namespace qv
