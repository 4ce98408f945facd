// The layer-cake operations on sections whose geometry is worked out by hand.
#include "LayerCakeModel.h"
#include "LayerCakeProbes.h"
#include "SectionCurves.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace geosketch;
using geosketch::testing::sectionWith;

namespace
{
/// The height of boundary k at x, for boundaries that are functions of x there.
double heightOf(const LayerCakeModel& model, int k, double x)
{
  return heightAt(model.boundaries.at(k), x);
}
}

TEST(LayerCakeModel, BoundariesAreExtendedFlatAndLayersNumberedBottomUp)
{
  // Drawn top first, right to left, and short of both edges.
  const LayerCakeModel m = buildLayerCake(sectionWith(R"(
    {"op": "boundary", "points": [[800, 260], [200, 240]]},
    {"op": "boundary", "points": [[0, 100], [1000, 120]]})"));
  ASSERT_EQ(m.boundaries.size(), 2u);
  EXPECT_EQ(m.layerCount(), 3);
  EXPECT_DOUBLE_EQ(heightOf(m, 0, 0), 240);
  EXPECT_DOUBLE_EQ(heightOf(m, 0, 1000), 260);
  EXPECT_DOUBLE_EQ(heightOf(m, 0, 500), 250);
  EXPECT_EQ(m.order, (std::vector<int>{ 1, 0 }));
  EXPECT_EQ(layerAt(m, { 500, 50 }), 0);
  EXPECT_EQ(layerAt(m, { 500, 200 }), 1);
  EXPECT_EQ(layerAt(m, { 500, 399 }), 2);
  EXPECT_EQ(layerAt(m, { 500, 110 }), 1); // on the lower boundary: the layer above
  EXPECT_EQ(layerAt(m, { -1, 50 }), -1);
  EXPECT_EQ(layerAt(m, { 500, 400.5 }), -1);
}

TEST(LayerCakeModel, EachRuleIsRejectedWithItsIdAndTheRestBuilt)
{
  const LayerCakeModel m = buildLayerCake(sectionWith(R"(
    {"op": "boundary", "points": [[0, 100], [1000, 100]]},
    {"op": "boundary", "points": [[0, 200], [600, 300], [600, 150], [0, 250]]},
    {"op": "boundary", "points": [[0, 200], [500, 250], [400, 270], [1000, 230]]},
    {"op": "boundary", "points": [[0, 50], [1000, 150]]},
    {"op": "redraw", "boundary": 4, "points": [[0, 300], [1000, 300]]},
    {"op": "texture", "layer": 2, "guides": [[[0, 300], [1000, 300]]]},
    {"op": "fault", "points": [[400, 400], [450, 300]], "force": [[600, 350], [650, 350]]},
    {"op": "fold", "boundaries": [3], "points": [[0, 0], [500, 50], [1000, 0]]},
    {"op": "boundary", "points": [[0, 300], [1000, 300]]})"));
  const std::vector<std::string> rules{ "", "self-intersection", "not-a-function-of-x", "boundaries-cross",
    "no-such-boundary", "no-such-layer", "fault-crosses-nothing", "no-such-boundary", "" };
  ASSERT_EQ(m.strokes.size(), rules.size());
  for (std::size_t i = 0; i < rules.size(); ++i)
  {
    EXPECT_EQ(m.strokes[i].accepted, rules[i].empty()) << i;
    EXPECT_EQ(m.strokes[i].rule, rules[i]) << i << ": " << m.strokes[i].message;
    EXPECT_EQ(m.strokes[i].index, static_cast<int>(i));
  }
  ASSERT_EQ(m.boundaries.size(), 2u);
  EXPECT_DOUBLE_EQ(heightOf(m, 1, 500), 300);
}

TEST(LayerCakeModel, FoldMovesTheSelectedBoundariesByTheStrokeMinusItsChord)
{
  const LayerCakeModel m = buildLayerCake(sectionWith(R"(
    {"op": "boundary", "points": [[0, 100], [1000, 100]]},
    {"op": "boundary", "points": [[0, 200], [1000, 220]]},
    {"op": "boundary", "points": [[0, 350], [1000, 350]]},
    {"op": "fold", "boundaries": [0, 1], "points": [[700, 200], [500, 300], [300, 200]]})"));
  ASSERT_TRUE(m.strokes.back().accepted) << m.strokes.back().message;
  // Offset: 0 at x = 300 and 700, 100 at 500, 50 at 400 and 600.
  EXPECT_NEAR(heightOf(m, 0, 500), 200, 1e-9);
  EXPECT_NEAR(heightOf(m, 0, 400), 150, 1e-9);
  EXPECT_NEAR(heightOf(m, 0, 650), 125, 1e-9);
  EXPECT_NEAR(heightOf(m, 0, 250), 100, 1e-9);
  EXPECT_NEAR(heightOf(m, 1, 500), 310, 1e-9);
  EXPECT_NEAR(heightOf(m, 1, 800), 216, 1e-9);
  EXPECT_NEAR(heightOf(m, 2, 500), 350, 1e-9); // not selected
  // The chord need not be level: a stroke from (300, 100) to (700, 300)
  // through (500, 260) lifts the middle by 260 - 200 = 60.
  const LayerCakeModel tilted = buildLayerCake(sectionWith(R"(
    {"op": "boundary", "points": [[0, 100], [1000, 100]]},
    {"op": "fold", "points": [[300, 100], [500, 260], [700, 300]]})"));
  EXPECT_NEAR(heightOf(tilted, 0, 500), 160, 1e-9);
  EXPECT_NEAR(heightOf(tilted, 0, 600), 100 + (280 - 250), 1e-9); // s = 280, chord 250
}

TEST(LayerCakeModel, FoldThatMakesBoundariesCrossIsRejected)
{
  const LayerCakeModel m = buildLayerCake(sectionWith(R"(
    {"op": "boundary", "points": [[0, 100], [1000, 100]]},
    {"op": "boundary", "points": [[0, 150], [1000, 150]]},
    {"op": "fold", "boundaries": [0], "points": [[300, 200], [500, 300], [700, 200]]})"));
  EXPECT_EQ(m.strokes[2].rule, "boundaries-cross");
  EXPECT_DOUBLE_EQ(heightOf(m, 0, 500), 100);
}

namespace
{
// A fault inclined 2:1 (400 down over 200 across), dipping toward +x: the
// hanging wall is on its right. A slip of 60 along it is 60 * 2 / sqrt(5) =
// 53.666 down (or up) and 60 / sqrt(5) = 26.833 across.
const double Down = 120.0 / std::sqrt(5.0), Across = 60.0 / std::sqrt(5.0);
const char* Boundaries = R"({"op": "boundary", "points": [[0, 100], [1000, 100]]},
  {"op": "boundary", "points": [[0, 200], [1000, 200]]},)";
}

TEST(LayerCakeModel, DivergentForceMakesANormalFault)
{
  const LayerCakeModel m = buildLayerCake(sectionWith(std::string(Boundaries) + R"(
    {"op": "fault", "points": [[400, 400], [600, 0]], "force": [[700, 300], [760, 300]]})"));
  ASSERT_TRUE(m.strokes.back().accepted) << m.strokes.back().message;
  ASSERT_EQ(m.faults.size(), 1u);
  EXPECT_FALSE(m.faults[0].reverse);
  EXPECT_NEAR(m.faults[0].slip, 60, 1e-12);
  EXPECT_FALSE(m.faults[0].blind);
  // Footwall unchanged; hanging wall down by the vertical part of the slip.
  EXPECT_NEAR(heightOf(m, 1, 300), 200, 1e-9);
  EXPECT_NEAR(heightOf(m, 1, 900), 200 - Down, 1e-9);
  EXPECT_NEAR(heightOf(m, 0, 900), 100 - Down, 1e-9);
  EXPECT_NEAR(Down, 53.67, 0.005);
  // The hanging wall's boundary starts where the crossing went along the fault.
  const Polyline2& b = m.boundaries[1];
  bool reached = false;
  for (const Point2& p : b)
    reached = reached || (p - Point2(500 + Across, 200 - Down)).norm() < 1e-9;
  EXPECT_TRUE(reached);
  EXPECT_EQ(layerAt(m, { 900, 160 }), 2);
  EXPECT_EQ(layerAt(m, { 900, 140 }), 1);
  EXPECT_EQ(layerAt(m, { 100, 160 }), 1);
  EXPECT_EQ(layerAt(m, { 900, 40 }), 0);
}

TEST(LayerCakeModel, ConvergentForceMakesAReverseFault)
{
  const LayerCakeModel m = buildLayerCake(sectionWith(std::string(Boundaries) + R"(
    {"op": "fault", "points": [[400, 400], [600, 0]], "force": [[760, 300], [700, 300]]})"));
  ASSERT_TRUE(m.strokes.back().accepted) << m.strokes.back().message;
  EXPECT_TRUE(m.faults[0].reverse);
  EXPECT_NEAR(heightOf(m, 1, 100), 200, 1e-9);
  EXPECT_NEAR(heightOf(m, 1, 900), 200 + Down, 1e-9);
  EXPECT_NEAR(heightOf(m, 0, 900), 100 + Down, 1e-9);
  // Under the overhang: at y = 230 the fault is at x = 485; left of it the
  // footwall's layer 2, right of it the hanging wall's layer 1 (below 253.7).
  EXPECT_EQ(layerAt(m, { 480, 230 }), 2);
  EXPECT_EQ(layerAt(m, { 490, 230 }), 1);
  EXPECT_EQ(layerAt(m, { 490, 260 }), 2);
}

TEST(LayerCakeModel, ForceOnTheFootwallSideGivesTheSameSense)
{
  // Pointing away from the fault from its left: still divergent, still normal.
  const LayerCakeModel m = buildLayerCake(sectionWith(std::string(Boundaries) + R"(
    {"op": "fault", "points": [[400, 400], [600, 0]], "force": [[300, 300], [240, 300]]})"));
  EXPECT_FALSE(m.faults.at(0).reverse);
  EXPECT_NEAR(heightOf(m, 1, 900), 200 - Down, 1e-9);
}

TEST(LayerCakeModel, BlindFaultLeavesTheBoundariesAboveItsTipInPlace)
{
  // From (525, 50) up to its tip at (425, 250), 2:1 again; reverse with a
  // slip of sqrt(500) = 22.36: 20 up and 10 across.
  const LayerCakeModel m = buildLayerCake(sectionWith(std::string(Boundaries) + R"(
    {"op": "boundary", "points": [[0, 300], [1000, 300]]},
    {"op": "fault", "points": [[525, 50], [425, 250]], "force": [[800, 150], [790, 130]]})"));
  ASSERT_TRUE(m.strokes.back().accepted) << m.strokes.back().message;
  EXPECT_TRUE(m.faults[0].reverse);
  EXPECT_TRUE(m.faults[0].blind);
  EXPECT_NEAR(heightOf(m, 0, 900), 120, 1e-9);
  EXPECT_NEAR(heightOf(m, 1, 900), 220, 1e-9);
  EXPECT_NEAR(heightOf(m, 0, 100), 100, 1e-9);
  for (double x : { 100.0, 470.0, 900.0 })
    EXPECT_DOUBLE_EQ(heightOf(m, 2, x), 300);
}

TEST(LayerCakeModel, LaterFaultsOffsetTheBoundariesAgain)
{
  // Two parallel normal faults: the right block steps down twice.
  const LayerCakeModel m = buildLayerCake(sectionWith(std::string(Boundaries) + R"(
    {"op": "fault", "points": [[200, 400], [400, 0]], "force": [[500, 300], [560, 300]]},
    {"op": "fault", "points": [[600, 400], [800, 0]], "force": [[900, 300], [960, 300]]})"));
  ASSERT_TRUE(m.strokes[2].accepted && m.strokes[3].accepted) << m.strokes[3].message;
  EXPECT_NEAR(heightOf(m, 1, 100), 200, 1e-9);
  EXPECT_NEAR(heightOf(m, 1, 500), 200 - Down, 1e-9);
  EXPECT_NEAR(heightOf(m, 1, 950), 200 - 2 * Down, 1e-9);
  // Boundary 0 went below the section's bottom there (100 - 107.3).
  EXPECT_EQ(layerAt(m, { 950, 100 }), 2);
  EXPECT_EQ(layerAt(m, { 950, 80 }), 1);
}

TEST(LayerCakeModel, TwoTextureGuidesThatCrossAreRejected)
{
  // (Found by FuzzLayerCake: Testing/Data/FuzzCrashes/layercake-crossing-guides.json.)
  const LayerCakeModel m = buildLayerCake(sectionWith(R"(
    {"op": "boundary", "points": [[0, 130], [1000, 130]]},
    {"op": "boundary", "points": [[0, 290], [1000, 290]]},
    {"op": "texture", "layer": 1, "guides": [[[0, 140], [500, 175], [1000, 200]], [[0, 28], [500, 245], [1000, 220]]]},
    {"op": "texture", "layer": 1, "guides": [[[0, 140], [1000, 200]], [[0, 280], [1000, 220]]]})"));
  EXPECT_EQ(m.strokes[2].rule, "boundaries-cross");
  EXPECT_TRUE(m.strokes[3].accepted) << m.strokes[3].message;
  ASSERT_EQ(m.textures.size(), 1u);
  EXPECT_EQ(m.textures[0].stroke, 3);
}

TEST(LayerCakeModel, CurvesCrossOnlyWhereOneHasVerticesOnBothSidesOfTheOther)
{
  const double w = 1000, tol = 1e-6;
  // Apart in height (the quick answer), touching, and crossing.
  const Polyline2 low{ { 0, 100 }, { 500, 140 }, { 1000, 100 } };
  const Polyline2 high{ { 0, 200 }, { 500, 260 }, { 1000, 210 } };
  EXPECT_FALSE(curvesCross(low, high, w, tol));
  EXPECT_FALSE(curvesCross(high, low, w, tol));
  const Polyline2 touching{ { 0, 140 }, { 500, 140 }, { 1000, 150 } };
  EXPECT_FALSE(curvesCross(low, touching, w, tol));
  const Polyline2 across{ { 0, 90 }, { 100, 96 }, { 500, 150 }, { 900, 96 }, { 1000, 90 } };
  EXPECT_TRUE(curvesCross(low, across, w, tol));
  EXPECT_TRUE(curvesCross(across, low, w, tol));
  // Overlapping in height without crossing: the full test says no.
  const Polyline2 nested{ { 0, 130 }, { 500, 170 }, { 1000, 130 } };
  EXPECT_FALSE(curvesCross(low, nested, w, tol));
  // A fold of many stacked boundaries builds as before: each stays apart
  // from the others, and a fold that makes two of them cross is refused.
  std::string strokes;
  for (int k = 0; k < 30; ++k)
    strokes += R"({"op": "boundary", "points": [[0, )" + std::to_string(20 + 12 * k) + R"(], [1000, )" +
      std::to_string(22 + 12 * k) + "]]},";
  strokes += R"({"op": "fold", "points": [[200, 200], [500, 230], [800, 200]]},)";
  strokes += R"({"op": "fold", "boundaries": [3], "points": [[300, 200], [500, 260], [700, 200]]})";
  const LayerCakeModel m = buildLayerCake(sectionWith(strokes));
  ASSERT_EQ(m.boundaries.size(), 30u);
  EXPECT_TRUE(m.strokes[30].accepted) << m.strokes[30].message;
  EXPECT_FALSE(m.strokes[31].accepted);
  EXPECT_EQ(m.strokes[31].rule, "boundaries-cross");
  EXPECT_NEAR(heightAt(m.boundaries[0], 500), 21 + 30, 1e-9);
}
