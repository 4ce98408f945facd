// The contacts graph: every rule of map-sketch.md, trimming, the choice of
// the new region, closed curves, T-junction unconformities (the paper's
// Fig. 8 and Fig. 11 cases), nested unconformities, rollback on rejection.
// Curves are given already processed, so the geometry is exact.
#include "ContactGraph.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace geosketch;

namespace
{
const Box2 Map{ 0, 0, 1000, 1000 };

Polyline2 line(Point2 a, Point2 b, int n = 20)
{
  Polyline2 out;
  for (int i = 0; i <= n; ++i)
    out.push_back(a + (b - a) * (double(i) / n));
  return out;
}

Polyline2 circle(Point2 c, double r, int n = 64, double gap = 0.0)
{
  Polyline2 out;
  for (int i = 0; i < n; ++i)
  {
    const double a = (2 * M_PI - gap) * i / (n - 1);
    out.push_back(c + r * Point2(std::cos(a), std::sin(a)));
  }
  return out;
}

std::string rockAt(const ContactGraph& g, double x, double y)
{
  auto l = g.locate({ x, y });
  return l ? l->rock : std::string("-");
}

double totalArea(const ContactGraph& g)
{
  double a = 0;
  for (const auto& r : g.regions())
    a += r.area;
  return a;
}

const SeriesNode* seriesOfRock(const std::vector<SeriesNode>& series, const std::string& rock)
{
  for (const auto& s : series)
    for (const auto& r : s.rocks)
      if (r == rock)
        return &s;
  return nullptr;
}
}

TEST(ContactGraph, StartsAsTheBaseRock)
{
  ContactGraph g(Map, "A");
  EXPECT_EQ(rockAt(g, 500, 500), "A");
  EXPECT_EQ(rockAt(g, 1500, 500), "-");
  ASSERT_EQ(g.regions().size(), 1u);
  EXPECT_NEAR(g.regions()[0].area, 1e6, 1e-6);
  ASSERT_EQ(g.series().size(), 1u);
  EXPECT_EQ(g.series()[0].rocks, std::vector<std::string>{ "A" });
}

TEST(ContactGraph, DefaultRegionIsTheSmaller)
{
  ContactGraph g(Map, "A");
  auto r = g.insertContact(0, line({ 600, -10 }, { 600, 1010 }), "B");
  ASSERT_TRUE(r.accepted) << r.message;
  EXPECT_EQ(rockAt(g, 800, 500), "B"); // east: 400 wide, the smaller
  EXPECT_EQ(rockAt(g, 200, 500), "A");
  EXPECT_NEAR(totalArea(g), 1e6, 1e-6);
}

TEST(ContactGraph, SideChoosesTheRegion)
{
  for (Side side : { Side::Left, Side::Right })
  {
    ContactGraph g(Map, "A");
    // Drawn northwards: left is west, right is east.
    auto r = g.insertContact(0, line({ 600, -10 }, { 600, 1010 }), "B", side);
    ASSERT_TRUE(r.accepted) << r.message;
    EXPECT_EQ(rockAt(g, 200, 500), side == Side::Left ? "B" : "A");
    EXPECT_EQ(rockAt(g, 800, 500), side == Side::Left ? "A" : "B");
  }
}

TEST(ContactGraph, TrimsBetweenTheFirstTwoIntersections)
{
  ContactGraph g(Map, "A");
  ASSERT_TRUE(g.insertContact(0, line({ -10, 500 }, { 1010, 500 }), "B").accepted);
  // Starts outside, crosses the south edge (first), stroke 0 (second), then
  // overshoots to the north edge: kept from y=0 to y=500 only.
  auto r = g.insertContact(1, line({ 300, -50 }, { 300, 1050 }, 22), "C", Side::Left);
  ASSERT_TRUE(r.accepted) << r.message;
  ASSERT_GE(r.kept.size(), 2u);
  EXPECT_NEAR(r.kept.front().y(), 0.0, 1e-9);
  EXPECT_NEAR(r.kept.back().y(), 500.0, 1e-9);
  EXPECT_NEAR(r.kept.back().x(), 300.0, 1e-9);
  EXPECT_EQ(rockAt(g, 100, 200), "C");
  EXPECT_EQ(rockAt(g, 100, 800), "B"); // north half untouched
  EXPECT_EQ(rockAt(g, 600, 200), "A");
}

TEST(ContactGraph, OutsideMap)
{
  ContactGraph g(Map, "A");
  auto r = g.insertContact(0, line({ 1100, 0 }, { 1500, 1000 }), "B");
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.rule, ContactRule::OutsideMap);
}

TEST(ContactGraph, SelfIntersection)
{
  ContactGraph g(Map, "A");
  // A figure eight inside the map, crossing itself at (500, 500).
  Polyline2 eight;
  for (int i = 0; i <= 80; ++i)
  {
    const double t = -0.5 * M_PI + 0.2 + (2 * M_PI - 0.4) * i / 80.0;
    eight.emplace_back(500 + 200 * std::sin(t), 500 + 100 * std::sin(2 * t));
  }
  auto r = g.insertContact(0, eight, "B");
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.rule, ContactRule::SelfIntersection);
  // Rule order: self-intersection is reported before single-intersection.
  Polyline2 crossing = { { -10, 500 }, { 400, 500 }, { 300, 600 }, { 300, 400 } };
  EXPECT_EQ(g.insertContact(1, crossing, "B").rule, ContactRule::SelfIntersection);
}

TEST(ContactGraph, SingleIntersection)
{
  ContactGraph g(Map, "A");
  auto r = g.insertContact(0, line({ -10, 500 }, { 400, 500 }), "B");
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.rule, ContactRule::SingleIntersection);
}

TEST(ContactGraph, OpenCurve)
{
  ContactGraph g(Map, "A");
  auto r = g.insertContact(0, line({ 100, 500 }, { 800, 500 }), "B");
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.rule, ContactRule::OpenCurve);
  // A nearly closed curve whose gap is above 2% of the diagonal is open.
  const double diag = std::sqrt(2.0) * 1000;
  auto wide = circle({ 500, 500 }, 200, 64, 0.03 * diag / 200);
  EXPECT_EQ(g.insertContact(1, wide, "B").rule, ContactRule::OpenCurve);
}

TEST(ContactGraph, ClosedCurveIsAnIsland)
{
  ContactGraph g(Map, "A");
  const double diag = std::sqrt(2.0) * 1000;
  // Gap of 1% of the diagonal: closed.
  auto r = g.insertContact(0, circle({ 500, 500 }, 200, 64, 0.01 * diag / 200), "C");
  ASSERT_TRUE(r.accepted) << r.message;
  EXPECT_TRUE(r.closedLoop);
  EXPECT_EQ(rockAt(g, 500, 500), "C");
  EXPECT_EQ(rockAt(g, 50, 50), "A");
  EXPECT_NEAR(totalArea(g), 1e6, 1e-6);
  // A loop drawn clockwise around the island: the island stays a hole of it.
  Polyline2 around = circle({ 500, 500 }, 350);
  std::reverse(around.begin(), around.end());
  ASSERT_TRUE(g.insertContact(1, around, "D").accepted);
  EXPECT_EQ(rockAt(g, 500, 500), "C");
  EXPECT_EQ(rockAt(g, 500, 780), "D");
  EXPECT_EQ(rockAt(g, 20, 20), "A");
  bool holed = false;
  for (const auto& region : g.regions())
    if (region.rock == "D")
      holed = region.rings.size() == 2;
  EXPECT_TRUE(holed);
  ASSERT_EQ(g.series().size(), 1u); // no T junction: one series
}

TEST(ContactGraph, LoopOverdrawnAtItsStartIsClosed)
{
  ContactGraph g(Map, "A");
  // Ends just past its start, crossing its first segment.
  Polyline2 loop;
  for (int i = 0; i < 64; ++i)
  {
    const double a = 2 * M_PI * i / 64.0;
    loop.emplace_back(500 + 200 * std::cos(a), 500 + 200 * std::sin(a));
  }
  loop.emplace_back(690, 505);
  loop.emplace_back(715, 512);
  auto r = g.insertContact(0, loop, "C");
  ASSERT_TRUE(r.accepted) << r.message;
  EXPECT_TRUE(r.closedLoop);
  EXPECT_EQ(rockAt(g, 500, 500), "C");
  // A real crossing far from the ends is still a self-intersection.
  Polyline2 knot = { { 100, 100 }, { 400, 400 }, { 400, 100 }, { 100, 400 }, { 100, 800 } };
  EXPECT_EQ(g.insertContact(1, knot, "D").rule, ContactRule::SelfIntersection);
}

TEST(ContactGraph, RockAdjacentToItselfIsRejectedAndUndone)
{
  ContactGraph g(Map, "A");
  ASSERT_TRUE(g.insertContact(0, line({ 600, -10 }, { 600, 1010 }), "B").accepted);
  const std::size_t edges = g.edgeCount();
  auto r = g.insertContact(1, line({ 800, -10 }, { 800, 1010 }), "B");
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.rule, ContactRule::RockAdjacentToItself);
  EXPECT_EQ(g.edgeCount(), edges);
  EXPECT_EQ(rockAt(g, 900, 500), "B");
  EXPECT_EQ(g.regions().size(), 2u);
  // Both limbs of a fold: the same rock in regions that do not touch.
  ASSERT_TRUE(g.insertContact(2, line({ 300, -10 }, { 300, 1010 }), "B").accepted);
  EXPECT_EQ(rockAt(g, 100, 500), "B");
  EXPECT_EQ(rockAt(g, 450, 500), "A");
  EXPECT_NEAR(totalArea(g), 1e6, 1e-6);
}

TEST(ContactGraph, TJunctionMakesAnUnconformityFig8)
{
  // Fig. 8: C closed by contact 0; the A-B contact ends against it at t.
  ContactGraph g(Map, "A");
  ASSERT_TRUE(g.insertContact(0, line({ -10, 700 }, { 1010, 700 }), "C").accepted);
  ASSERT_TRUE(g.insertContact(1, line({ 500, -10 }, { 500, 750 }), "B", Side::Right).accepted);
  EXPECT_EQ(rockAt(g, 800, 300), "B");
  EXPECT_EQ(rockAt(g, 500, 900), "C");
  const auto series = g.series();
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[0].id, 0);
  EXPECT_EQ(series[0].rocks, (std::vector<std::string>{ "A", "B" }));
  EXPECT_FALSE(series[0].parent);
  EXPECT_EQ(series[1].rocks, std::vector<std::string>{ "C" });
  EXPECT_EQ(series[1].parent, 0);
  EXPECT_EQ(series[1].unconformity, 0);
  int unconformities = 0;
  for (const auto& c : g.contacts())
  {
    EXPECT_EQ(c.unconformity, c.stroke == 0);
    unconformities += c.unconformity;
  }
  EXPECT_GE(unconformities, 1);
}

TEST(ContactGraph, UnconformityInThreeStepsFig11)
{
  ContactGraph g(Map, "Shale");
  // Step 1: one contact, two rocks, one series.
  ASSERT_TRUE(g.insertContact(0, line({ -10, 400 }, { 1010, 650 }), "Sandstone", Side::Left).accepted);
  ASSERT_EQ(g.series().size(), 1u);
  // Step 2: a contact ending against it makes it an unconformity.
  ASSERT_TRUE(g.insertContact(1, line({ 400, -10 }, { 450, 800 }), "Limestone", Side::Right).accepted);
  auto series = g.series();
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(seriesOfRock(series, "Sandstone")->parent, seriesOfRock(series, "Shale")->id);
  EXPECT_EQ(seriesOfRock(series, "Sandstone")->unconformity, 0);
  EXPECT_EQ(seriesOfRock(series, "Limestone"), seriesOfRock(series, "Shale"));
  // Step 3: more rocks in both series.
  ASSERT_TRUE(g.insertContact(2, line({ -10, 850 }, { 1010, 900 }), "Conglomerate", Side::Left).accepted);
  ASSERT_TRUE(g.insertContact(3, line({ 800, -10 }, { 820, 750 }), "Dolomite", Side::Right).accepted);
  series = g.series();
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(seriesOfRock(series, "Conglomerate"), seriesOfRock(series, "Sandstone"));
  EXPECT_EQ(seriesOfRock(series, "Dolomite"), seriesOfRock(series, "Shale"));
}

TEST(ContactGraph, NestedUnconformities)
{
  ContactGraph g(Map, "A");
  ASSERT_TRUE(g.insertContact(0, line({ -10, 800 }, { 1010, 800 }), "Y2").accepted);
  // Ends against stroke 0: stroke 0 becomes an unconformity.
  ASSERT_TRUE(g.insertContact(1, line({ -10, 500 }, { 520, 830 }), "Y1").accepted);
  // Ends against stroke 1: stroke 1 becomes an unconformity too.
  ASSERT_TRUE(g.insertContact(2, line({ 200, -10 }, { 200, 700 }), "B", Side::Left).accepted);
  const auto series = g.series();
  ASSERT_EQ(series.size(), 3u);
  const SeriesNode* root = seriesOfRock(series, "A");
  const SeriesNode* y1 = seriesOfRock(series, "Y1");
  const SeriesNode* y2 = seriesOfRock(series, "Y2");
  ASSERT_TRUE(root && y1 && y2);
  EXPECT_EQ(root, seriesOfRock(series, "B"));
  EXPECT_EQ(root->id, 0);
  EXPECT_FALSE(root->parent);
  EXPECT_EQ(y1->parent, root->id);
  EXPECT_EQ(y1->unconformity, 1);
  // Y2 overlies both the root and Y1: its parent is the younger, Y1.
  EXPECT_EQ(y2->parent, y1->id);
  EXPECT_EQ(y2->unconformity, 0);
}

TEST(ContactGraph, RockInTwoSeries)
{
  ContactGraph g(Map, "A");
  ASSERT_TRUE(g.insertContact(0, line({ -10, 700 }, { 1010, 700 }), "C").accepted);
  ASSERT_TRUE(g.insertContact(1, line({ 500, -10 }, { 500, 750 }), "B", Side::Right).accepted);
  // C is the younger series now; an island of C in the older series is not allowed.
  auto r = g.insertContact(2, circle({ 200, 300 }, 100), "C");
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.rule, ContactRule::RockInTwoSeries);
  EXPECT_EQ(rockAt(g, 200, 300), "A");

  // The same through a new unconformity: an island of D south, a D region
  // north, then a contact that ends on the north contact.
  ContactGraph h(Map, "A");
  ASSERT_TRUE(h.insertContact(0, line({ -10, 700 }, { 1010, 700 }), "D").accepted);
  ASSERT_TRUE(h.insertContact(1, circle({ 200, 300 }, 100), "D").accepted);
  ASSERT_EQ(h.series().size(), 1u);
  const std::size_t edges = h.edgeCount();
  auto t = h.insertContact(2, line({ 500, -10 }, { 500, 750 }), "B", Side::Right);
  EXPECT_FALSE(t.accepted);
  EXPECT_EQ(t.rule, ContactRule::RockInTwoSeries);
  EXPECT_EQ(h.edgeCount(), edges);
  EXPECT_EQ(h.series().size(), 1u); // stroke 0 is not an unconformity after the undo
  EXPECT_EQ(rockAt(h, 800, 300), "A");
  // The graph still takes valid strokes.
  ASSERT_TRUE(h.insertContact(3, line({ -10, 100 }, { 1010, 100 }), "E").accepted);
  EXPECT_NEAR(totalArea(h), 1e6, 1e-6);
}

TEST(ContactGraph, JoiningTwoSeparateContactsClosesNothing)
{
  ContactGraph g(Map, "A");
  ASSERT_TRUE(g.insertContact(0, circle({ 500, 500 }, 100), "C").accepted);
  // From the west edge to the island: no region is closed.
  auto r = g.insertContact(1, line({ -10, 500 }, { 450, 500 }), "B");
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.rule, ContactRule::SingleIntersection);
  EXPECT_EQ(g.regions().size(), 2u);
}

TEST(ContactGraph, RaysAndNeighbours)
{
  ContactGraph g(Map, "A");
  ASSERT_TRUE(g.insertContact(0, line({ 600, -10 }, { 600, 1010 }), "B").accepted);
  auto east = g.firstCrossing({ 200, 500 }, { 1, 0 });
  ASSERT_TRUE(east);
  EXPECT_FALSE(east->mapBoundary);
  EXPECT_EQ(east->rock, "B");
  EXPECT_NEAR(east->distance, 400.0, 1e-9);
  auto west = g.firstCrossing({ 200, 500 }, { -1, 0 });
  ASSERT_TRUE(west);
  EXPECT_TRUE(west->mapBoundary);
  const auto pairs = g.conformableNeighbours(0);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], (std::pair<std::string, std::string>{ "A", "B" }));
}

TEST(ContactGraph, CrossingThroughAVertexCountsOnce)
{
  ContactGraph g(Map, "A");
  ASSERT_TRUE(g.insertContact(0, line({ -10, 500 }, { 1010, 500 }, 102), "B").accepted);
  // Passes exactly through the map corner (0, 0) and the graph vertex at (500, 500)?
  // The diagonal from (-10,-10) hits the corner first, then stroke 0 at (500, 500).
  auto r = g.insertContact(1, line({ -10, -10 }, { 1010, 1010 }, 102), "C", Side::Right);
  ASSERT_TRUE(r.accepted) << r.message;
  EXPECT_NEAR(r.kept.front().x(), 0.0, 1e-9);
  EXPECT_NEAR(r.kept.back().x(), 500.0, 1e-9);
  EXPECT_NEAR(totalArea(g), 1e6, 1e-6);
}

TEST(ContactGraph, ContactAlongAnExistingContactClosesNothing)
{
  ContactGraph g(Map, "A");
  const Polyline2 first = line({ -10, 500 }, { 1010, 500 }, 102);
  ASSERT_TRUE(g.insertContact(0, first, "B").accepted);
  const std::size_t edges = g.edgeCount();
  // The same contact again (fuzz finding: CGAL assertion before the fix).
  auto again = g.insertContact(1, first, "C");
  EXPECT_FALSE(again.accepted);
  EXPECT_EQ(again.rule, ContactRule::SingleIntersection);
  // Along the map's south edge: the kept part is not inside the map.
  auto edge = g.insertContact(2, line({ -10, 0 }, { 1010, 0 }, 102), "C");
  EXPECT_FALSE(edge.accepted);
  EXPECT_EQ(edge.rule, ContactRule::OutsideMap);
  EXPECT_EQ(g.edgeCount(), edges);
  EXPECT_NEAR(totalArea(g), 1e6, 1e-6);
}
