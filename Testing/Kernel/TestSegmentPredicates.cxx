// Exact segment predicates (SegmentPredicates.h).
#include "SegmentPredicates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace geosketch
{
namespace
{
/// The naive floating-point orientation determinant, kept from being fused
/// into FMAs so that it shows the rounding a naive implementation would see.
double naiveDeterminant(const Point2& a, const Point2& b, const Point2& c)
{
  volatile double left = (b.x() - a.x()) * (c.y() - a.y());
  volatile double right = (b.y() - a.y()) * (c.x() - a.x());
  return left - right;
}

int signOf(double v)
{
  return v > 0 ? 1 : (v < 0 ? -1 : 0);
}

/// Exact orientation for coordinates that are multiples of 2^-scaleBits with
/// magnitude below 2^(62 - scaleBits): scaled to integers, then evaluated in
/// 128-bit integer arithmetic.
int exactOrientation(const Point2& a, const Point2& b, const Point2& c, int scaleBits)
{
  auto scaled = [&](double v)
  {
    const double s = std::ldexp(v, scaleBits);
    EXPECT_EQ(std::floor(s), s) << v << " is not a multiple of 2^-" << scaleBits;
    EXPECT_LT(std::abs(s), std::ldexp(1.0, 62));
    return static_cast<__int128>(static_cast<long long>(s));
  };
  const __int128 ax = scaled(a.x()), ay = scaled(a.y()), bx = scaled(b.x()), by = scaled(b.y()),
                 cx = scaled(c.x()), cy = scaled(c.y());
  const __int128 det = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

// Three points near the line y = 0.1 x with coordinates up to 1e15 (y computed as
// 0.1 * x in doubles, so not exactly on the line). All are multiples of 1/64.
const Point2 LineA(0x1.428p+8, 0x1.02p+5);                                // (322.5, 32.25)
const Point2 LineB(0x1.c6bf526986988p+49, 0x1.6bcc41ee0546dp+46);         // ~(1.0e15, 1.0e14)
const Point2 LineC(0x1.10d931767dbdp+48, 0x1.b48eb58a62c8p+44);           // ~(3.0e14, 3.0e13)

// Kettner et al., "Classroom examples of robustness problems": p just off
// the diagonal through q and r. With u = 2^-53, p = (0.5 + 41u, 0.5 + 48u):
// det = (11.5 - 41u)(23.5 - 48u) - (11.5 - 48u)(23.5 - 41u) = 84u > 0.
const Point2 KettnerP(0x1.0000000000029p-1, 0x1.000000000003p-1);
const Point2 KettnerQ(12, 12);
const Point2 KettnerR(24, 24);

void expectPointNear(const std::optional<Point2>& actual, const Point2& expected)
{
  ASSERT_TRUE(actual.has_value());
  EXPECT_NEAR(actual->x(), expected.x(), 1e-12);
  EXPECT_NEAR(actual->y(), expected.y(), 1e-12);
}

using Pair = std::pair<std::size_t, std::size_t>;

/// O(n^2) reference for findSelfIntersection.
std::optional<Pair> bruteForceSelfIntersection(const Polyline2& points, bool closed)
{
  const std::size_t n = points.size();
  if (n < 3)
    return std::nullopt;
  const std::size_t segments = closed ? n : n - 1;
  auto end = [&](std::size_t i) { return points[(i + 1) % n]; };
  for (std::size_t i = 0; i < segments; ++i)
    for (std::size_t j = i + 1; j < segments; ++j)
    {
      const bool adjacent = j == i + 1 || (closed && i == 0 && j == segments - 1);
      if (adjacent)
      {
        const Point2 shared = j == i + 1 ? end(i) : points[i];
        const Point2 p = j == i + 1 ? points[i] : end(i);
        const Point2 q = j == i + 1 ? end(j) : points[j];
        if (orientation(p, shared, q) == 0 && (p - shared).dot(q - shared) > 0)
          return Pair(i, j);
      }
      else if (segmentsIntersect(points[i], end(i), points[j], end(j)))
        return Pair(i, j);
    }
  return std::nullopt;
}

/// findSelfIntersection of points, open and closed, against the reference;
/// counts the curves found crossing themselves and those not.
void expectSweepAgrees(const Polyline2& points, int trial, int& found, int& none)
{
  for (bool closed : { false, true })
  {
    SCOPED_TRACE("trial " + std::to_string(trial) + (closed ? " closed" : " open"));
    const auto expected = bruteForceSelfIntersection(points, closed);
    EXPECT_EQ(findSelfIntersection(points, closed), expected);
    (expected ? found : none)++;
  }
}
}

// --- orientation -----------------------------------------------------------

TEST(SegmentPredicates, OrientationSimpleCases)
{
  EXPECT_EQ(orientation({ 0, 0 }, { 1, 0 }, { 0, 1 }), 1);
  EXPECT_EQ(orientation({ 0, 0 }, { 1, 0 }, { 0, -1 }), -1);
  EXPECT_EQ(orientation({ 0, 0 }, { 1, 0 }, { 5, 0 }), 0);   // beyond b, on the line
  EXPECT_EQ(orientation({ 0, 0 }, { 1, 1 }, { -2, -2 }), 0); // behind a, on the line
  EXPECT_EQ(orientation({ 0, 0 }, { 0, 1 }, { 1, 0.5 }), -1);
  EXPECT_EQ(orientation({ 1, 1 }, { 1, 1 }, { 2, 3 }), 0); // degenerate line
}

TEST(SegmentPredicates, OrientationIsExactWhereDoublesRound)
{
  // Kettner's case: naive evaluation gets the sign wrong.
  EXPECT_EQ(exactOrientation(KettnerP, KettnerQ, KettnerR, 53), 1);
  EXPECT_EQ(signOf(naiveDeterminant(KettnerP, KettnerQ, KettnerR)), -1)
    << "the case should defeat naive floating point";
  EXPECT_EQ(orientation(KettnerP, KettnerQ, KettnerR), 1);
  EXPECT_EQ(orientation(KettnerQ, KettnerR, KettnerP), 1);
  EXPECT_EQ(orientation(KettnerQ, KettnerP, KettnerR), -1);

  // Points near y = 0.1 x with huge coordinates: naive evaluation says "on the line".
  EXPECT_EQ(exactOrientation(LineA, LineB, LineC, 6), -1);
  EXPECT_EQ(signOf(naiveDeterminant(LineA, LineB, LineC)), 0)
    << "the case should defeat naive floating point";
  EXPECT_EQ(orientation(LineA, LineB, LineC), -1);
  EXPECT_EQ(orientation(LineB, LineA, LineC), 1);
  EXPECT_EQ(orientation(LineC, LineA, LineB), -1);
}

// --- segmentsIntersect -----------------------------------------------------

TEST(SegmentPredicates, SegmentsIntersectCases)
{
  // crossing
  EXPECT_TRUE(segmentsIntersect({ 0, 0 }, { 2, 2 }, { 0, 2 }, { 2, 0 }));
  // touching at an endpoint of both
  EXPECT_TRUE(segmentsIntersect({ 0, 0 }, { 1, 1 }, { 1, 1 }, { 2, 0 }));
  // an endpoint of one on the interior of the other (T junction)
  EXPECT_TRUE(segmentsIntersect({ 0, 0 }, { 4, 0 }, { 1, 0 }, { 1, 5 }));
  // collinear, overlapping
  EXPECT_TRUE(segmentsIntersect({ 0, 0 }, { 2, 0 }, { 1, 0 }, { 3, 0 }));
  // collinear, one inside the other
  EXPECT_TRUE(segmentsIntersect({ 0, 0 }, { 10, 10 }, { 3, 3 }, { 4, 4 }));
  // collinear, disjoint
  EXPECT_FALSE(segmentsIntersect({ 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 0 }));
  // parallel
  EXPECT_FALSE(segmentsIntersect({ 0, 0 }, { 1, 0 }, { 0, 1 }, { 1, 1 }));
  // the lines cross at (1.5, 1.5), outside both segments
  EXPECT_FALSE(segmentsIntersect({ 0, 0 }, { 1, 1 }, { 3, 0 }, { 2, 1 }));
  // the line of one crosses the other, but the segment stops short
  EXPECT_FALSE(segmentsIntersect({ 0, 0 }, { 4, 0 }, { 1, 1 }, { 1, 0.001 }));
  // symmetric in its arguments
  EXPECT_TRUE(segmentsIntersect({ 2, 0 }, { 0, 2 }, { 2, 2 }, { 0, 0 }));
}

TEST(SegmentPredicates, SegmentsIntersectIsExactNearDegeneracy)
{
  // LineC lies (exactly) just right of LineA->LineB, though naive arithmetic
  // puts it on the line, inside the segment's extent. A segment going from
  // LineC further right misses [LineA, LineB]; one going left crosses it.
  ASSERT_LT(LineA.x(), LineC.x());
  ASSERT_LT(LineC.x(), LineB.x());
  const Point2 below(LineC.x(), LineC.y() - 1000.0);
  const Point2 above(LineC.x(), LineC.y() + 1000.0);
  ASSERT_EQ(exactOrientation(LineA, LineB, below, 6), -1);
  ASSERT_EQ(exactOrientation(LineA, LineB, above, 6), 1);
  EXPECT_FALSE(segmentsIntersect(LineA, LineB, LineC, below));
  EXPECT_FALSE(segmentsIntersect(LineC, below, LineB, LineA));
  EXPECT_TRUE(segmentsIntersect(LineA, LineB, LineC, above));

  // Kettner's p lies 7 units of 2^-53 above the diagonal y = x: a vertical
  // segment from p upwards misses the diagonal segment, one downwards crosses it.
  const Point2 start(0.25, 0.25); // on the diagonal, before p
  EXPECT_FALSE(segmentsIntersect(start, KettnerR, KettnerP, { KettnerP.x(), 0.75 }));
  EXPECT_TRUE(segmentsIntersect(start, KettnerR, KettnerP, { KettnerP.x(), 0.25 }));
}

// --- segmentIntersectionPoint ----------------------------------------------

TEST(SegmentPredicates, SegmentIntersectionPoint)
{
  expectPointNear(segmentIntersectionPoint({ 0, 0 }, { 2, 2 }, { 0, 2 }, { 2, 0 }), { 1, 1 });
  expectPointNear(segmentIntersectionPoint({ 0, 0 }, { 4, 2 }, { 0, 2 }, { 4, 0 }), { 2, 1 });
  expectPointNear(segmentIntersectionPoint({ 0, 0 }, { 3, 1 }, { 0, 1 }, { 3, 0 }), { 1.5, 0.5 });
  // y = 3x meets y = 1 - x at x = 1/4
  expectPointNear(segmentIntersectionPoint({ 0, 0 }, { 1, 3 }, { 0, 1 }, { 1, 0 }), { 0.25, 0.75 });
  // touching at endpoints, T junction, collinear touching in one point
  expectPointNear(segmentIntersectionPoint({ 0, 0 }, { 1, 1 }, { 1, 1 }, { 3, 0 }), { 1, 1 });
  expectPointNear(segmentIntersectionPoint({ 0, 0 }, { 4, 0 }, { 1, 0 }, { 1, 5 }), { 1, 0 });
  expectPointNear(segmentIntersectionPoint({ 0, 0 }, { 1, 0 }, { 1, 0 }, { 2, 0 }), { 1, 0 });
  // no single point
  EXPECT_FALSE(segmentIntersectionPoint({ 0, 0 }, { 2, 0 }, { 1, 0 }, { 3, 0 })); // overlap
  EXPECT_FALSE(segmentIntersectionPoint({ 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 0 })); // collinear, apart
  EXPECT_FALSE(segmentIntersectionPoint({ 0, 0 }, { 1, 0 }, { 0, 1 }, { 1, 1 })); // parallel
  EXPECT_FALSE(segmentIntersectionPoint({ 0, 0 }, { 1, 1 }, { 3, 0 }, { 2, 1 })); // lines meet outside
}

// --- findSelfIntersection --------------------------------------------------

TEST(SegmentPredicates, FigureEightIsFound)
{
  // Segments 0 and 2 cross at the origin (segment 3 also touches segment 0 at
  // the start, but (0, 2) comes first).
  const Polyline2 eight = { { -10, -10 }, { 10, 10 }, { 10, -10 }, { -10, 10 }, { -10, -10 } };
  EXPECT_EQ(findSelfIntersection(eight), Pair(0, 2));
  // Without the last segment only the crossing remains.
  const Polyline2 z = { { -10, -10 }, { 10, 10 }, { 10, -10 }, { -10, 10 } };
  EXPECT_EQ(findSelfIntersection(z), Pair(0, 2));
}

TEST(SegmentPredicates, ZigzagAndStraightLinesHaveNone)
{
  EXPECT_FALSE(findSelfIntersection({ { 0, 0 }, { 1, 1 }, { 2, 0 }, { 3, 1 }, { 4, 0 }, { 5, 1 } }));
  // collinear continuation is no fold-back
  EXPECT_FALSE(findSelfIntersection({ { 0, 0 }, { 1, 0 }, { 2, 0 }, { 5, 0 } }));
  // fewer than three points
  EXPECT_FALSE(findSelfIntersection({ { 0, 0 }, { 1, 0 } }));
  EXPECT_FALSE(findSelfIntersection({}));
}

TEST(SegmentPredicates, FoldBackIsFound)
{
  // The stroke goes right and comes back along itself.
  EXPECT_EQ(findSelfIntersection({ { 0, 0 }, { 10, 0 }, { 4, 0 } }), Pair(0, 1));
  // Retracing the second segment partly: (10, 0) back towards (5, 5) on x + y = 10.
  EXPECT_EQ(findSelfIntersection({ { 0, 0 }, { 5, 5 }, { 10, 0 }, { 7, 3 } }), Pair(1, 2));
  // A sharp but not folded turn is fine.
  EXPECT_FALSE(findSelfIntersection({ { 0, 0 }, { 10, 0 }, { 4, 0.001 } }));
}

TEST(SegmentPredicates, TouchingAtTheEndOfAnEarlierSegmentIsFound)
{
  // Segment 3 (the vertical x = 4) passes through (4, 0), the end of segment 0
  // (x from 0 to 4) and the start of segment 1; the first pair is (0, 3).
  EXPECT_EQ(findSelfIntersection({ { 0, 0 }, { 4, 0 }, { 6, 3 }, { 4, 3 }, { 4, -2 } }), Pair(0, 3));
}

TEST(SegmentPredicates, ClosedSquareHasNone)
{
  const Polyline2 square = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  EXPECT_FALSE(findSelfIntersection(square, true));
  EXPECT_FALSE(findSelfIntersection(square, false));
}

TEST(SegmentPredicates, ClosedBowTieIsFound)
{
  const Polyline2 bowTie = { { 0, 0 }, { 1, 1 }, { 1, 0 }, { 0, 1 } };
  EXPECT_EQ(findSelfIntersection(bowTie, true), Pair(0, 2));
}

TEST(SegmentPredicates, ClosingSegmentCrossingTheCurveIsFound)
{
  // Open, the curve is simple; the closing segment (10,10) -> (0,0) crosses
  // segment 1 (the vertical x = 5) at (5, 5).
  const Polyline2 hook = { { 0, 0 }, { 5, -10 }, { 5, 10 }, { 10, 10 } };
  EXPECT_FALSE(findSelfIntersection(hook, false));
  EXPECT_EQ(findSelfIntersection(hook, true), Pair(1, 3));
}

TEST(SegmentPredicates, SweepAgreesWithBruteForce)
{
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> coordinate(0.0, 10.0);
  std::normal_distribution<double> step(0.0, 1.0);
  int found = 0, none = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    Polyline2 points;
    if (trial % 2 == 0)
    {
      // few points scattered in a square: almost always self-intersecting
      const int n = 4 + trial % 7;
      for (int i = 0; i < n; ++i)
        points.emplace_back(coordinate(rng), coordinate(rng));
    }
    else
    {
      // a drifting random walk: often simple
      Point2 p(0, 0);
      for (int i = 0; i < 60; ++i)
      {
        points.push_back(p);
        p += Point2(1.0 + 0.5 * step(rng), 2.0 * step(rng));
      }
    }
    expectSweepAgrees(points, trial, found, none);
  }
  // Both outcomes were exercised.
  EXPECT_GT(found, 50);
  EXPECT_GT(none, 50);
}

TEST(SegmentPredicates, ATallCurveIsSweptAlongItsHeight)
{
  // Curves taller than wide are swept along y (along x, a long vertical
  // stroke kept every segment active at once): random walks drifting up, and
  // a long straight vertical line, agree with the pairwise reference.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> step(-1, 1);
  int found = 0, none = 0;
  for (int trial = 0; trial < 200; ++trial)
  {
    Polyline2 points;
    Point2 p(0, 0);
    for (int i = 0; i < 60; ++i)
    {
      points.push_back(p);
      p += Point2(2.0 * step(rng), 1.0 + 0.5 * step(rng));
    }
    expectSweepAgrees(points, trial, found, none);
  }
  EXPECT_GT(found, 50);
  EXPECT_GT(none, 50);
  Polyline2 line;
  for (int i = 0; i <= 2000; ++i)
    line.emplace_back(600.0, 105.0 + 250.0 * i);
  EXPECT_FALSE(findSelfIntersection(line));
  line.emplace_back(600.0, 1000.0); // back down along itself: first over segment 3
  EXPECT_EQ(findSelfIntersection(line), Pair(3, 2000));
  EXPECT_EQ(findSelfIntersection(line), bruteForceSelfIntersection(line, false));
}

TEST(Geometry2, ClipSegmentToABox)
{
  const Box2 box{ 0, 0, 10, 10 };
  double t0 = -1, t1 = -1;
  // Crosses the box from x = -10 to x = 20 at y = 5: inside for t in [1/3, 2/3].
  ASSERT_TRUE(clipSegment(box, { -10, 5 }, { 20, 5 }, t0, t1));
  EXPECT_NEAR(t0, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(t1, 2.0 / 3.0, 1e-15);
  // Wholly inside.
  ASSERT_TRUE(clipSegment(box, { 1, 1 }, { 9, 2 }, t0, t1));
  EXPECT_EQ(t0, 0.0);
  EXPECT_EQ(t1, 1.0);
  // Outside, beside it, and a vertical segment outside.
  EXPECT_FALSE(clipSegment(box, { -5, -5 }, { -1, 20 }, t0, t1));
  EXPECT_FALSE(clipSegment(box, { 11, 0 }, { 11, 10 }, t0, t1));
  // Diagonal through a corner only: touches at one parameter.
  ASSERT_TRUE(clipSegment(box, { 5, -5 }, { 15, 5 }, t0, t1));
  EXPECT_NEAR(t0, 0.5, 1e-15);
  EXPECT_NEAR(t1, 0.5, 1e-15);
}
}
