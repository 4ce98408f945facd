// The contacts graph's edge grid (EdgeGrid.h): its cells over the map; a
// box query sees every edge listed in its cells once, however many cells
// the edge spans, and no edge far from it; a removed edge is gone from
// every cell, whichever halfedge removes it; a segment's cells are walked
// in order from its start, neighbour to neighbour, with growing exit
// parameters, clipped to the map, stopping when asked; the grid of a copy
// of the arrangement lists the copy's halfedges, cell for cell.
#include "EdgeGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

using namespace geosketch;
using namespace geosketch::contacts;

namespace
{
const Box2 Map{ 0, 0, 1000, 500 };

/// An arrangement of separate segments, each inserted into the grid.
struct Segments
{
  Arrangement arrangement;
  EdgeGrid grid{ Map };
  std::vector<Halfedge> edges;
  Halfedge add(const Point2& a, const Point2& b)
  {
    Halfedge h = arrangement.insert_in_face_interior(Curve(exact(a), exact(b)), arrangement.unbounded_face());
    grid.insert(h);
    edges.push_back(h);
    return h;
  }
};

std::multiset<const void*> visited(const EdgeGrid& grid, double x0, double y0, double x1, double y1)
{
  std::multiset<const void*> seen;
  grid.visit(x0, y0, x1, y1, [&](Halfedge h) { seen.insert(&*h); });
  return seen;
}
}

TEST(EdgeGrid, CellsCoverTheMap)
{
  const EdgeGrid grid(Map);
  EXPECT_EQ(grid.columns(), 256);
  EXPECT_EQ(grid.rows(), 128);
  EXPECT_DOUBLE_EQ(grid.cellSize(), 1000.0 / 256);
  const EdgeGrid tall(Box2{ -5, -5, 5, 995 });
  EXPECT_EQ(tall.columns(), 3); // (10 of 1000 / 256)
  EXPECT_EQ(tall.rows(), 256);
  EXPECT_THROW(EdgeGrid(Box2{ 1, 1, 1, 1 }), std::invalid_argument);
  EXPECT_THROW(EdgeGrid(Box2{ 0, 0, std::numeric_limits<double>::infinity(), 1 }), std::invalid_argument);
  EXPECT_THROW(EdgeGrid(Box2{ 0, 0, std::nan(""), 1 }), std::invalid_argument);
}

TEST(EdgeGrid, ABoxSeesEachEdgeOnceAndOnlyNearOnes)
{
  // (An edge is listed in every cell of its bounding box: a long one across
  // the map, along a row of cells.)
  Segments s;
  const Halfedge across = s.add({ 1, 250.5 }, { 999, 251 });
  const Halfedge corner = s.add({ 900, 10 }, { 950, 30 });
  const Halfedge small = s.add({ 100, 400 }, { 101, 401 });
  // The whole map: each edge once (the long one is listed in 256 cells).
  EXPECT_EQ(visited(s.grid, 0, 0, 1000, 500), (std::multiset<const void*>{ &*across, &*corner, &*small }));
  // Near the middle of the long edge: it alone.
  EXPECT_EQ(visited(s.grid, 499, 249, 501, 251), (std::multiset<const void*>{ &*across }));
  EXPECT_TRUE(visited(s.grid, 499, 255, 501, 257).empty());
  // The corner edge's box, and a box beside it but more than a cell away.
  EXPECT_EQ(visited(s.grid, 920, 15, 925, 20), (std::multiset<const void*>{ &*corner }));
  EXPECT_TRUE(visited(s.grid, 920, 60, 925, 70).empty());
  // Outside the map (beyond a cell of slack): nothing.
  EXPECT_TRUE(visited(s.grid, 2000, 0, 2100, 500).empty());
  // A box that only touches the small edge's cell.
  EXPECT_EQ(visited(s.grid, 101.5, 401.5, 102, 402), (std::multiset<const void*>{ &*small }));
}

TEST(EdgeGrid, RemovedEdgesAreGoneFromEveryCell)
{
  Segments s;
  const Halfedge a = s.add({ 10, 10 }, { 600, 300 });
  const Halfedge b = s.add({ 20, 400 }, { 700, 450 });
  s.grid.remove(a->twin()); // (either halfedge names the edge)
  for (int j = 0; j < s.grid.rows(); ++j)
    for (int i = 0; i < s.grid.columns(); ++i)
      for (Halfedge h : s.grid.cell(i, j))
        ASSERT_TRUE(h != a && h != a->twin()) << "cell " << i << " " << j;
  EXPECT_EQ(visited(s.grid, 0, 0, 1000, 500), (std::multiset<const void*>{ &*b }));
  s.grid.remove(b);
  EXPECT_TRUE(visited(s.grid, 0, 0, 1000, 500).empty());
  s.grid.insert(b->twin());
  EXPECT_EQ(visited(s.grid, 0, 0, 1000, 500), (std::multiset<const void*>{ &*b->twin() }));
}

TEST(EdgeGrid, ASegmentsCellsAreWalkedInOrder)
{
  Segments s;
  const EdgeGrid& grid = s.grid;
  const double size = grid.cellSize();
  const Point2 a(3.3, 487.1), b(871.9, 12.4);
  std::vector<std::pair<int, int>> cells;
  std::vector<double> exits;
  grid.walkCells(a, b,
    [&](int i, int j, double exitT)
    {
      cells.push_back({ i, j });
      exits.push_back(exitT);
      return true;
    });
  ASSERT_FALSE(cells.empty());
  EXPECT_EQ(cells.front(), std::make_pair(0, 124));
  EXPECT_EQ(cells.back(), std::make_pair(static_cast<int>(871.9 / size), static_cast<int>(12.4 / size)));
  EXPECT_EQ(exits.back(), 1.0);
  for (std::size_t k = 1; k < cells.size(); ++k)
  {
    EXPECT_EQ(std::abs(cells[k].first - cells[k - 1].first) + std::abs(cells[k].second - cells[k - 1].second), 1) << k;
    EXPECT_LE(exits[k - 1], exits[k]);
  }
  // Every point of the segment lies in a cell walked, the cell walked
  // where the segment is at that parameter.
  const std::set<std::pair<int, int>> walked(cells.begin(), cells.end());
  for (int n = 0; n <= 1000; ++n)
  {
    const double t = n / 1000.0;
    const Point2 p = a + t * (b - a);
    const std::pair<int, int> c(static_cast<int>(p.x() / size), static_cast<int>(p.y() / size));
    EXPECT_EQ(walked.count(c), 1u) << t;
    const std::size_t at = static_cast<std::size_t>(std::lower_bound(exits.begin(), exits.end(), t) - exits.begin());
    if (at < cells.size() && std::abs(exits[at] - t) > 1e-9 && (at == 0 || std::abs(exits[at - 1] - t) > 1e-9))
      EXPECT_EQ(cells[at], c) << t;
  }
  // Stopped after three cells when asked.
  int calls = 0;
  grid.walkCells(a, b, [&](int, int, double) { return ++calls < 3; });
  EXPECT_EQ(calls, 3);
  // walk hands over each of those cells' lists, in the same order: an edge
  // across the segment is in the cells about where it crosses.
  const Halfedge across = s.add({ 430, 100 }, { 440, 400 });
  std::vector<std::size_t> with;
  std::size_t k = 0;
  grid.walk(a, b,
    [&](const std::vector<Halfedge>& cell, double exitT)
    {
      EXPECT_EQ(exitT, exits[k]);
      EXPECT_EQ(&cell, &grid.cell(cells[k].first, cells[k].second));
      if (std::find(cell.begin(), cell.end(), across) != cell.end())
        with.push_back(k);
      ++k;
      return true;
    });
  EXPECT_EQ(k, cells.size());
  ASSERT_FALSE(with.empty());
  for (std::size_t w : with)
    EXPECT_TRUE(cells[w].first * size >= 430 - size && cells[w].first * size <= 440 + size) << cells[w].first;
}

TEST(EdgeGrid, WalksAreClippedToTheMap)
{
  const EdgeGrid grid(Map);
  std::vector<double> exits;
  std::vector<std::pair<int, int>> cells;
  // From outside, through the map, beyond it: from where it enters, to
  // where it leaves (t at the map's right side).
  grid.walkCells(Point2(-100, 250.5), Point2(1100, 250.5),
    [&](int i, int j, double exitT)
    {
      cells.push_back({ i, j });
      exits.push_back(exitT);
      return true;
    });
  ASSERT_EQ(cells.size(), 256u);
  EXPECT_EQ(cells.front(), std::make_pair(0, 64));
  EXPECT_EQ(cells.back(), std::make_pair(255, 64));
  EXPECT_NEAR(exits.back(), 1100.0 / 1200, 1e-12);
  // Wholly outside: no cell.
  int calls = 0;
  grid.walkCells(Point2(-100, -10), Point2(1100, -20), [&](int, int, double) { return ++calls, true; });
  EXPECT_EQ(calls, 0);
}

TEST(EdgeGrid, TheGridOfACopyListsTheCopysHalfedges)
{
  // (Crossing segments: CGAL splits them where they cross.)
  Arrangement arrangement;
  for (const auto& [a, b] : { std::pair<Point2, Point2>{ { 1, 1 }, { 999, 499 } }, { { 900, 10 }, { 950, 30 } }, { { 20, 400 }, { 700, 20 } } })
    CGAL::insert(arrangement, Curve(exact(a), exact(b)));
  ASSERT_EQ(arrangement.number_of_edges(), 5u);
  EdgeGrid original(Map);
  for (auto e = arrangement.edges_begin(); e != arrangement.edges_end(); ++e)
    original.insert(e);
  Arrangement copy(arrangement);
  std::map<const void*, Halfedge> copyOf;
  auto b = copy.halfedges_begin();
  for (auto a = arrangement.halfedges_begin(); a != arrangement.halfedges_end(); ++a, ++b)
    copyOf[&*a] = b;
  const EdgeGrid grid = original.translated([&](Halfedge h) { return copyOf.at(&*h); });
  ASSERT_EQ(grid.columns(), original.columns());
  ASSERT_EQ(grid.rows(), original.rows());
  std::size_t listed = 0;
  for (int j = 0; j < grid.rows(); ++j)
    for (int i = 0; i < grid.columns(); ++i)
    {
      const auto& was = original.cell(i, j);
      const auto& is = grid.cell(i, j);
      ASSERT_EQ(was.size(), is.size());
      for (std::size_t k = 0; k < was.size(); ++k)
      {
        EXPECT_TRUE(is[k] == copyOf.at(&*was[k]));
        EXPECT_EQ(approx(is[k]->source()->point()), approx(was[k]->source()->point()));
        EXPECT_EQ(approx(is[k]->target()->point()), approx(was[k]->target()->point()));
      }
      listed += is.size();
    }
  EXPECT_GT(listed, 500u);
  // Its queries see the copy's edges.
  std::size_t seen = 0;
  grid.visit(0, 0, 1000, 500,
    [&](Halfedge h)
    {
      ++seen;
      bool ours = false;
      for (auto e = copy.halfedges_begin(); e != copy.halfedges_end(); ++e)
        ours = ours || Halfedge(e) == h;
      EXPECT_TRUE(ours);
    });
  EXPECT_EQ(seen, arrangement.number_of_edges());
}
