// Stroke processing (PolylineFilters.h): length, equidistant resampling,
// Chaikin / reverse Chaikin, the stroke pipeline and its spacing.
#include "PolylineFilters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace geosketch
{
namespace
{
void expectNear(const Point2& actual, const Point2& expected, double tolerance)
{
  EXPECT_NEAR(actual.x(), expected.x(), tolerance) << "expected (" << expected.transpose() << ")";
  EXPECT_NEAR(actual.y(), expected.y(), tolerance) << "expected (" << expected.transpose() << ")";
}

void expectPolylineNear(const Polyline2& actual, const Polyline2& expected, double tolerance)
{
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i)
  {
    SCOPED_TRACE("point " + std::to_string(i));
    expectNear(actual[i], expected[i], tolerance);
  }
}

Polyline2 randomCurve(std::size_t count, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-100.0, 100.0);
  Polyline2 out;
  for (std::size_t i = 0; i < count; ++i)
    out.emplace_back(coordinate(rng), coordinate(rng));
  return out;
}

/// Largest distance of a point from the x axis.
double maxDeviationFromXAxis(const Polyline2& points)
{
  double m = 0.0;
  for (const auto& p : points)
    m = std::max(m, std::abs(p.y()));
  return m;
}
}

// --- polylineLength --------------------------------------------------------

TEST(PolylineFilters, LengthOfOpenAndClosedPolylines)
{
  // 3-4-5 triangle legs.
  const Polyline2 open = { { 0, 0 }, { 3, 4 }, { 3, 10 } };
  EXPECT_DOUBLE_EQ(polylineLength(open), 5.0 + 6.0);
  const Polyline2 triangle = { { 0, 0 }, { 3, 0 }, { 3, 4 } };
  EXPECT_DOUBLE_EQ(polylineLength(triangle), 7.0);
  EXPECT_DOUBLE_EQ(polylineLength(triangle, true), 12.0);
  const Polyline2 square = { { 0, 0 }, { 2, 0 }, { 2, 2 }, { 0, 2 } };
  EXPECT_DOUBLE_EQ(polylineLength(square, true), 8.0);
  EXPECT_DOUBLE_EQ(polylineLength(square), 6.0);
  EXPECT_EQ(polylineLength({}), 0.0);
  EXPECT_EQ(polylineLength({ { 5, 5 } }), 0.0);
  EXPECT_EQ(polylineLength({ { 1, 1 }, { 1, 1 } }), 0.0);
}

// --- resampleEquidistant ---------------------------------------------------

TEST(PolylineFilters, ResampleStraightSegment)
{
  const Polyline2 line = { { 0, 0 }, { 10, 0 } };
  // spacing 3: ceil(10/3) = 4 intervals of 2.5
  expectPolylineNear(resampleEquidistant(line, 3.0),
    { { 0, 0 }, { 2.5, 0 }, { 5, 0 }, { 7.5, 0 }, { 10, 0 } }, 1e-12);
  // spacing 2.5 divides the length: 4 intervals, not 5
  expectPolylineNear(resampleEquidistant(line, 2.5),
    { { 0, 0 }, { 2.5, 0 }, { 5, 0 }, { 7.5, 0 }, { 10, 0 } }, 1e-12);
  // spacing 2: 5 intervals
  expectPolylineNear(resampleEquidistant(line, 2.0),
    { { 0, 0 }, { 2, 0 }, { 4, 0 }, { 6, 0 }, { 8, 0 }, { 10, 0 } }, 1e-12);
}

TEST(PolylineFilters, ResampleCountIsCeilOfLengthOverSpacingPlusOne)
{
  // A diagonal of length 10: (0,0) to (6,8).
  const Polyline2 line = { { 0, 0 }, { 6, 8 } };
  const struct
  {
    double spacing;
    std::size_t count;
  } cases[] = { { 0.3, 35 }, { 0.7, 16 }, { 1.0, 11 }, { 2.5, 5 }, { 3.0, 5 }, { 9.99, 3 },
    { 10.0, 2 }, { 11.0, 2 }, { 1000.0, 2 } };
  for (const auto& c : cases)
  {
    SCOPED_TRACE("spacing " + std::to_string(c.spacing));
    const Polyline2 out = resampleEquidistant(line, c.spacing);
    EXPECT_EQ(out.size(), c.count);
    ASSERT_GE(out.size(), 2u);
    EXPECT_EQ(out.front(), line.front());
    EXPECT_EQ(out.back(), line.back());
  }
}

TEST(PolylineFilters, ResampleCountWhenSpacingDividesTheLength)
{
  // In doubles 2.1 / 0.7 = 3.0000000000000004 and 2.1 / 0.3 = 7.000000000000001;
  // the spacing divides the length, so 3 and 7 intervals.
  const Polyline2 line = { { 0, 0 }, { 2.1, 0 } };
  EXPECT_EQ(resampleEquidistant(line, 0.7).size(), 4u);
  EXPECT_EQ(resampleEquidistant(line, 0.3).size(), 8u);
}

TEST(PolylineFilters, ResampleFollowsCornersAtEqualArcLength)
{
  // Length 8, spacing 1.5: ceil(5.33) = 6 intervals of 4/3 along the path.
  const Polyline2 corner = { { 0, 0 }, { 4, 0 }, { 4, 4 } };
  const double t = 4.0 / 3.0;
  expectPolylineNear(resampleEquidistant(corner, 1.5),
    { { 0, 0 }, { t, 0 }, { 2 * t, 0 }, { 4, 0 }, { 4, t }, { 4, 2 * t }, { 4, 4 } }, 1e-12);
}

TEST(PolylineFilters, ResampleKeepsEndpointsAndSpacingOnAStraightLine)
{
  // A straight line drawn with irregular, collinear vertices.
  const Polyline2 line = { { 1, 2 }, { 1.3, 2.4 }, { 4, 6 }, { 4.03, 6.04 }, { 7, 10 } };
  const double length = 10.0; // (1,2) to (7,10)
  ASSERT_NEAR(polylineLength(line), length, 1e-12);
  for (double spacing : { 0.37, 1.0, 2.2, 4.9 })
  {
    SCOPED_TRACE("spacing " + std::to_string(spacing));
    const Polyline2 out = resampleEquidistant(line, spacing);
    const std::size_t intervals = out.size() - 1;
    EXPECT_EQ(intervals, static_cast<std::size_t>(std::ceil(length / spacing)));
    EXPECT_EQ(out.front(), line.front());
    EXPECT_EQ(out.back(), line.back());
    EXPECT_NEAR(polylineLength(out), length, 1e-9);
    for (std::size_t i = 1; i < out.size(); ++i)
    {
      const double gap = (out[i] - out[i - 1]).norm();
      EXPECT_NEAR(gap, length / static_cast<double>(intervals), 1e-9);
      EXPECT_LE(gap, spacing + 1e-9);
      // on the line y = 2 + 4/3 (x - 1)
      EXPECT_NEAR(out[i].y(), 2.0 + 4.0 / 3.0 * (out[i].x() - 1.0), 1e-9);
    }
  }
}

TEST(PolylineFilters, ResampleIgnoresConsecutiveDuplicates)
{
  const Polyline2 withDuplicates = { { 0, 0 }, { 0, 0 }, { 5, 0 }, { 5, 0 }, { 5, 0 }, { 10, 0 },
    { 10, 0 } };
  expectPolylineNear(resampleEquidistant(withDuplicates, 5.0), { { 0, 0 }, { 5, 0 }, { 10, 0 } }, 1e-12);
  expectPolylineNear(resampleEquidistant(withDuplicates, 2.5),
    { { 0, 0 }, { 2.5, 0 }, { 5, 0 }, { 7.5, 0 }, { 10, 0 } }, 1e-12);
  // Two distinct points hidden among duplicates still give a two-point output.
  const Polyline2 two = { { 1, 1 }, { 1, 1 }, { 1, 1 }, { 2, 1 } };
  EXPECT_EQ(resampleEquidistant(two, 100.0), (Polyline2{ { 1, 1 }, { 2, 1 } }));
  // No two distinct points: a single point.
  EXPECT_EQ(resampleEquidistant({ { 3, 3 }, { 3, 3 } }, 1.0).size(), 1u);
}

// --- chaikin / reverseChaikin ---------------------------------------------

TEST(PolylineFilters, ChaikinCutsCornersAtQuarters)
{
  const Polyline2 coarse = { { 0, 0 }, { 4, 0 }, { 4, 4 } };
  expectPolylineNear(chaikin(coarse), { { 0, 0 }, { 1, 0 }, { 3, 0 }, { 4, 1 }, { 4, 3 }, { 4, 4 } }, 1e-15);
  // Closed: every segment, including the closing one, is cut; no ends kept.
  const Polyline2 triangle = { { 0, 0 }, { 4, 0 }, { 0, 4 } };
  expectPolylineNear(chaikin(triangle, true),
    { { 1, 0 }, { 3, 0 }, { 3, 1 }, { 1, 3 }, { 0, 3 }, { 0, 1 } }, 1e-15);
}

TEST(PolylineFilters, ReverseChaikinOfEquallySpacedPointsOnALine)
{
  // f_k = (k, 0), k = 0..9; c0 = 0 and c4 = 9 are kept; the normal equations
  // 1.25 c_j + 0.375 (c_{j-1} + c_{j+1}) = f_{2j-1}/4 + 3 f_{2j}/4 + 3 f_{2j+1}/4 + f_{2j+2}/4 = 4j + 1
  // give c1 = 4 - 0.3 c2, c3 = 7.7 - 0.3 c2, 1.025 c2 = 4.6125: c = (0, 2.65, 4.5, 6.35, 9).
  Polyline2 fine;
  for (int k = 0; k < 10; ++k)
    fine.emplace_back(k, 0);
  expectPolylineNear(
    reverseChaikin(fine), { { 0, 0 }, { 2.65, 0 }, { 4.5, 0 }, { 6.35, 0 }, { 9, 0 } }, 1e-12);
}

TEST(PolylineFilters, ReverseChaikinInvertsChaikinOnOpenCurves)
{
  // Hand example: the square's corners come back.
  const Polyline2 square = { { 0, 0 }, { 4, 0 }, { 4, 4 }, { 0, 4 } };
  const Polyline2 fine = chaikin(square);
  ASSERT_EQ(fine.size(), 8u);
  expectPolylineNear(reverseChaikin(fine), square, 1e-12);

  for (unsigned seed : { 1u, 2u, 3u })
  {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Polyline2 coarse = randomCurve(20, seed);
    const Polyline2 subdivided = chaikin(coarse);
    ASSERT_EQ(subdivided.size(), 40u);
    expectPolylineNear(reverseChaikin(subdivided), coarse, 1e-12);
  }
}

TEST(PolylineFilters, ReverseChaikinInvertsChaikinOnClosedCurves)
{
  for (unsigned seed : { 4u, 5u })
  {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Polyline2 coarse = randomCurve(20, seed);
    const Polyline2 subdivided = chaikin(coarse, true);
    ASSERT_EQ(subdivided.size(), 40u);
    const Polyline2 back = reverseChaikin(subdivided, true);
    ASSERT_EQ(back.size(), coarse.size());
    // Cyclically equal: some rotation of `back` matches `coarse`.
    bool matched = false;
    for (std::size_t shift = 0; shift < coarse.size() && !matched; ++shift)
    {
      bool all = true;
      for (std::size_t i = 0; i < coarse.size() && all; ++i)
        all = (back[(i + shift) % back.size()] - coarse[i]).norm() <= 1e-12;
      matched = all;
    }
    EXPECT_TRUE(matched) << "reverseChaikin(chaikin(c, true), true) is no rotation of c";
  }
}

TEST(PolylineFilters, ReverseChaikinLeavesShortInputUnchanged)
{
  const Polyline2 seven = randomCurve(7, 9);
  EXPECT_EQ(reverseChaikin(seven), seven);
  EXPECT_EQ(reverseChaikin(seven, true), seven);
  const Polyline2 two = { { 0, 0 }, { 1, 1 } };
  EXPECT_EQ(reverseChaikin(two), two);
  // Eight points are enough to be reduced.
  EXPECT_LT(reverseChaikin(randomCurve(8, 9)).size(), 8u);
}

// --- processStroke ---------------------------------------------------------

TEST(PolylineFilters, ProcessStrokeWithoutLevelsIsResampling)
{
  const Polyline2 stroke = { { 0, 0 }, { 3, 1 }, { 7, -2 }, { 12, 4 } };
  EXPECT_EQ(processStroke(stroke, 0.5, 0), resampleEquidistant(stroke, 0.5));
}

TEST(PolylineFilters, ProcessStrokeKeepsTheEnds)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  Polyline2 stroke;
  for (int i = 0; i <= 200; ++i)
    stroke.emplace_back(2.0 * i + 0.3 * noise(rng), 50.0 + 10.0 * std::sin(i / 20.0) + noise(rng));
  const Polyline2 out = processStroke(stroke, 0.5);
  ASSERT_GE(out.size(), 2u);
  EXPECT_EQ(out.front(), stroke.front());
  EXPECT_EQ(out.back(), stroke.back());
  // Four levels reduce the super-sampled count by about 2^4.
  const std::size_t sampled = resampleEquidistant(stroke, 0.5).size();
  EXPECT_GT(out.size(), sampled / 20);
  EXPECT_LT(out.size(), sampled / 12);
}

TEST(PolylineFilters, ProcessStrokeKeepsAStraightLineStraight)
{
  const Polyline2 line = { { 0, 0 }, { 10, 5 }, { 100, 50 }, { 200, 100 } };
  const Polyline2 out = processStroke(line, 1.0);
  ASSERT_GE(out.size(), 3u);
  for (const auto& p : out)
    EXPECT_NEAR(p.y(), 0.5 * p.x(), 1e-9);
}

TEST(PolylineFilters, ProcessStrokeRemovesSampleToSampleJitter)
{
  // A line along x with a zigzag of +-0.5 from one vertex to the next, both
  // ends on the line. Every segment is sqrt(2) long, so resampling at sqrt(2)
  // puts the samples on the zigzag's vertices; the reverse Chaikin rule
  // (-1/4, 3/4, 3/4, -1/4) cancels an alternating +-a exactly.
  const double end = std::sqrt(1.75); // x extent of the first and last segment
  Polyline2 stroke = { { 0, 0 } };
  for (int i = 1; i < 1000; ++i)
    stroke.emplace_back(end + (i - 1), i % 2 ? 0.5 : -0.5);
  stroke.emplace_back(stroke.back().x() + end, 0.0);
  const double before = maxDeviationFromXAxis(stroke);
  ASSERT_EQ(before, 0.5);
  const Polyline2 out = processStroke(stroke, std::sqrt(2.0));
  EXPECT_EQ(out.front(), stroke.front());
  EXPECT_EQ(out.back(), stroke.back());
  const double after = maxDeviationFromXAxis(out);
  EXPECT_LE(after, before / 3.0) << "before " << before << ", after " << after;
}

TEST(PolylineFilters, ProcessStrokeReducesRandomNoise)
{
  // A straight line along x drawn with random jitter in y of at most 1 unit
  // at each input point (one point per unit), processed at one unit spacing
  // (map-sketch.md: super-sampled, then "de-noised (reverse Chaikin, four times)").
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  Polyline2 stroke;
  for (int i = 0; i <= 1000; ++i)
    stroke.emplace_back(i, (i == 0 || i == 1000) ? 0.0 : noise(rng));
  const double before = maxDeviationFromXAxis(stroke);
  ASSERT_GT(before, 0.9);
  const Polyline2 out = processStroke(stroke, 1.0);
  EXPECT_EQ(out.front(), stroke.front());
  EXPECT_EQ(out.back(), stroke.back());
  const double after = maxDeviationFromXAxis(out);
  // The least-squares reverse Chaikin projects the curve on smoother curves:
  // measured 0.999 -> 0.588 (max) here. (The local reversal rule
  // -1/4, 3/4, 3/4, -1/4 instead amplifies such noise, to 1.64.)
  EXPECT_LE(after, before / 1.5) << "max deviation from the line: before " << before
                                 << ", after processStroke " << after;
  auto rms = [](const Polyline2& p)
  {
    double sum = 0.0;
    for (const auto& q : p)
      sum += q.y() * q.y();
    return std::sqrt(sum / p.size());
  };
  EXPECT_LE(rms(out), rms(stroke) / 2.0) << "rms " << rms(stroke) << " -> " << rms(out);
}

// --- strokeSpacing ---------------------------------------------------------

TEST(PolylineFilters, StrokeSpacingFromZoomOrMapSize)
{
  Box2 wide;
  wide.xmin = 0;
  wide.ymin = 0;
  wide.xmax = 2000;
  wide.ymax = 1000;
  EXPECT_DOUBLE_EQ(strokeSpacing(wide, nullptr), 2.0); // 2000 / 1000 pixels
  Box2 tall;
  tall.xmin = -100;
  tall.ymin = 50;
  tall.xmax = 200;
  tall.ymax = 650;
  EXPECT_DOUBLE_EQ(strokeSpacing(tall, nullptr), 0.6); // height 600 is the larger side
  const double zoom = 0.25;
  EXPECT_DOUBLE_EQ(strokeSpacing(wide, &zoom), 0.25);
  const double coarse = 7.5;
  EXPECT_DOUBLE_EQ(strokeSpacing(tall, &coarse), 7.5);
}
}

namespace geosketch
{
TEST(PolylineFilters, AbsurdSpacingsAreBounded)
{
  // Fuzz findings: a denormal zoom made length/spacing infinite before the cap.
  const Polyline2 stroke = { { 0, 0 }, { 1000, 0 } };
  const Polyline2 capped = resampleEquidistant(stroke, 1e-320);
  EXPECT_EQ(capped.size(), MaximumResampledPoints + 1);
  EXPECT_EQ(capped.back(), stroke.back());
  // The stroke spacing never goes below 1e-5 of the map diagonal.
  const Box2 map{ 0, 0, 1000, 1000 };
  const double tiny = 1e-9;
  EXPECT_DOUBLE_EQ(strokeSpacing(map, &tiny), map.diagonal() * 1e-5);
  const double normal = 2.0;
  EXPECT_DOUBLE_EQ(strokeSpacing(map, &normal), 2.0);
}
}

TEST(PolylineFilters, SimplifyDropsPointsWithinTheToleranceAndKeepsCorners)
{
  using geosketch::Point2;
  using geosketch::Polyline2;
  using geosketch::simplifyPolyline;
  Polyline2 jittered;
  for (int i = 0; i <= 100; ++i)
    jittered.emplace_back(i, (i % 2 ? 0.3 : -0.3) + (i > 50 ? (i - 50) * 1.0 : 0.0));
  const Polyline2 simple = simplifyPolyline(jittered, 1.0);
  ASSERT_EQ(simple.size(), 3u); // the ends and the corner at x = 50
  EXPECT_EQ(simple.front(), jittered.front());
  EXPECT_EQ(simple.back(), jittered.back());
  EXPECT_NEAR(simple[1].x(), 50.0, 1.0);
  for (const Point2& p : jittered)
  {
    // Every point within the tolerance of the simplified polyline.
    double best = 1e300;
    EXPECT_LT(geosketch::nearestSegment(simple, p, &best), simple.size() - 1);
    EXPECT_LE(best, 1.0);
  }
  // (The nearest segment and the distance to it.)
  double d = 0;
  EXPECT_EQ(geosketch::nearestSegment(simple, Point2(90, 60), &d), 1u);
  EXPECT_NEAR(d, geosketch::segmentDistance(simple[1], simple[2], Point2(90, 60)), 1e-12);
  EXPECT_NEAR(geosketch::segmentDistance(Point2(0, 0), Point2(10, 0), Point2(5, 3)), 3.0, 1e-12);
  EXPECT_NEAR(geosketch::segmentDistance(Point2(0, 0), Point2(10, 0), Point2(13, 4)), 5.0, 1e-12);
  EXPECT_EQ(geosketch::nearestSegment({ Point2(1, 1), Point2(1, 1) }, Point2(0, 0)), 2u); // (no segment of any length)
  EXPECT_EQ(simplifyPolyline(jittered, 0.0), jittered);
  EXPECT_EQ(simplifyPolyline({ Point2(0, 0), Point2(1, 1) }, 5.0).size(), 2u);
}
