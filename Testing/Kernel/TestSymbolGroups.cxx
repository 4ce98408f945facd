// Grouping of symbol strokes (map-sketch.md "Symbol strokes", SymbolGroups.h).
#include "SymbolGroups.h"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

namespace geosketch
{
namespace
{
Stroke stroke(Pen pen, std::vector<double> time = {}, std::optional<long long> group = std::nullopt)
{
  Stroke s;
  s.pen = pen;
  s.points = { Point2(0, 0), Point2(1, 1) };
  if (!time.empty())
  {
    // one point per time value
    s.points.clear();
    for (std::size_t i = 0; i < time.size(); ++i)
      s.points.emplace_back(static_cast<double>(i), 0.0);
  }
  s.time = std::move(time);
  s.group = group;
  return s;
}

using Indices = std::vector<int>;
}

TEST(SymbolGroups, NoStrokesNoGroups)
{
  EXPECT_TRUE(groupSymbolStrokes({}).empty());
  EXPECT_TRUE(groupSymbolStrokes({ stroke(Pen::Contact), stroke(Pen::Cut) }).empty());
}

TEST(SymbolGroups, ConsecutiveSymbolAndBaseStrokesFormOneGroup)
{
  const auto groups = groupSymbolStrokes(
    { stroke(Pen::Symbol), stroke(Pen::Symbol), stroke(Pen::Base), stroke(Pen::Symbol) });
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].strokes, (Indices{ 0, 1, 2, 3 }));
  EXPECT_TRUE(groups[0].angleStrokes.empty());
}

TEST(SymbolGroups, AStrokeOfAnotherPenEndsTheGroup)
{
  const auto groups = groupSymbolStrokes({ stroke(Pen::Contact), stroke(Pen::Symbol), stroke(Pen::Base),
    stroke(Pen::Contact), stroke(Pen::Symbol), stroke(Pen::Cut), stroke(Pen::Base) });
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].strokes, (Indices{ 1, 2 }));
  EXPECT_EQ(groups[1].strokes, (Indices{ 4 }));
  EXPECT_EQ(groups[2].strokes, (Indices{ 6 }));
}

TEST(SymbolGroups, PauseOfMoreThanOneSecondAfterASymbolStrokeStartsANewGroup)
{
  // pauses after stroke 0: 1.1 s (split); after stroke 1: 1.0 s (no split, not
  // more than 1.0); after stroke 2: 0.4 s (no split)
  const auto groups = groupSymbolStrokes({ stroke(Pen::Symbol, { 0.0, 0.5 }),
    stroke(Pen::Symbol, { 1.6, 2.0 }), stroke(Pen::Symbol, { 3.0, 3.5 }),
    stroke(Pen::Base, { 3.9, 4.2 }) });
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].strokes, (Indices{ 0 }));
  EXPECT_EQ(groups[1].strokes, (Indices{ 1, 2, 3 }));
}

TEST(SymbolGroups, PauseIsMeasuredFromTheEndOfTheSymbolStroke)
{
  // Stroke 0 starts at 0 but ends at 5.0; stroke 1 begins 0.5 s later.
  const auto groups =
    groupSymbolStrokes({ stroke(Pen::Symbol, { 0.0, 2.0, 5.0 }), stroke(Pen::Symbol, { 5.5, 6.0 }) });
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].strokes, (Indices{ 0, 1 }));
}

TEST(SymbolGroups, PauseAfterABaseStrokeDoesNotSplit)
{
  // The rule is about a pause after a `symbol` stroke.
  const auto groups =
    groupSymbolStrokes({ stroke(Pen::Base, { 0.0, 0.5 }), stroke(Pen::Symbol, { 3.0, 3.5 }) });
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].strokes, (Indices{ 0, 1 }));
}

TEST(SymbolGroups, WithoutTimesThereIsNoPause)
{
  const auto groups = groupSymbolStrokes({ stroke(Pen::Symbol, { 0.0, 0.5 }), stroke(Pen::Symbol) });
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].strokes, (Indices{ 0, 1 }));
}

TEST(SymbolGroups, ChangeOfGroupKeyStartsANewGroup)
{
  const auto groups = groupSymbolStrokes({ stroke(Pen::Symbol, {}, 1), stroke(Pen::Base, {}, 1),
    stroke(Pen::Symbol, {}, 2), stroke(Pen::Symbol, {}, 2), stroke(Pen::Symbol, {}, 1) });
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].strokes, (Indices{ 0, 1 }));
  EXPECT_EQ(groups[1].strokes, (Indices{ 2, 3 }));
  EXPECT_EQ(groups[2].strokes, (Indices{ 4 }));
}

TEST(SymbolGroups, EqualGroupKeysDoNotJoinAcrossAPause)
{
  const auto groups = groupSymbolStrokes(
    { stroke(Pen::Symbol, { 0.0, 0.5 }, 4), stroke(Pen::Symbol, { 5.0, 5.5 }, 4) });
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].strokes, (Indices{ 0 }));
  EXPECT_EQ(groups[1].strokes, (Indices{ 1 }));
}

TEST(SymbolGroups, AngleStrokesRightAfterAGroupAttachToIt)
{
  const auto groups = groupSymbolStrokes({ stroke(Pen::Symbol), stroke(Pen::Base), stroke(Pen::Angle),
    stroke(Pen::Angle), stroke(Pen::Symbol), stroke(Pen::Angle) });
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].strokes, (Indices{ 0, 1 }));
  EXPECT_EQ(groups[0].angleStrokes, (Indices{ 2, 3 }));
  // The angle strokes ended the first group: the next symbol stroke is a new one.
  EXPECT_EQ(groups[1].strokes, (Indices{ 4 }));
  EXPECT_EQ(groups[1].angleStrokes, (Indices{ 5 }));
}

TEST(SymbolGroups, AngleStrokeWithoutASymbolBeforeIsAttachedToNothing)
{
  {
    const auto groups = groupSymbolStrokes({ stroke(Pen::Angle), stroke(Pen::Symbol) });
    ASSERT_EQ(groups.size(), 1u);
    EXPECT_EQ(groups[0].strokes, (Indices{ 1 }));
    EXPECT_TRUE(groups[0].angleStrokes.empty());
  }
  {
    const auto groups = groupSymbolStrokes({ stroke(Pen::Contact), stroke(Pen::Angle) });
    EXPECT_TRUE(groups.empty());
  }
  {
    // Not right after the group: a contact stroke came between.
    const auto groups =
      groupSymbolStrokes({ stroke(Pen::Symbol), stroke(Pen::Contact), stroke(Pen::Angle) });
    ASSERT_EQ(groups.size(), 1u);
    EXPECT_EQ(groups[0].strokes, (Indices{ 0 }));
    EXPECT_TRUE(groups[0].angleStrokes.empty());
  }
}
}
