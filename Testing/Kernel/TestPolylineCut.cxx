// The vertical cut along a polyline (PolylineCut.h): signed horizontal
// distance, positive on the right of the drawing direction, with the end
// segments continued as rays; answers worked out by hand, a brute-force
// reference for zig-zags and self-intersecting lines, gradients against
// finite differences, invalid input, the document's cut stroke.
#include "PolylineCut.h"

#include "DocumentError.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace geosketch
{
namespace
{
constexpr double Tolerance = 1e-12;
constexpr double Pi = 3.14159265358979323846;

double at(const PolylineCut& cut, double x, double y)
{
  return cut.value(Point2(x, y));
}

/// The gradient by central differences.
Point2 finiteDifference(const PolylineCut& cut, const Point2& q, double h = 1e-6)
{
  return Point2((cut.value(Point2(q + Point2(h, 0))) - cut.value(Point2(q - Point2(h, 0)))) / (2 * h),
    (cut.value(Point2(q + Point2(0, h))) - cut.value(Point2(q - Point2(0, h)))) / (2 * h));
}

/// Distance from q to the segment [a, b] (independent of the class).
double segmentDistance(const Point2& q, const Point2& a, const Point2& b)
{
  const double t = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (q - (a + t * (b - a))).norm();
}

/// Even-odd point in polygon (the classic crossing test, PNPOLY).
bool insidePolygon(const Polyline2& polygon, const Point2& q)
{
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
  {
    const Point2 &a = polygon[i], &b = polygon[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

/// The reference of the documented sign: the line with its rays cut at
/// radius ~R, closed by a polygonal arc turning clockwise from the last
/// ray's direction to the first ray's, outside the disc of radius R.
Polyline2 closedClockwise(const Polyline2& line, double R)
{
  const Point2 d0 = (line[0] - line[1]).normalized();
  const Point2 d1 = (line[line.size() - 1] - line[line.size() - 2]).normalized();
  Polyline2 polygon;
  polygon.push_back(line.front() + d0 * R);
  polygon.insert(polygon.end(), line.begin(), line.end());
  polygon.push_back(line.back() + d1 * R);
  const double beta = std::atan2(d1.y(), d1.x()), alpha = std::atan2(d0.y(), d0.x());
  double sweep = std::fmod(beta - alpha, 2 * Pi);
  if (sweep <= 0)
    sweep += 2 * Pi;
  for (int k = 1; k < 72; ++k)
  {
    const double angle = beta - sweep * k / 72.0;
    polygon.push_back(Point2(std::cos(angle), std::sin(angle)) * (1.5 * R));
  }
  return polygon;
}
} // namespace

TEST(PolylineCut, StraightLine)
{
  const PolylineCut cut({ { 0, 0 }, { 10, 0 } });
  EXPECT_FALSE(cut.selfIntersecting());
  EXPECT_NEAR(at(cut, 5, -3), 3.0,
    Tolerance); // right of the drawing direction: positive
  EXPECT_NEAR(at(cut, 5, 4), -4.0, Tolerance);
  EXPECT_NEAR(at(cut, 5, 0), 0.0, Tolerance);
  // Beyond the ends the rays continue the line.
  EXPECT_NEAR(at(cut, -50, -2), 2.0, Tolerance);
  EXPECT_NEAR(at(cut, 70, 7), -7.0, Tolerance);
  // z plays no part; the gradient is horizontal, the right-hand normal.
  Eigen::Vector3d g;
  EXPECT_NEAR(cut.value(Point3(5, -3, -250), &g), 3.0, Tolerance);
  EXPECT_NEAR((g - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, Tolerance);
  // Drawn the other way, the sides swap.
  const PolylineCut reversed({ { 10, 0 }, { 0, 0 } });
  EXPECT_NEAR(at(reversed, 5, -3), -3.0, Tolerance);
}

TEST(PolylineCut, LTurningLeft)
{
  // East, then north: the right-hand side is the outside of the corner.
  const PolylineCut cut({ { 0, 0 }, { 10, 0 }, { 10, 10 } });
  EXPECT_FALSE(cut.selfIntersecting());
  EXPECT_NEAR(at(cut, 13, -4), 5.0, Tolerance); // nearest the corner, outside
  EXPECT_NEAR(at(cut, 12, 5), 2.0, Tolerance);
  EXPECT_NEAR(at(cut, 5, -1), 1.0, Tolerance);
  EXPECT_NEAR(at(cut, 7, 6), -3.0, Tolerance);   // inside the corner
  EXPECT_NEAR(at(cut, 9, 1), -1.0, Tolerance);   // equally near both legs
  EXPECT_NEAR(at(cut, -10, 3), -3.0, Tolerance); // beyond the start
  EXPECT_NEAR(at(cut, -10, -3), 3.0, Tolerance);
  EXPECT_NEAR(at(cut, 7, 30), -3.0, Tolerance); // beyond the end
  EXPECT_NEAR(at(cut, 14, 30), 4.0, Tolerance);
  Point2 g;
  cut.value(Point2(13, -4), &g);
  EXPECT_NEAR((g - Point2(0.6, -0.8)).norm(), 0.0, Tolerance);
  // On the corner: the angle-bisector pseudo-normal.
  EXPECT_NEAR(cut.value(Point2(10, 0), &g), 0.0, Tolerance);
  EXPECT_NEAR((g - Point2(1, -1).normalized()).norm(), 0.0, Tolerance);
}

TEST(PolylineCut, V)
{
  // Down to (5, 0) and up again: the inside of the V is on the left.
  const PolylineCut cut({ { 0, 10 }, { 5, 0 }, { 10, 10 } });
  EXPECT_NEAR(at(cut, 5, -3), 3.0, Tolerance); // below the tip, nearest it
  EXPECT_NEAR(at(cut, 5, 5), -std::sqrt(5.0),
    Tolerance); // inside: |2x + y - 10| / sqrt(5)
  EXPECT_NEAR(at(cut, 5.2, -0.5), std::sqrt(0.04 + 0.25),
    Tolerance); // nearest the tip
  // Beyond the start, on the ray and beside it: the ray from (0, 10) toward
  // (-1, 2).
  EXPECT_NEAR(at(cut, -5, 20), 0.0, Tolerance);
  EXPECT_NEAR(at(cut, -3, 21), -std::sqrt(5.0),
    Tolerance); // (2, 1) off the ray, to its left
  EXPECT_NEAR(at(cut, -7, 19), std::sqrt(5.0), Tolerance);
  Point2 g;
  cut.value(Point2(5, 0), &g);
  EXPECT_NEAR((g - Point2(0, -1)).norm(), 0.0, Tolerance);
}

TEST(PolylineCut, HairpinThatDoublesBack)
{
  // East, north, back west: the channel between the arms (continued by the
  // two parallel rays) is on the left, everything around it on the right.
  const PolylineCut cut({ { 0, 0 }, { 10, 0 }, { 10, 2 }, { 0, 2 } });
  EXPECT_FALSE(cut.selfIntersecting());
  EXPECT_NEAR(at(cut, 5, 1), -1.0, Tolerance);
  EXPECT_NEAR(at(cut, -40, 1.5), -0.5, Tolerance);
  EXPECT_NEAR(at(cut, 5, -1), 1.0, Tolerance);
  EXPECT_NEAR(at(cut, 5, 3), 1.0, Tolerance);
  EXPECT_NEAR(at(cut, -40, 3), 1.0, Tolerance);
  EXPECT_NEAR(at(cut, 12, 1), 2.0, Tolerance);
  EXPECT_NEAR(at(cut, 13, 6), 5.0, Tolerance); // nearest the corner (10, 2)
}

TEST(PolylineCut, SelfIntersectionByTheEndRay)
{
  // A hook whose last segment points back down across the first: the end
  // ray crosses the first segment at (5, 0). Regions: the box
  // [5, 10] x [0, 5] and the quadrant x < 5, y < 0 are odd (positive), the
  // rest even. Beside the rays, far from the crossing, positive is right.
  const PolylineCut cut({ { 0, 0 }, { 10, 0 }, { 10, 5 }, { 5, 5 }, { 5, 2 } });
  EXPECT_TRUE(cut.selfIntersecting());
  EXPECT_NEAR(at(cut, 7.5, 2.5), 2.5, Tolerance);
  EXPECT_NEAR(at(cut, 2, -1), 1.0, Tolerance);
  EXPECT_NEAR(at(cut, 4, -100), 1.0, Tolerance);
  EXPECT_NEAR(at(cut, 6, -100), -1.0, Tolerance);
  EXPECT_NEAR(at(cut, 7, -1), -1.0, Tolerance);
  EXPECT_NEAR(at(cut, 2, 3), -3.0, Tolerance);
  EXPECT_NEAR(at(cut, -30, 1), -1.0, Tolerance);
  EXPECT_NEAR(at(cut, 12, 3), -2.0, Tolerance);
  // The sign flips across every piece, so the function is continuous: just
  // either side of the first segment inside the box.
  EXPECT_LT(at(cut, 7, -1e-6), 0.0);
  EXPECT_GT(at(cut, 7, 1e-6), 0.0);
}

TEST(PolylineCut, ConvergingRaysMeetFarAway)
{
  // The rays meet at (-9995, 0), far outside the polyline's box.
  const PolylineCut cut({ { 0, 0 }, { 5, 0 }, { 5, 10 }, { -5, 9.99 } });
  EXPECT_TRUE(cut.selfIntersecting());
  const Polyline2 polygon = closedClockwise(cut.points(), 1e6);
  for (const Point2& q : { Point2(0, 5), Point2(-20000, 1), Point2(-20000, -1), Point2(-5000, 5), Point2(8, 5) })
    EXPECT_EQ(at(cut, q.x(), q.y()) > 0, insidePolygon(polygon, q)) << q.transpose();
}

TEST(PolylineCut, ZigZagsAgainstReference)
{
  // x-monotone zig-zags with steep teeth: simple, so the right-hand side is
  // exactly "below the line" (the line runs east); the distance is the
  // nearest of the segments and the rays.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial)
  {
    Polyline2 line;
    double x = 0;
    for (int k = 0; k < 12; ++k)
    {
      line.emplace_back(x, (k % 2 ? 1.0 : -1.0) * (1 + 20 * unit(rng)));
      x += 0.2 + 3 * unit(rng);
    }
    const PolylineCut cut(line);
    ASSERT_FALSE(cut.selfIntersecting());
    const Point2 d0 = (line[0] - line[1]).normalized(), d1 = (line.back() - line[line.size() - 2]).normalized();
    for (int k = 0; k < 400; ++k)
    {
      const Point2 q(-15 + 70 * unit(rng), -40 + 80 * unit(rng));
      double yLine;
      if (q.x() < line.front().x())
        yLine = line.front().y() + (q.x() - line.front().x()) * d0.y() / d0.x();
      else if (q.x() >= line.back().x())
        yLine = line.back().y() + (q.x() - line.back().x()) * d1.y() / d1.x();
      else
      {
        std::size_t i = 0;
        while (line[i + 1].x() < q.x())
          ++i;
        const double t = (q.x() - line[i].x()) / (line[i + 1].x() - line[i].x());
        yLine = line[i].y() + t * (line[i + 1].y() - line[i].y());
      }
      double distance = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i + 1 < line.size(); ++i)
        distance = std::min(distance, segmentDistance(q, line[i], line[i + 1]));
      distance = std::min(distance, segmentDistance(q, line.front(), line.front() + d0 * 1e4));
      distance = std::min(distance, segmentDistance(q, line.back(), line.back() + d1 * 1e4));
      const double v = cut.value(q);
      ASSERT_NEAR(std::abs(v), distance, 1e-9) << "trial " << trial << " at " << q.transpose();
      if (distance > 1e-9)
        ASSERT_EQ(v > 0, q.y() < yLine) << "trial " << trial << " at " << q.transpose();
    }
  }
}

TEST(PolylineCut, SelfIntersectingLinesAgainstReference)
{
  // Random scribbles (they cross themselves): the sign is the even-odd rule
  // of the line closed clockwise at infinity, checked with PNPOLY on a
  // finite closing polygon far outside.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coordinate(0.0, 100.0);
  int crossing = 0;
  for (int trial = 0; trial < 30; ++trial)
  {
    Polyline2 line;
    for (int k = 0; k < 8; ++k)
      line.emplace_back(coordinate(rng), coordinate(rng));
    const PolylineCut cut(line);
    crossing += cut.selfIntersecting();
    // Rays that meet far away would need a larger closing polygon: skip them.
    const Point2 d0 = (line[0] - line[1]).normalized(), d1 = (line.back() - line[line.size() - 2]).normalized();
    const double denominator = d0.x() * d1.y() - d0.y() * d1.x();
    if (std::abs(denominator) < 1e-3)
      continue;
    const Polyline2 polygon = closedClockwise(line, 1e7);
    for (int k = 0; k < 300; ++k)
    {
      const Point2 q(-50 + 2 * coordinate(rng), -50 + 2 * coordinate(rng));
      const double v = cut.value(q);
      if (std::abs(v) > 1e-9)
        ASSERT_EQ(v > 0, insidePolygon(polygon, q)) << "trial " << trial << " at " << q.transpose();
    }
  }
  EXPECT_GT(crossing, 20); // the scribbles do exercise the even-odd rule
}

TEST(PolylineCut, GradientAgainstFiniteDifferences)
{
  const PolylineCut l({ { 0, 0 }, { 10, 0 }, { 10, 10 } });
  const PolylineCut v({ { 0, 10 }, { 5, 0 }, { 10, 10 } });
  const PolylineCut hook({ { 0, 0 }, { 10, 0 }, { 10, 5 }, { 5, 5 }, { 5, 2 } });
  struct Probe
  {
    const PolylineCut* cut;
    Point2 at;
  };
  const Probe probes[] = { { &l, { 13, -4 } }, { &l, { 12, 5 } }, { &l, { 7, 6 } }, { &l, { -10, 3 } },
    { &l, { 14, 30 } }, { &v, { 5, -3 } }, { &v, { 4, 5 } }, { &v, { -3, 21 } }, { &v, { 6.2, -1 } },
    { &hook, { 7.5, 1 } }, { &hook, { 2, -1 } }, { &hook, { 6, -50 } }, { &hook, { 11, 7 } } };
  for (const Probe& p : probes)
  {
    Point2 g;
    p.cut->value(p.at, &g);
    EXPECT_NEAR(g.norm(), 1.0, 1e-12) << p.at.transpose();
    EXPECT_NEAR((g - finiteDifference(*p.cut, p.at)).norm(), 0.0, 1e-6) << p.at.transpose();
    Eigen::Vector3d g3;
    p.cut->value(Point3(p.at.x(), p.at.y(), 42.0), &g3);
    EXPECT_EQ(g3.z(), 0.0);
    EXPECT_NEAR((g3.head<2>() - g).norm(), 0.0, 1e-15);
  }
}

TEST(PolylineCut, InvalidInput)
{
  EXPECT_THROW(PolylineCut(Polyline2{}), std::invalid_argument);
  EXPECT_THROW(PolylineCut({ { 1, 1 } }), std::invalid_argument);
  try
  {
    PolylineCut({ { 1, 1 }, { 1, 1 }, { 1, 1 } });
    FAIL() << "three copies of one point were accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("two distinct points"), std::string::npos) << e.what();
  }
  EXPECT_THROW(PolylineCut({ { 0, 0 }, { std::nan(""), 1 } }), std::invalid_argument);
  // Repeated points in a row are dropped; a repeat later on is kept.
  const PolylineCut cut({ { 0, 0 }, { 0, 0 }, { 10, 0 }, { 10, 0 }, { 10, 5 } });
  EXPECT_EQ(cut.points(), (Polyline2{ { 0, 0 }, { 10, 0 }, { 10, 5 } }));
}

TEST(PolylineCut, TheDocumentsCutStroke)
{
  MapDocument doc;
  doc.strokes.push_back({ Pen::Contact, { { 0, 0 }, { 1, 1 } } });
  EXPECT_FALSE(doc.cutLine());
  EXPECT_FALSE(documentCut(doc, "map.json"));
  doc.strokes.push_back({ Pen::Cut, { { 0, 0 }, { 10, 0 } } });
  doc.strokes.push_back({ Pen::Symbol, { { 0, 0 }, { 1, 1 } } });
  doc.strokes.push_back({ Pen::Cut, { { 0, 0 }, { 0, 10 } } });
  // The last cut stroke is the document's cut.
  ASSERT_TRUE(doc.cutLine());
  EXPECT_EQ(doc.cutLine()->stroke, 3u);
  const std::optional<PolylineCut> cut = documentCut(doc, "map.json");
  ASSERT_TRUE(cut);
  EXPECT_NEAR(cut->value(Point2(3, 5)), 3.0,
    Tolerance); // right of a line drawn north
  // A cut stroke without two distinct points (a document built in code).
  doc.strokes.push_back({ Pen::Cut, { { 4, 4 }, { 4, 4 } } });
  try
  {
    documentCut(doc, "map.json");
    FAIL() << "a degenerate cut stroke was accepted";
  }
  catch (const DocumentError& e)
  {
    EXPECT_EQ(e.file(), "map.json");
    EXPECT_EQ(e.pointer(), "/strokes/4/points");
    EXPECT_NE(e.message().find("two distinct points"), std::string::npos) << e.message();
  }
}
} // namespace geosketch
