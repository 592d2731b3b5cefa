// SPDX-License-Identifier: BSD-3-Clause
// A colouring's scale (fields/Coloring.h): the robust automatic range, the
// clipped ends, categories, and the bar's title (issue 27).
#include "fields/Coloring.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace {

qv::FieldArray field(std::vector<double> values) {
  qv::FieldArray f;
  f.name = "q";
  f.values = std::move(values);
  return f;
}

// A bulk of values in -30..30 and a few outliers far out, as the bunny's
// mean curvature has (-1195 .. 1171 from a handful of vertices).
qv::FieldArray curvatureLike() {
  std::mt19937 rng(7);
  std::normal_distribution<double> bulk(0.0, 10.0);
  std::vector<double> v;
  for (int i = 0; i < 5000; ++i) {
    v.push_back(bulk(rng));
  }
  v.insert(v.end(), {-1195.0, 1171.0, -900.0, 850.0});
  return field(v);
}

qv::Coloring coloring(qv::AutoRange mode = qv::AutoRange::Smart) {
  qv::Coloring c;
  c.array = "q";
  c.autoRange = mode;
  return c;
}

} // namespace

TEST(ColorScale, ExtremeTailsGetThePercentileRangeByDefaultAndSayItIsClipped) {
  const qv::ColorScale s = qv::colorScale(coloring(), curvatureLike());
  EXPECT_EQ(s.kind, qv::ColorScale::Kind::Percentile);
  EXPECT_GT(s.min, -40.0);
  EXPECT_LT(s.max, 40.0);
  EXPECT_TRUE(s.clippedBelow);
  EXPECT_TRUE(s.clippedAbove);
  EXPECT_EQ(std::string(qv::colorScaleKindName(s.kind)), "1st-99th percentile");
  EXPECT_GT(qv::valuesBeyond(curvatureLike(), qv::kMagnitude, s), 50u);
}

TEST(ColorScale, OrdinaryValuesKeepTheirWholeRange) {
  std::vector<double> v;
  for (int i = 0; i < 1000; ++i) {
    v.push_back(i * 0.5);
  }
  const qv::ColorScale s = qv::colorScale(coloring(), field(v));
  EXPECT_EQ(s.kind, qv::ColorScale::Kind::Full);
  EXPECT_EQ(s.min, 0.0);
  EXPECT_EQ(s.max, 499.5);
  EXPECT_FALSE(s.clippedBelow || s.clippedAbove);
}

TEST(ColorScale, TheModesAreWhatTheySay) {
  const qv::FieldArray f = curvatureLike();
  const qv::ColorScale full = qv::colorScale(coloring(qv::AutoRange::Full), f);
  EXPECT_EQ(full.kind, qv::ColorScale::Kind::Full);
  EXPECT_EQ(full.min, -1195.0);
  EXPECT_EQ(full.max, 1171.0);
  std::vector<double> v;
  for (int i = 0; i < 1000; ++i) {
    v.push_back(i);
  }
  const qv::ColorScale p = qv::colorScale(coloring(qv::AutoRange::Percentile), field(v));
  EXPECT_EQ(p.kind, qv::ColorScale::Kind::Percentile);
  EXPECT_EQ(p.min, 9.0);
  EXPECT_EQ(p.max, 989.0);
  qv::Coloring fixed = coloring();
  fixed.range = std::array<double, 2>{-10.0, 10.0};
  const qv::ColorScale x = qv::colorScale(fixed, f);
  EXPECT_EQ(x.kind, qv::ColorScale::Kind::Fixed);
  EXPECT_TRUE(x.clippedBelow && x.clippedAbove);
}

TEST(ColorScale, ALogScaleJudgesItsTailsInDecades) {
  // Areas from 1e-3 to 1e3 spread evenly in log: no tails to clip.
  std::vector<double> v;
  for (int i = 0; i <= 1000; ++i) {
    v.push_back(std::pow(10.0, -3.0 + 6.0 * i / 1000.0));
  }
  qv::Coloring c = coloring();
  c.log = true;
  const qv::ColorScale s = qv::colorScale(c, field(v));
  EXPECT_EQ(s.kind, qv::ColorScale::Kind::Full);
  EXPECT_NEAR(s.min, 1e-3, 1e-12);
}

TEST(ColorScale, AFewWholeNumbersAreCategories) {
  std::vector<double> ids;
  for (int i = 0; i < 900; ++i) {
    ids.push_back(1 + i % 3);
  }
  const qv::ColorScale s = qv::colorScale(coloring(), field(ids));
  EXPECT_EQ(s.categories, (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(s.kind, qv::ColorScale::Kind::Full) << "every category shows";
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 3.0);
  // Not categories: fractions, or more distinct values than a bar lists.
  EXPECT_TRUE(qv::colorScale(coloring(), field({0.5, 1.0, 1.5})).categories.empty());
  std::vector<double> many;
  for (int i = 0; i < 40; ++i) {
    many.push_back(i);
  }
  EXPECT_TRUE(qv::colorScale(coloring(), field(many)).categories.empty());
}

TEST(ColorScale, TheBarTitleNamesTheComponentAsTheDockDoes) {
  qv::Coloring c;
  c.array = "displacement";
  c.component = 2;
  EXPECT_EQ(qv::colorBarTitle(c, 3), "displacement Z");
  c.component = qv::kMagnitude;
  EXPECT_EQ(qv::colorBarTitle(c, 3), "displacement Magnitude");
  c.log = true;
  EXPECT_EQ(qv::colorBarTitle(c, 1), "displacement (log)");
  c.log = false;
  c.component = 4;
  EXPECT_EQ(qv::colorBarTitle(c, 6), "displacement 4");
}

TEST(ColorScale, TheAutoRangeModeHasAName) {
  for (auto m : {qv::AutoRange::Smart, qv::AutoRange::Full, qv::AutoRange::Percentile}) {
    EXPECT_EQ(qv::autoRangeFromName(qv::autoRangeName(m)), m);
  }
  EXPECT_FALSE(qv::autoRangeFromName("robust").has_value());
}
