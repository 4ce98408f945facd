// Section caps: loops filled by the even-odd rule on their own points, with
// the constrained Delaunay triangulation; bad loops are refused.
#include "SectionCaps.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace geosketch;

namespace
{
using Segments = std::vector<std::pair<std::int64_t, std::int64_t>>;

/// Signed area of the triangles (counter-clockwise positive).
double area(const std::vector<Point2>& p, const std::vector<std::array<std::int64_t, 3>>& triangles)
{
  double a = 0;
  for (const auto& t : triangles)
  {
    const Point2 u = p[t[1]] - p[t[0]], v = p[t[2]] - p[t[0]];
    a += 0.5 * (u.x() * v.y() - u.y() * v.x());
  }
  return a;
}

void loop(std::vector<Point2>& points, Segments& segments, std::vector<Point2> corners)
{
  const auto first = static_cast<std::int64_t>(points.size());
  for (std::size_t k = 0; k < corners.size(); ++k)
  {
    points.push_back(corners[k]);
    segments.emplace_back(first + static_cast<std::int64_t>(k), first + static_cast<std::int64_t>((k + 1) % corners.size()));
  }
}
}

TEST(SectionCaps, ASquareWithAHoleAndAnIslandInIt)
{
  std::vector<Point2> points;
  Segments segments;
  loop(points, segments, { { 0, 0 }, { 10, 0 }, { 10, 10 }, { 0, 10 } });
  loop(points, segments, { { 2, 2 }, { 8, 2 }, { 8, 8 }, { 2, 8 } }); // a hole
  loop(points, segments, { { 4, 4 }, { 6, 4 }, { 6, 6 }, { 4, 6 } }); // filled again
  const auto caps = capSection(points, segments);
  EXPECT_NEAR(area(points, caps), 100 - 36 + 4, 1e-12);
  for (const auto& t : caps)
    for (const auto v : t)
      EXPECT_LT(v, 12);
}

TEST(SectionCaps, AThinSliverBesideALongEdgeIsFilled)
{
  // A section 1 km long and 3 m high whose top has points 2 cm apart (what
  // vtkContourTriangulator gives up on).
  std::vector<Point2> points;
  Segments segments;
  loop(points, segments, { { 0, 0 }, { 1000, 0 }, { 1000, 3 }, { 112.105, 3 }, { 112.078, 3 }, { 112.05, 3 }, { 0, 3 } });
  const auto caps = capSection(points, segments);
  EXPECT_NEAR(area(points, caps), 3000, 1e-9);
  EXPECT_EQ(caps.size(), 5u);
}

TEST(SectionCaps, LoopsThatAreNotSimpleAreRefused)
{
  std::vector<Point2> points;
  Segments segments;
  loop(points, segments, { { 0, 0 }, { 10, 10 }, { 10, 0 }, { 0, 10 } }); // a bow tie
  EXPECT_THROW(capSection(points, segments), std::invalid_argument);
  points.clear(), segments.clear();
  loop(points, segments, { { 0, 0 }, { 10, 0 }, { 10, 10 } });
  loop(points, segments, { { 0, 0 }, { -10, 0 }, { -10, -10 } }); // touching at a point given twice
  EXPECT_THROW(capSection(points, segments), std::invalid_argument);
  EXPECT_TRUE(capSection({}, {}).empty());
}
