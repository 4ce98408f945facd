// The local correction: it meets its residuals at every point, vanishes
// beyond its support, its gradient is its value's, and it takes its
// support from the points' density. And a greedy HBRBF solve that stops at
// its subset limit with points missed meets them all once corrected.
#include "Hbrbf.h"
#include "LocalCorrection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace geosketch;

namespace
{
/// Points scattered on two wavy surfaces 150 apart over 1000 x 1000.
std::vector<Point3> twoSurfaces(int perSurface, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  std::vector<Point3> points;
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < perSurface; ++i)
    {
      const double x = u(rng), y = u(rng);
      points.emplace_back(x, y, -100.0 - 150.0 * s + 20.0 * std::sin(x / 90.0) * std::cos(y / 120.0));
    }
  return points;
}

/// 4,000 points on two folded surfaces 150 apart over 1000 x 1000 (the
/// upper one at 0, the lower one's value unknown) and 80 normals of the
/// upper one, in the box 400 deep.
struct FoldedSurfaces
{
  Box3 box{ Point3(0, 0, -400), Point3(1000, 1000, 0) };
  std::vector<ValueConstraint> values;
  std::vector<GradientConstraint> gradients;
};

FoldedSurfaces foldedSurfaces()
{
  auto z = [](double x, double y, int s) { return -100.0 - 150.0 * s + 40.0 * std::sin(x / 70.0) * std::cos(y / 90.0); };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  FoldedSurfaces out;
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < 2000; ++i)
    {
      const double x = u(rng), y = u(rng);
      out.values.push_back({ Point3(x, y, z(x, y, s)), 0.0, s - 1 });
    }
  for (int j = 0; j < 80; ++j)
  {
    const double x = u(rng), y = u(rng), h = 1e-4;
    const Eigen::Vector3d g(-(z(x + h, y, 0) - z(x - h, y, 0)) / (2 * h), -(z(x, y + h, 0) - z(x, y - h, 0)) / (2 * h), 1);
    out.gradients.push_back({ Point3(x, y, z(x, y, 0)), g.normalized() });
  }
  return out;
}

/// A residual in [-amplitude, amplitude] per point.
std::vector<double> randomResiduals(std::size_t count, double amplitude, std::mt19937& rng)
{
  std::uniform_real_distribution<double> r(-amplitude, amplitude);
  std::vector<double> residuals;
  for (std::size_t i = 0; i < count; ++i)
    residuals.push_back(r(rng));
  return residuals;
}
}

TEST(LocalCorrection, MeetsItsResidualsAndVanishesBeyondItsSupport)
{
  std::mt19937 rng(11);
  const std::vector<Point3> points = twoSurfaces(1500, rng);
  const std::vector<double> residuals = randomResiduals(points.size(), 30.0, rng);
  const double radius = LocalCorrection::supportRadius(points, 24);
  const LocalCorrection c = LocalCorrection::fit(points, residuals, radius);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c.size(), points.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i)
    worst = std::max(worst, std::abs(c.value(points[i]) - residuals[i]));
  EXPECT_LT(worst, 1e-8);
  // Beyond R of every point (above the upper surface, below the lower one,
  // outside the map): exactly 0, its gradient too.
  for (const Point3& x : { Point3(500, 500, -100 + 20 + radius * 1.01), Point3(500, 500, -250 - 20 - radius * 1.01),
         Point3(-radius * 1.01, 500, -100), Point3(1e12, 0, 0) })
  {
    Eigen::Vector3d g;
    EXPECT_EQ(c.value(x), 0.0);
    EXPECT_EQ(c.valueAndGradient(x, g), 0.0);
    EXPECT_EQ(g.norm(), 0.0);
  }
  // Between the surfaces, 75 from each, it is small (the residuals' mean
  // is about 0 and 75 is near the support's edge).
  EXPECT_LT(std::abs(c.value(Point3(500, 500, -175))), 30.0);
}

TEST(LocalCorrection, GradientIsTheValuesAndTheValueDoesNotDependOnAskingForIt)
{
  std::mt19937 rng(5);
  const std::vector<Point3> points = twoSurfaces(400, rng);
  const std::vector<double> residuals = randomResiduals(points.size(), 10.0, rng);
  const LocalCorrection c = LocalCorrection::fit(points, residuals, LocalCorrection::supportRadius(points, 24));
  std::uniform_real_distribution<double> u(0.0, 1000.0), z(-300.0, -50.0);
  const double h = 1e-4;
  for (int k = 0; k < 200; ++k)
  {
    const Point3 x(u(rng), u(rng), z(rng));
    Eigen::Vector3d g;
    const double v = c.valueAndGradient(x, g);
    EXPECT_EQ(v, c.value(x));
    for (int a = 0; a < 3; ++a)
    {
      Point3 plus = x, minus = x;
      plus(a) += h, minus(a) -= h;
      EXPECT_NEAR(g(a), (c.value(plus) - c.value(minus)) / (2 * h), 1e-5 * (1.0 + g.norm()));
    }
  }
}

TEST(LocalCorrection, SupportFromTheDensityOfThePoints)
{
  // A square grid of spacing 10 in a plane: 24 neighbours lie within
  // about sqrt(24 / pi) * 10 = 27.6 (the 24th nearest of a grid node is at
  // sqrt(8) * 10 = 28.3).
  std::vector<Point3> grid;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j)
      grid.emplace_back(10.0 * i, 10.0 * j, 0.0);
  const double radius = LocalCorrection::supportRadius(grid, 24);
  EXPECT_GT(radius, 26.0);
  EXPECT_LT(radius, 31.0);
  EXPECT_EQ(LocalCorrection::supportRadius(std::vector<Point3>(10, Point3::Zero()), 24), 0.0);
}

TEST(LocalCorrection, BadInputIsRefused)
{
  const std::vector<Point3> points{ Point3(0, 0, 0), Point3(1, 0, 0) };
  EXPECT_THROW(LocalCorrection::fit(points, { 1.0 }, 2.0), std::invalid_argument);
  EXPECT_THROW(LocalCorrection::fit(points, { 1.0, 2.0 }, 0.0), std::invalid_argument);
  EXPECT_THROW(LocalCorrection::fit(points, { 1.0, 2.0 }, std::nan("")), std::invalid_argument);
  EXPECT_TRUE(LocalCorrection::fit({}, {}, 1.0).empty());
  EXPECT_EQ(LocalCorrection().value(Point3(0, 0, 0)), 0.0);
}

TEST(LocalCorrection, GreedySolveStoppedAtItsLimitMeetsEveryPointOnceCorrected)
{
  // 4,000 points on two folded surfaces (the lower one's value unknown)
  // and their normals, the greedy subsets kept to 700 unknowns: too few to
  // meet the points; the correction then meets every one.
  const FoldedSurfaces data = foldedSurfaces();
  const Box3& box = data.box;
  const std::vector<ValueConstraint>& values = data.values;
  const std::vector<GradientConstraint>& gradients = data.gradients;
  HbrbfOptions options;
  options.unknowns = 1;
  options.denseLimit = 700;
  options.greedyLimit = 700;
  options.correctionNeighbours = 0;
  HbrbfReport plain;
  const Hbrbf uncorrected = Hbrbf::solve(values, gradients, box, options, &plain);
  EXPECT_TRUE(plain.greedy);
  EXPECT_FALSE(uncorrected.corrected());
  EXPECT_EQ(plain.correctionPoints, 0u);
  EXPECT_GT(plain.maxValueResidual, 1.0); // missed by more than a metre
  options.correctionNeighbours = 24;
  HbrbfReport report;
  const Hbrbf corrected = Hbrbf::solve(values, gradients, box, options, &report);
  EXPECT_TRUE(corrected.corrected());
  EXPECT_EQ(report.correctionPoints, values.size());
  EXPECT_DOUBLE_EQ(report.maxValueResidualBeforeCorrection, plain.maxValueResidual);
  EXPECT_LT(report.maxValueResidual, 1e-6);
  EXPECT_GT(report.correctionRadius, 10.0);
  EXPECT_LT(report.correctionRadius, 200.0);
  // Every point on its surface's value (the offsets are the greedy solve's).
  double worst = 0.0;
  for (const ValueConstraint& v : values)
    worst = std::max(worst, std::abs(corrected.value(v.position) - (v.unknown >= 0 ? corrected.unknownValue(v.unknown) : 0.0)));
  EXPECT_LT(worst, 1e-6);
  // Far from the points (beyond the support) the field is the greedy one.
  for (const Point3& x : { Point3(500, 500, -100 + 40 + 1.01 * report.correctionRadius),
         Point3(300, 700, -250 - 40 - 1.01 * report.correctionRadius) })
    EXPECT_EQ(corrected.value(x), uncorrected.value(x));
  EXPECT_NE(corrected.value(Point3(500, 500, -100)), uncorrected.value(Point3(500, 500, -100)));
  // The gradient still the value's.
  const Point3 x(420, 610, -170);
  Eigen::Vector3d g;
  corrected.valueAndGradient(x, g);
  const double h = 1e-3;
  for (int a = 0; a < 3; ++a)
  {
    Point3 plus = x, minus = x;
    plus(a) += h, minus(a) -= h;
    EXPECT_NEAR(g(a), (corrected.value(plus) - corrected.value(minus)) / (2 * h), 1e-5);
  }
  EXPECT_EQ(corrected.gradient(x), g);
}

TEST(LocalCorrection, LargeMissesCorrectedKeepTheFieldMonotone)
{
  // The same two folded surfaces, the greedy subsets kept to 300 unknowns:
  // the greedy field misses points by about 18 m. Corrected with a support
  // of 24 points' reach (64 m), the bumps that meet them turned the field
  // back on itself on 3 of these 400 vertical lines; with the default
  // support (48 points, 90 m) the field falls all the way down every line.
  const FoldedSurfaces data = foldedSurfaces();
  HbrbfOptions options;
  options.unknowns = 1;
  options.denseLimit = options.greedyLimit = 300;
  HbrbfReport report;
  const Hbrbf field = Hbrbf::solve(data.values, data.gradients, data.box, options, &report);
  ASSERT_TRUE(field.corrected());
  EXPECT_GT(report.maxValueResidualBeforeCorrection, 10.0);
  EXPECT_LT(report.maxValueResidual, 1e-6);
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  std::mt19937 lines(5);
  int turned = 0;
  for (int k = 0; k < 400; ++k)
  {
    const double x = u(lines), y = u(lines);
    double above = field.value(Point3(x, y, -20));
    bool falls = true;
    for (double depth = -25; depth > -380; depth -= 5)
    {
      const double v = field.value(Point3(x, y, depth));
      falls = falls && v < above;
      above = v;
    }
    turned += falls ? 0 : 1;
  }
  EXPECT_EQ(turned, 0) << "vertical lines on which the corrected field turns back";
}
