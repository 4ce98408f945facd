#include "ConformalMap.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <cmath>
#include <stdexcept>

namespace geosketch
{
std::vector<Point2> leastSquaresConformalMap(const std::vector<Point2>& points,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<int>& pinned,
  const std::vector<Point2>& pinnedUv)
{
  if (pinned.size() != pinnedUv.size())
    throw std::invalid_argument("leastSquaresConformalMap: one position per pinned vertex is needed");
  if (pinned.size() < 2 && pinned.size() < points.size())
    throw std::invalid_argument("leastSquaresConformalMap: at least two pinned vertices are needed");
  std::vector<UvPin> pins;
  for (std::size_t k = 0; k < pinned.size(); ++k)
  {
    pins.push_back({ pinned[k], 0, pinnedUv[k].x() });
    pins.push_back({ pinned[k], 1, pinnedUv[k].y() });
  }
  return leastSquaresConformalMap(points, triangles, pins);
}

std::vector<Point2> leastSquaresConformalMap(const std::vector<Point2>& points,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<UvPin>& pins)
{
  const int n = static_cast<int>(points.size());
  // Unknowns: coordinate c of vertex i is variable 2 i + c; pinned ones are known.
  std::vector<int> slot(2 * static_cast<std::size_t>(n), 0);
  std::vector<double> known(2 * static_cast<std::size_t>(n), 0.0);
  for (const UvPin& pin : pins)
  {
    if (pin.vertex < 0 || pin.vertex >= n || pin.component < 0 || pin.component > 1)
      throw std::invalid_argument("leastSquaresConformalMap: a pin is out of range");
    slot[2 * pin.vertex + pin.component] = -1;
    known[2 * pin.vertex + pin.component] = pin.value;
  }
  int free = 0;
  for (int& s : slot)
    s = s < 0 ? -1 : free++;

  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(triangles.size() * 36);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(free);
  for (const auto& t : triangles)
  {
    for (int v : t)
      if (v < 0 || v >= n)
        throw std::invalid_argument("leastSquaresConformalMap: a triangle's vertex is out of range");
    const Point2 p0 = points[t[0]], p1 = points[t[1]], p2 = points[t[2]];
    const double twiceArea = (p1 - p0).x() * (p2 - p0).y() - (p1 - p0).y() * (p2 - p0).x();
    if (!(twiceArea > 0))
      continue;
    const double area = 0.5 * twiceArea;
    // J (2x6): the residual grad v - rot90 grad u from (u0, u1, u2, v0, v1, v2).
    Eigen::Matrix<double, 2, 6> J;
    for (int i = 0; i < 3; ++i)
    {
      const Point2 e = points[t[(i + 2) % 3]] - points[t[(i + 1) % 3]];
      const Point2 g(-e.y() / twiceArea, e.x() / twiceArea); // grad of the hat function of corner i
      const Point2 h(-g.y(), g.x());                         // rot90 g
      J.col(i) = -h;
      J.col(3 + i) = g;
    }
    const Eigen::Matrix<double, 6, 6> Q = area * J.transpose() * J;
    std::array<std::size_t, 6> variable{};
    for (int local = 0; local < 6; ++local)
      variable[local] = 2 * static_cast<std::size_t>(t[local % 3]) + (local < 3 ? 0 : 1);
    for (int a = 0; a < 6; ++a)
    {
      const int row = slot[variable[a]];
      if (row < 0)
        continue;
      for (int b = 0; b < 6; ++b)
      {
        const int col = slot[variable[b]];
        if (col >= 0)
          entries.emplace_back(row, col, Q(a, b));
        else
          rhs[row] -= Q(a, b) * known[variable[b]];
      }
    }
  }
  std::vector<Point2> uv(n, Point2::Zero());
  Eigen::VectorXd x;
  if (free > 0)
  {
    Eigen::SparseMatrix<double> A(free, free);
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    bool singular = solver.info() != Eigen::Success;
    if (!singular)
    {
      const auto& d = solver.vectorD();
      const double scale = d.cwiseAbs().maxCoeff();
      singular = !(d.minCoeff() > 1e-12 * scale);
    }
    if (singular)
      throw std::invalid_argument(
        "leastSquaresConformalMap: the system is singular (too few pins, or a part of the mesh has none)");
    x = solver.solve(rhs);
  }
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 2; ++c)
    {
      const std::size_t v = 2 * static_cast<std::size_t>(i) + c;
      uv[i][c] = slot[v] >= 0 ? x[slot[v]] : known[v];
    }
  return uv;
}

AngleDistortion angleDistortion(const std::vector<Point2>& points, const std::vector<std::array<int, 3>>& triangles,
  const std::vector<std::array<Point2, 3>>& uv)
{
  constexpr double degrees = 180.0 / 3.14159265358979323846;
  auto angles = [](const Point2& a, const Point2& b, const Point2& c) {
    std::array<double, 3> out{};
    const std::array<Point2, 3> p{ a, b, c };
    for (int i = 0; i < 3; ++i)
    {
      const Point2 u = p[(i + 1) % 3] - p[i], v = p[(i + 2) % 3] - p[i];
      out[i] = std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
    }
    return out;
  };
  AngleDistortion d;
  double sum = 0.0;
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& tri = triangles[t];
    const Point2 a = uv[t][0], b = uv[t][1], c = uv[t][2];
    const double image = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (!(image > 0))
      ++d.flipped;
    const auto world = angles(points[tri[0]], points[tri[1]], points[tri[2]]);
    const auto mapped = angles(a, b, c);
    for (int i = 0; i < 3; ++i)
    {
      const double e = std::abs(world[i] - mapped[i]) * degrees;
      sum += e;
      d.largest = std::max(d.largest, e);
    }
    ++d.triangles;
  }
  d.mean = d.triangles ? sum / (3.0 * d.triangles) : 0.0;
  return d;
}
}
