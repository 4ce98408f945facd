// HBRBF interpolation: exact reproduction of linear fields, constraints
// honoured, gradients consistent with values, merging, singular systems.
#include "Hbrbf.h"

#include <gtest/gtest.h>

#include <random>

using namespace geosketch;

namespace
{
const Box3 Box{ Point3(0, 0, -400), Point3(1000, 1000, 0) };

Point3 randomPoint(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return Point3(1000 * u(rng), 1000 * u(rng), -400 * u(rng));
}
}

TEST(Hbrbf, ReproducesAPlaneFromContactsAndDip)
{
  // A bed dipping 30 degrees east: f(x) = n . x with n its unit normal; the
  // field then measures distance, as a planar dip must.
  const double dip = 30.0 * M_PI / 180.0;
  const Eigen::Vector3d n(std::sin(dip), 0.0, std::cos(dip));
  std::mt19937 rng(7);
  std::vector<ValueConstraint> values;
  for (int i = 0; i < 20; ++i)
  {
    Point3 p = randomPoint(rng);
    values.push_back({ p, n.dot(p) });
  }
  std::vector<GradientConstraint> gradients = { { Point3(500, 500, -100), n } };
  HbrbfReport report;
  const Hbrbf f = Hbrbf::solve(values, gradients, Box, 1e-9, &report);
  EXPECT_LT(report.maxValueResidual, 1e-6 * 1000);
  EXPECT_LT(report.maxGradientResidual, 1e-9);
  EXPECT_GT(report.reciprocalCondition, 0.0);
  for (int k = 0; k < 50; ++k)
  {
    const Point3 x = randomPoint(rng);
    EXPECT_NEAR(f.value(x), n.dot(x), 1e-6);
    EXPECT_LT((f.gradient(x) - n).norm(), 1e-9);
  }
  // 20 m either side of the plane through the origin.
  const Point3 onPlane(400, 300, -200);
  EXPECT_NEAR(f.value(onPlane + 20 * n) - f.value(onPlane), 20.0, 1e-6);
}

TEST(Hbrbf, HonoursScatteredConstraints)
{
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<ValueConstraint> values;
  for (int i = 0; i < 60; ++i)
    values.push_back({ randomPoint(rng), 50 * g(rng) });
  std::vector<GradientConstraint> gradients;
  for (int j = 0; j < 15; ++j)
    gradients.push_back({ randomPoint(rng), Eigen::Vector3d(g(rng), g(rng), 1.0 + 0.1 * g(rng)) });
  HbrbfReport report;
  const Hbrbf f = Hbrbf::solve(values, gradients, Box, 1e-9, &report);
  // Contacts honoured to 1e-6 of the box.
  EXPECT_LT(report.maxValueResidual, 1e-6 * 1000);
  for (const auto& v : values)
    EXPECT_NEAR(f.value(v.position), v.value, 1e-6 * 1000);
  for (const auto& c : gradients)
    EXPECT_LT((f.gradient(c.position) - c.gradient).norm(), 1e-6 * c.gradient.norm());
  EXPECT_EQ(f.numberOfCentres(), 75u);
}

TEST(Hbrbf, GradientIsTheDerivativeOfTheValue)
{
  std::mt19937 rng(3);
  std::vector<ValueConstraint> values;
  for (int i = 0; i < 30; ++i)
    values.push_back({ randomPoint(rng), double(i % 5) });
  std::vector<GradientConstraint> gradients = { { Point3(200, 700, -50), { 0.2, -0.1, 1.0 } },
    { Point3(800, 100, -300), { -0.3, 0.0, 0.9 } } };
  const Hbrbf f = Hbrbf::solve(values, gradients, Box);
  const double h = 1e-3;
  for (int k = 0; k < 20; ++k)
  {
    const Point3 x = randomPoint(rng);
    Eigen::Vector3d g;
    const double v = f.valueAndGradient(x, g);
    EXPECT_NEAR(v, f.value(x), 1e-12 * std::max(1.0, std::abs(v))); // summed in another order
    for (int a = 0; a < 3; ++a)
    {
      Point3 dx = Point3::Zero();
      dx[a] = h;
      const double numeric = (f.value(x + dx) - f.value(x - dx)) / (2 * h);
      EXPECT_NEAR(g[a], numeric, 1e-5 * std::max(1.0, std::abs(numeric)));
    }
  }
  // evaluate() agrees with the single-point calls.
  std::vector<Point3> points = { randomPoint(rng), randomPoint(rng), randomPoint(rng) };
  std::vector<double> out(points.size());
  std::vector<Eigen::Vector3d> grads(points.size());
  f.evaluate(points.data(), points.size(), out.data(), grads.data());
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    // The two paths sum in different orders: equal to rounding.
    EXPECT_NEAR(out[k], f.value(points[k]), 1e-12 * std::max(1.0, std::abs(out[k])));
    EXPECT_LT((grads[k] - f.gradient(points[k])).norm(), 1e-12);
  }
}

TEST(Hbrbf, TheOnePassEvaluationsGiveTheSeparateOnesBitForBit)
{
  // Meshing asks for a value here and a gradient there at one point (a
  // fault's side and its restoration): the one-pass calls must give what
  // the separate ones do exactly, not to rounding, or a model sampled
  // through them would differ from one sampled point by point. (Odd counts
  // of centres leave a remainder after every vector width.)
  std::mt19937 rng(23);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<ValueConstraint> values;
  for (int i = 0; i < 53; ++i)
    values.push_back({ randomPoint(rng), 40 * g(rng) });
  std::vector<GradientConstraint> gradients;
  for (int j = 0; j < 13; ++j)
    gradients.push_back({ randomPoint(rng), Eigen::Vector3d(g(rng), g(rng), 1.0 + 0.1 * g(rng)) });
  const Hbrbf f = Hbrbf::solve(values, gradients, Box);
  std::vector<Point3> points;
  for (int k = 0; k < 2000; ++k)
    points.push_back(randomPoint(rng));
  points.push_back(values[3].position);    // on a value centre (r = 0)
  points.push_back(gradients[5].position); // on a gradient centre
  std::size_t mismatches = 0;
  for (const Point3& x : points)
  {
    Eigen::Vector3d both, alone = f.gradient(x), matched;
    f.valueAndGradient(x, both);
    const double v = f.valueAndGradientMatching(x, matched);
    mismatches += !(v == f.value(x)) + !(matched == alone) + !(alone == both);
  }
  EXPECT_EQ(mismatches, 0u);
  // And they are not all the same number: the field varies.
  EXPECT_NE(f.value(points[0]), f.value(points[1]));
}

TEST(Hbrbf, MergesNearDuplicates)
{
  std::vector<ValueConstraint> values = { { Point3(100, 100, -100), 1.0 },
    { Point3(100, 100, -100 + 1e-7), 3.0 }, // 1e-10 of the box: merged, averaged
    { Point3(900, 100, -100), 0.0 }, { Point3(100, 900, -100), 0.0 },
    { Point3(900, 900, -300), 5.0 } };
  HbrbfReport report;
  const Hbrbf f = Hbrbf::solve(values, {}, Box, 1e-9, &report);
  EXPECT_EQ(report.merged, 1u);
  EXPECT_EQ(report.valueConstraints, 4u);
  EXPECT_NEAR(f.value(Point3(100, 100, -100)), 2.0, 1e-9);
}

TEST(Hbrbf, SingularSystemsAreReported)
{
  EXPECT_THROW(Hbrbf::solve({}, {}, Box), std::invalid_argument);
  // Values only, all on one line: the linear part is not determined.
  std::vector<ValueConstraint> line;
  for (int i = 0; i < 5; ++i)
    line.push_back({ Point3(100 * i, 0, 0), double(i) });
  EXPECT_THROW(Hbrbf::solve(line, {}, Box), std::runtime_error);
  // Coplanar values determine the trend once a gradient is given.
  std::vector<ValueConstraint> plane;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      plane.push_back({ Point3(100 + 300 * i, 100 + 300 * j, -200), 0.0 });
  EXPECT_THROW(Hbrbf::solve(plane, {}, Box), std::runtime_error);
  const Hbrbf flat = Hbrbf::solve(plane, { { Point3(500, 500, -100), { 0, 0, 1 } } }, Box);
  EXPECT_NEAR(flat.value(Point3(300, 600, -150)), 50.0, 1e-6);
}

TEST(Hbrbf, UnknownOffsetsComeOutOfTheData)
{
  // Two parallel planes 70 apart along a unit normal; the second's value is
  // unknown: the solve finds 70 (the distance), since the gradient is unit.
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.1, 1.0).normalized();
  std::mt19937 rng(9);
  std::vector<ValueConstraint> values;
  for (int i = 0; i < 12; ++i)
  {
    Point3 p = randomPoint(rng);
    p -= n * (n.dot(p) + 300); // onto n.x = -300
    values.push_back({ p, 0.0, -1 });
    Point3 q = randomPoint(rng);
    q -= n * (n.dot(q) + 230); // onto n.x = -230
    values.push_back({ q, 0.0, 0 });
  }
  HbrbfOptions options;
  options.unknowns = 1;
  HbrbfReport report;
  const Hbrbf f = Hbrbf::solve(values, { { Point3(500, 500, -200), n } }, Box, options, &report);
  EXPECT_NEAR(f.unknownValue(0), 70.0, 1e-8);
  EXPECT_LT(report.maxValueResidual, 1e-8);
  EXPECT_NEAR(f.value(Point3(100, 200, 0)) - f.value(Point3(100, 200, 0) - 35 * n), 35.0, 1e-8);
  // An offset that no constraint uses is not determined.
  options.unknowns = 2;
  EXPECT_THROW(Hbrbf::solve(values, { { Point3(500, 500, -200), n } }, Box, options), std::runtime_error);
}

TEST(Hbrbf, DriftTakesAStep)
{
  // A flat surface at z = -200 west of x = 500, at z = -260 east of it:
  // with the east indicator as a drift, the RBF stays planar and the drift
  // coefficient is the step of the field, 60 (unit gradient).
  std::vector<ValueConstraint> values;
  std::vector<double> east;
  for (double x : { 100.0, 250.0, 400.0, 600.0, 750.0, 900.0 })
    for (double y : { 100.0, 500.0, 900.0 })
    {
      values.push_back({ Point3(x, y, x < 500 ? -200 : -260), 0.0 });
      east.push_back(x > 500 ? 1.0 : 0.0);
    }
  HbrbfOptions options;
  options.drifts = { east };
  const Hbrbf f = Hbrbf::solve(values, { { Point3(200, 500, -200), { 0, 0, 1 } } }, Box, options);
  EXPECT_NEAR(f.driftCoefficient(0), 60.0, 1e-8);
  EXPECT_NEAR(f.value(Point3(800, 300, -100)), 100.0 + f.value(Point3(800, 300, -200)), 1e-8);
  options.drifts[0].pop_back();
  EXPECT_THROW(Hbrbf::solve(values, {}, Box, options), std::invalid_argument);
}

TEST(Hbrbf, GreedySelectionMeetsEveryConstraintToTheTolerance)
{
  // 3,000 points on a smooth folded surface and its normals: above the
  // dense limit the greedy solve, its subsets kept to 1,500 unknowns, uses
  // fewer centres than that and still meets them all.
  auto z = [](double x, double y) { return -200 + 30 * std::sin(x / 150) * std::cos(y / 200); };
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  std::vector<ValueConstraint> values;
  std::vector<GradientConstraint> gradients;
  for (int i = 0; i < 3000; ++i)
  {
    const double x = u(rng), y = u(rng);
    values.push_back({ Point3(x, y, z(x, y)), 0.0 });
  }
  for (int j = 0; j < 60; ++j)
  {
    const double x = u(rng), y = u(rng), h = 1e-4;
    const Eigen::Vector3d g(-(z(x + h, y) - z(x - h, y)) / (2 * h), -(z(x, y + h) - z(x, y - h)) / (2 * h), 1);
    gradients.push_back({ Point3(x, y, z(x, y)), g.normalized() });
  }
  HbrbfOptions options;
  options.denseLimit = 1500;
  options.greedyLimit = 1500;
  HbrbfReport report;
  const Hbrbf f = Hbrbf::solve(values, gradients, Box, options, &report);
  EXPECT_TRUE(report.greedy);
  EXPECT_LT(report.valueCentres + 3 * report.gradientCentres, 1500u);
  EXPECT_LE(report.maxValueResidual, options.greedyTolerance * 1000);
  EXPECT_LE(report.maxGradientResidual, options.greedyGradientTolerance);
  // Dense, for comparison, meets them exactly.
  options.denseLimit = 100000;
  HbrbfReport dense;
  Hbrbf::solve(values, gradients, Box, options, &dense);
  EXPECT_FALSE(dense.greedy);
  EXPECT_LT(dense.maxValueResidual, 1e-6 * 1000);
}
