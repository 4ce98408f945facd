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
