// Age order inside a series from each structure type (map-sketch.md).
#include "AgeOrder.h"
#include "MapInterpretation.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace geosketch;

namespace
{
Stroke contact(Polyline2 points, const std::string& rock, Side side = Side::Unspecified)
{
  Stroke s;
  s.pen = Pen::Contact;
  s.points = std::move(points);
  s.rock = rock;
  s.side = side;
  return s;
}

Polyline2 vertical(double x)
{
  return { { x, -20 }, { x, 500 }, { x, 1020 } };
}

Polyline2 loop(Point2 c, double r)
{
  Polyline2 out;
  for (int i = 0; i < 90; ++i)
  {
    const double a = 2 * M_PI * i / 90.0;
    out.push_back(c + r * Point2(std::cos(a), std::sin(a)));
  }
  return out;
}

MapDocument base()
{
  MapDocument doc;
  doc.map.bounds = { 0, 0, 1000, 1000 };
  doc.map.bottom = -400;
  doc.map.baseRock = "A";
  return doc;
}

Structure dipStrike(Point2 at, double dip, double direction)
{
  Structure s;
  s.type = StructureType::DipStrike;
  s.at = at;
  s.dip = dip;
  s.dipDirection = direction;
  return s;
}

/// Stripes A | B | C from west to east.
MapDocument stripes()
{
  MapDocument doc = base();
  doc.strokes.push_back(contact(vertical(400), "B", Side::Right));
  doc.strokes.push_back(contact(vertical(700), "C", Side::Right));
  return doc;
}

/// C | B | A | B | C: A in the core along x = 500.
MapDocument fold()
{
  MapDocument doc = base();
  doc.strokes.push_back(contact(vertical(350), "B", Side::Left));
  doc.strokes.push_back(contact(vertical(650), "B", Side::Right));
  doc.strokes.push_back(contact(vertical(150), "C", Side::Left));
  doc.strokes.push_back(contact(vertical(850), "C", Side::Right));
  return doc;
}

/// Concentric loops: A outside, B ring, C core at (500, 500).
MapDocument rings()
{
  MapDocument doc = base();
  doc.strokes.push_back(contact(loop({ 500, 500 }, 350), "B"));
  doc.strokes.push_back(contact(loop({ 500, 500 }, 150), "C"));
  return doc;
}

std::vector<std::string> order(const MapDocument& doc, bool* ordered = nullptr)
{
  const MapInterpretation result = interpretMap(doc);
  for (const auto& s : result.strokes)
    EXPECT_TRUE(s.accepted) << s.message;
  EXPECT_EQ(result.series.size(), 1u);
  if (ordered)
    *ordered = result.series.at(0).ordered;
  return result.series.at(0).rocks;
}

using Rocks = std::vector<std::string>;
}

TEST(AgeOrder, DipStrikeYoungerInTheDipDirection)
{
  MapDocument east = stripes();
  east.structures.push_back(dipStrike({ 550, 500 }, 30, 90));
  EXPECT_EQ(order(east), (Rocks{ "A", "B", "C" }));
  MapDocument west = stripes();
  west.structures.push_back(dipStrike({ 550, 500 }, 30, 270));
  EXPECT_EQ(order(west), (Rocks{ "C", "B", "A" }));
  // Given by strike (right-hand rule): strike 0 dips east.
  MapDocument strike = stripes();
  Structure s = dipStrike({ 200, 500 }, 20, 90);
  s.strike = 0.0;
  strike.structures.push_back(s);
  EXPECT_EQ(order(strike), (Rocks{ "A", "B", "C" }));
}

TEST(AgeOrder, FoldsOrderFromTheCore)
{
  for (StructureType type : { StructureType::Anticline, StructureType::Syncline })
  {
    MapDocument doc = fold();
    Structure s;
    s.type = type;
    s.trace = { { 500, -50 }, { 500, 1050 } };
    doc.structures.push_back(s);
    const Rocks expected =
      type == StructureType::Anticline ? Rocks{ "A", "B", "C" } : Rocks{ "C", "B", "A" };
    EXPECT_EQ(order(doc), expected) << structureTypeName(type);
  }
}

TEST(AgeOrder, DomeAndBasinOrderFromTheCentre)
{
  for (StructureType type : { StructureType::Dome, StructureType::Basin })
  {
    MapDocument doc = rings();
    Structure s;
    s.type = type;
    s.at = { 500, 500 };
    doc.structures.push_back(s);
    const Rocks expected =
      type == StructureType::Dome ? Rocks{ "C", "B", "A" } : Rocks{ "A", "B", "C" };
    EXPECT_EQ(order(doc), expected) << structureTypeName(type);
  }
}

TEST(AgeOrder, NothingDecidesIsUnordered)
{
  bool ordered = true;
  order(stripes(), &ordered);
  EXPECT_FALSE(ordered);
  // Horizontal beds give no direction; faults do not order rocks.
  MapDocument flat = stripes();
  flat.structures.push_back(dipStrike({ 550, 500 }, 0, 90));
  Structure fault;
  fault.type = StructureType::NormalFault;
  fault.trace = { { 0, 200 }, { 1000, 200 } };
  fault.dip = 60;
  fault.hangingWall = Side::Left;
  flat.structures.push_back(fault);
  const MapInterpretation result = interpretMap(flat);
  EXPECT_FALSE(result.series[0].ordered);
  for (const auto& r : result.rocks)
    EXPECT_FALSE(r.age);
  ASSERT_EQ(result.faults.size(), 1u);
  EXPECT_DOUBLE_EQ(result.faults[0].throwValue, 40.0); // 10% of top - bottom
}

TEST(AgeOrder, ContradictionIsReported)
{
  MapDocument doc = stripes();
  doc.structures.push_back(dipStrike({ 550, 300 }, 30, 90));
  doc.structures.push_back(dipStrike({ 550, 700 }, 30, 270));
  const MapInterpretation result = interpretMap(doc);
  EXPECT_FALSE(result.series[0].ordered);
  ASSERT_FALSE(result.errors.empty());
  EXPECT_EQ(result.errors[0].rule, "contradictory-structures");
  // A majority decides, with a warning.
  doc.structures.push_back(dipStrike({ 200, 500 }, 30, 90));
  const MapInterpretation majority = interpretMap(doc);
  EXPECT_TRUE(majority.series[0].ordered);
  EXPECT_EQ(majority.series[0].rocks, (Rocks{ "A", "B", "C" }));
  EXPECT_FALSE(majority.series[0].message.empty());
}

TEST(AgeOrder, GeneralAdjacencyNeedsAUniqueOrder)
{
  // A touches B, C and D (not a path): constraints decide or not.
  const Rocks rocks = { "A", "B", "C", "D" };
  const std::vector<std::pair<std::string, std::string>> neighbours = {
    { "A", "B" }, { "A", "C" }, { "A", "D" }
  };
  std::vector<AgeConstraint> some = { { "A", "B", 0, 0 }, { "B", "C", 0, 1 } };
  SeriesAgeOrder partial = orderSeries(rocks, neighbours, some);
  EXPECT_FALSE(partial.ordered);
  some.push_back({ "C", "D", 0, 2 });
  SeriesAgeOrder full = orderSeries(rocks, neighbours, some);
  ASSERT_TRUE(full.ordered);
  EXPECT_EQ(full.rocks, rocks);
  some.push_back({ "D", "A", 0, 3 });
  some.push_back({ "D", "A", 0, 4 });
  SeriesAgeOrder cycle = orderSeries(rocks, neighbours, some);
  EXPECT_FALSE(cycle.ordered);
  EXPECT_TRUE(cycle.contradictory);
}

TEST(AgeOrder, OneRockIsOrdered)
{
  SeriesAgeOrder o = orderSeries({ "A" }, {}, {});
  EXPECT_TRUE(o.ordered);
}

TEST(AgeOrder, FoldTraceFarBeyondTheMapIsClippedToIt)
{
  // Fuzz finding: a trace 2e9 long was sampled every 1/200 of the diagonal.
  MapDocument doc = fold();
  Structure s;
  s.type = StructureType::Anticline;
  s.trace = { { 500, -1e9 }, { 500, 1e9 } };
  doc.structures.push_back(s);
  EXPECT_EQ(order(doc), (Rocks{ "A", "B", "C" }));
}
