// A series' field between dense surfaces whose rocks thin and thicken: the
// gradients' lengths from the rocks' thickness (GradientLengths.h) and the
// check for a field turned against its orientations (HbrbfOptions::
// monotoneProbes) keep older rocks below younger ones.
#include "GradientLengths.h"
#include "Hbrbf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace geosketch;

namespace
{
// Three surfaces (bases of rocks 1, 2 and 3 of a series whose rock 0 is
// the basement) picked densely over a 2 km square: the base of rock 1
// rises in a dome from 600 m below the base of rock 2 to 130 m below it,
// which rises only a little; rock 2 is 200 m thick everywhere.
double height(int surface, double x, double y)
{
  const double dome = std::exp(-((x - 900) * (x - 900) + (y - 1100) * (y - 1100)) / (600.0 * 600.0));
  if (surface == 1)
    return -600.0 + 500.0 * dome;
  if (surface == 2)
    return 30.0 * dome;
  return 200.0 + 30.0 * dome;
}

Eigen::Vector3d normal(int surface, double x, double y)
{
  const double h = 1e-3;
  return Eigen::Vector3d(-(height(surface, x + h, y) - height(surface, x - h, y)) / (2 * h),
    -(height(surface, x, y + h) - height(surface, x, y - h)) / (2 * h), 1.0)
    .normalized();
}

struct DomedSeries
{
  Box3 box{ Point3(0, 0, -900), Point3(2000, 2000, 400) };
  std::vector<Point3> points;
  std::vector<int> surfaces;
  std::vector<ValueConstraint> values;
  std::vector<GradientConstraint> gradients; // the surfaces' unit normals, as dense picks give them
};

DomedSeries domedSeries()
{
  DomedSeries d;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 2000.0);
  for (int s = 1; s <= 3; ++s)
  {
    for (int i = 0; i < 1000; ++i)
    {
      const double x = u(rng), y = u(rng);
      d.points.emplace_back(x, y, height(s, x, y));
      d.surfaces.push_back(s);
      d.values.push_back({ d.points.back(), 0.0, s - 2 }); // surface 1 the gauge, 2 and 3 unknown
    }
    for (int j = 0; j < 80; ++j)
    {
      const double x = u(rng), y = u(rng);
      d.gradients.push_back({ Point3(x, y, height(s, x, y)), normal(s, x, y) });
    }
  }
  return d;
}

// Vertical lines on a 25 x 25 grid over the box along which the field does
// not grow upwards (sampled every 10 m): older rocks above younger.
int turnedLines(const Hbrbf& f, const Box3& box)
{
  int turned = 0;
  for (int i = 0; i < 25; ++i)
    for (int j = 0; j < 25; ++j)
    {
      const double x = box.min.x() + (i + 0.5) * 80.0, y = box.min.y() + (j + 0.5) * 80.0;
      double below = f.value(Point3(x, y, box.min.z()));
      for (double z = box.min.z() + 10.0; z <= box.max.z(); z += 10.0)
      {
        const double v = f.value(Point3(x, y, z));
        if (v <= below)
        {
          ++turned;
          break;
        }
        below = v;
      }
    }
  return turned;
}

Hbrbf solveDomed(const DomedSeries& d, bool lengths, std::size_t probes, HbrbfReport* report)
{
  std::vector<GradientConstraint> gradients = d.gradients;
  if (lengths)
  {
    const GradientLengths l = gradientLengths(d.points, d.surfaces, 4, gradients);
    for (std::size_t k = 0; k < gradients.size(); ++k)
      gradients[k].gradient *= l.factor[k];
  }
  HbrbfOptions options;
  options.unknowns = 2;
  options.monotoneProbes = probes;
  return Hbrbf::solve(d.values, gradients, d.box, options, report);
}
}

TEST(GradientLengths, LengthenWhereTheRockThins)
{
  const DomedSeries d = domedSeries();
  const GradientLengths l = gradientLengths(d.points, d.surfaces, 4, d.gradients);
  ASSERT_EQ(l.factor.size(), d.gradients.size());
  ASSERT_EQ(l.medianThickness.size(), 4u);
  EXPECT_TRUE(std::isnan(l.medianThickness[0])); // the basement: no base
  EXPECT_TRUE(std::isnan(l.medianThickness[3])); // the youngest rock: no top
  // Rock 1's median: its thickness across the beds at the orientations on
  // its base and top, of those the points surround (not the few at the
  // picks' edges): between the median of those well inside (a search
  // radius, 253 m, from the edges; the dome takes more of them) and that of
  // all. Rock 2 is 200 m thick everywhere.
  std::vector<double> inside, all;
  for (std::size_t k = 0; k < 160; ++k)
  {
    const Point3& q = d.gradients[k].position;
    const double t = (height(2, q.x(), q.y()) - height(1, q.x(), q.y())) * d.gradients[k].gradient.z();
    all.push_back(t);
    if (std::min({ q.x(), q.y(), 2000 - q.x(), 2000 - q.y() }) > 253.0)
      inside.push_back(t);
  }
  auto middle = [](std::vector<double> v)
  {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  EXPECT_GT(l.medianThickness[1], middle(inside));
  EXPECT_LT(l.medianThickness[1], middle(all));
  EXPECT_NEAR(l.medianThickness[2], 200.0, 6.0);
  EXPECT_GT(l.lengthened, 100u);
  int checked = 0;
  for (std::size_t k = 0; k < d.gradients.size(); ++k)
  {
    const Point3& q = d.gradients[k].position;
    const int s = static_cast<int>(k / 80) + 1; // the orientations of surface 1, then 2 and 3
    if (s != 1 || l.factor[k] == 1.0)
      continue;
    ++checked;
    // On the base of rock 1: the square root of rock 1's ratio (the
    // basement below counts 1), thickness measured across the beds.
    const double thickness = (height(2, q.x(), q.y()) - height(1, q.x(), q.y())) * d.gradients[k].gradient.z();
    const double expected = std::sqrt(l.medianThickness[1] / thickness);
    EXPECT_NEAR(l.factor[k], std::min(expected, 4.0), 0.08 * expected) << "at " << q.transpose();
  }
  EXPECT_GT(checked, 50); // of the 80 on the base of rock 1
  // Over the dome's top rock 1 is about a quarter of its median thickness.
  EXPECT_GT(l.largest, 1.8);
  EXPECT_LT(l.smallest, 1.0 + 1e-12);
}

TEST(GradientLengths, ContactsTracedAlongAMapAreNotMeasured)
{
  // Two surfaces known only along lines (contacts traced on a map): no
  // neighbourhood surrounds an orientation, nothing is lengthened.
  std::vector<Point3> points;
  std::vector<int> surfaces;
  for (int s = 1; s <= 2; ++s)
    for (int i = 0; i < 400; ++i)
    {
      const double x = 5.0 * i;
      points.emplace_back(x, 1000.0 + 300.0 * s + 20.0 * std::sin(x / 200.0), 100.0 * s);
      surfaces.push_back(s);
    }
  std::vector<GradientConstraint> gradients;
  for (int j = 0; j < 40; ++j)
    gradients.push_back({ Point3(50.0 * j, 1300.0, 100.0), Eigen::Vector3d(0, -0.3, 1).normalized() });
  const GradientLengths l = gradientLengths(points, surfaces, 3, gradients);
  EXPECT_EQ(l.lengthened, 0u);
  for (const double f : l.factor)
    EXPECT_EQ(f, 1.0);
}

TEST(MonotoneField, ThinningRocksKeepTheirOrder)
{
  // Unit normals on every surface: rock 1's one value difference cannot
  // match both its 600 m and the dome's 130 m, and the field turns back.
  const DomedSeries d = domedSeries();
  HbrbfReport plain, lengthened, probed, both;
  const int unit = turnedLines(solveDomed(d, false, 0, &plain), d.box);
  const int byLengths = turnedLines(solveDomed(d, true, 0, &lengthened), d.box);
  const int byProbes = turnedLines(solveDomed(d, false, 40, &probed), d.box);
  const int byBoth = turnedLines(solveDomed(d, true, 40, &both), d.box);
  std::printf("vertical lines (of 625) turned: unit gradients %d, lengthened %d, checked %d (%zu probes turned, "
              "%zu gradients added, %d solves), both %d (%zu probes turned)\n",
    unit, byLengths, byProbes, probed.turnedProbes, probed.monotoneGradients, probed.monotoneSolves, byBoth,
    both.turnedProbes);
  EXPECT_GT(unit, 40);
  // Each remedy alone puts the rocks in order here; the check by solving
  // again with the orientations' gradient where the field turned.
  EXPECT_EQ(byLengths, 0);
  EXPECT_EQ(byProbes, 0);
  EXPECT_GT(probed.turnedProbes, 50u);
  EXPECT_GT(probed.monotoneGradients, 50u);
  EXPECT_GE(probed.monotoneSolves, 1);
  EXPECT_EQ(probed.turnedProbesLeft, 0u);
  EXPECT_EQ(byBoth, 0);
  for (const HbrbfReport* r : { &lengthened, &probed, &both })
    EXPECT_LT(r->maxValueResidual, 1e-6); // still through every point
}

TEST(MonotoneField, OrientationsAgainstTheContactsCostBoundedSolves)
{
  // Three flat surfaces, older below younger, and dips that say the
  // opposite (every gradient down): the field turns against them at every
  // probe, whatever is added. A check adds at most 64 gradients here (as
  // many as the data give, 64 at least), three checks at most, and keeps
  // the solve that turns least: the field still passes through every point.
  std::vector<ValueConstraint> values;
  for (int s = 0; s < 3; ++s)
    for (int i = 0; i < 100; ++i)
      values.push_back({ Point3(50.0 + 100.0 * (i % 10), 50.0 + 100.0 * (i / 10), 100.0 + 150.0 * s), double(s) });
  std::vector<GradientConstraint> gradients;
  for (int j = 0; j < 20; ++j)
    gradients.push_back({ Point3(100.0 + 200.0 * (j % 5), 125.0 + 250.0 * (j / 5), 175.0), Eigen::Vector3d(0, 0, -1) });
  const Box3 box{ Point3(0, 0, 0), Point3(1000, 1000, 500) };
  HbrbfOptions options;
  options.monotoneProbes = 40;
  HbrbfReport report;
  const Hbrbf f = Hbrbf::solve(values, gradients, box, options, &report);
  std::printf("probes turned %zu; %zu gradients kept of %d more solves; turned after %zu\n", report.turnedProbes,
    report.monotoneGradients, report.monotoneSolves, report.turnedProbesLeft);
  EXPECT_GT(report.turnedProbes, 1000u);
  EXPECT_LE(report.monotoneSolves, 3);
  EXPECT_LE(report.monotoneGradients, 3u * 64u);
  EXPECT_LE(report.turnedProbesLeft, report.turnedProbes);
  EXPECT_LT(report.maxValueResidual, 1e-6);
  for (const auto& v : values)
    EXPECT_NEAR(f.value(v.position), v.value, 1e-6);
}
