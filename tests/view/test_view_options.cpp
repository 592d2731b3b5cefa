// SPDX-License-Identifier: BSD-3-Clause
// Background names (view/ViewOptions.h): what the settings, the View menu and
// --background read and write.
#include "view/ViewOptions.h"

#include <gtest/gtest.h>

using qv::Background;
using qv::Vec3;

TEST(ViewOptions, BackgroundsReadByNameHexAndTripleAndWriteBack) {
  EXPECT_EQ(qv::parseBackground("gradient"), Background{});
  const auto black = qv::parseBackground("black");
  ASSERT_TRUE(black);
  EXPECT_EQ(black->bottom, Vec3(0.0));
  EXPECT_EQ(black->top, Vec3(0.0));
  EXPECT_EQ(qv::backgroundName(*qv::parseBackground("dark")), "#202226");
  EXPECT_EQ(qv::backgroundName(*qv::parseBackground("white")), "#ffffff");
  const auto hex = qv::parseBackground("#FF8000");
  ASSERT_TRUE(hex);
  EXPECT_EQ(hex->bottom, Vec3(1.0, 128.0 / 255.0, 0.0));
  EXPECT_EQ(qv::backgroundName(*hex), "#ff8000");
  const auto triple = qv::parseBackground("0.5,0,1");
  ASSERT_TRUE(triple);
  EXPECT_EQ(triple->bottom, Vec3(0.5, 0.0, 1.0));
  EXPECT_EQ(qv::backgroundName(Background{}), "gradient");
  for (const char* bad : {"", "grey", "#12345", "#1234567", "#12345g", "1,2,3", "0.5,0.5",
                          "0.5,0.5,0.5,0.5", "-0.1,0,0", "a,b,c", "nan,0,0"}) {
    EXPECT_FALSE(qv::parseBackground(bad)) << bad;
  }
}

TEST(ViewOptions, DefaultsAreAFreshView) {
  const qv::ViewOptions o;
  EXPECT_FALSE(o.grid);
  EXPECT_EQ(o.background, Background{});
  EXPECT_EQ(o.background.bottom, qv::kDefaultBackgroundBottom);
  EXPECT_FALSE(o.parallel);
  EXPECT_EQ(o.rotation, qv::RotationMode::Incremental);
  EXPECT_EQ(o.rotationStep, 15.0);
  EXPECT_TRUE(o.spin && o.levelOfDetail && o.axes);
}
