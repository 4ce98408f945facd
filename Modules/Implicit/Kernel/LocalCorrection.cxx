#include "LocalCorrection.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace geosketch
{
namespace
{
/// Cells of side `side` over [lo, hi]: their numbers along each axis.
void cellCounts(const Point3& lo, const Point3& hi, double side, int cells[3])
{
  for (int a = 0; a < 3; ++a)
    cells[a] = std::max(1, static_cast<int>(std::floor((hi(a) - lo(a)) / side)) + 1);
}
}

double LocalCorrection::supportRadius(const std::vector<Point3>& points, std::size_t neighbours)
{
  const std::size_t n = points.size();
  if (neighbours == 0 || n < neighbours + 1)
    return 0.0;
  const std::size_t samples = std::min<std::size_t>(n, 500);
  std::vector<double> kth, d2(n);
  kth.reserve(samples);
  for (std::size_t s = 0; s < samples; ++s)
  {
    const Point3& p = points[s * n / samples];
    for (std::size_t j = 0; j < n; ++j)
      d2[j] = (points[j] - p).squaredNorm();
    // (Itself at 0 is the first.)
    std::nth_element(d2.begin(), d2.begin() + static_cast<std::ptrdiff_t>(neighbours), d2.end());
    kth.push_back(std::sqrt(d2[neighbours]));
  }
  std::nth_element(kth.begin(), kth.begin() + static_cast<std::ptrdiff_t>(kth.size() / 2), kth.end());
  return kth[kth.size() / 2];
}

LocalCorrection LocalCorrection::fit(const std::vector<Point3>& points, const std::vector<double>& residuals, double radius)
{
  if (points.size() != residuals.size())
    throw std::invalid_argument("local correction: one residual per point is needed");
  if (!(radius > 0) || !std::isfinite(radius))
    throw std::invalid_argument("local correction: the support radius must be positive");
  LocalCorrection c;
  const std::size_t n = points.size();
  if (n == 0)
    return c;
  c.Radius = radius;
  c.InverseRadius = 1.0 / radius;
  Point3 lo = points.front(), hi = lo;
  for (const Point3& p : points)
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // Cells of side R, or larger where R is small against the points' spread
  // (no more than about four cells a point): the points within R of any
  // point are in its cell's 27.
  const Eigen::Vector3d extent = (hi - lo).cwiseMax(radius);
  const double side = std::max(radius, std::cbrt(extent.prod() / (4.0 * static_cast<double>(n))));
  c.Lo = lo;
  cellCounts(lo, hi, side, c.Cells);
  const std::size_t cellTotal = static_cast<std::size_t>(c.Cells[0]) * static_cast<std::size_t>(c.Cells[1]) * static_cast<std::size_t>(c.Cells[2]);
  auto cellOf = [&](const Point3& p)
  {
    std::size_t k = 0, stride = 1;
    for (int a = 0; a < 3; ++a)
    {
      // (p within [lo, hi]: its cell is a number below Cells.)
      const int i = std::clamp(static_cast<int>(std::floor((p(a) - lo(a)) / side)), 0, c.Cells[a] - 1);
      k += stride * static_cast<std::size_t>(i);
      stride *= static_cast<std::size_t>(c.Cells[a]);
    }
    return k;
  };
  std::vector<std::size_t> cellOfPoint(n), order(n);
  c.Start.assign(cellTotal + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    cellOfPoint[i] = cellOf(points[i]);
    ++c.Start[cellOfPoint[i] + 1];
  }
  for (std::size_t k = 0; k < cellTotal; ++k)
    c.Start[k + 1] += c.Start[k];
  {
    std::vector<std::size_t> fill(c.Start.begin(), c.Start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      order[fill[cellOfPoint[i]]++] = i;
  }
  c.PX.resize(n), c.PY.resize(n), c.PZ.resize(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    const Point3& p = points[order[k]];
    c.PX[k] = p.x(), c.PY[k] = p.y(), c.PZ[k] = p.z();
  }
  c.W.assign(n, 0.0);
  c.Side = side;

  // The system, in the sorted order: psi(|p_i - p_j| / R) for the pairs
  // within R.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(n * 32);
  const double r2 = radius * radius;
  for (std::size_t k = 0; k < n; ++k)
  {
    const Point3 p(c.PX[k], c.PY[k], c.PZ[k]);
    c.forCellsNear(p, [&](std::size_t first, std::size_t last)
      {
        for (std::size_t l = first; l < last; ++l)
        {
          if (l > k)
            continue; // (the lower triangle)
          const double dx = p.x() - c.PX[l], dy = p.y() - c.PY[l], dz = p.z() - c.PZ[l];
          const double d2 = dx * dx + dy * dy + dz * dz;
          if (d2 >= r2)
            continue;
          const double s = std::sqrt(d2) * c.InverseRadius, t = 1.0 - s;
          entries.emplace_back(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(l), t * t * t * t * (4.0 * s + 1.0));
        }
      });
  }
  Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  A.setFromTriplets(entries.begin(), entries.end());
  entries.clear();
  entries.shrink_to_fit();
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k)
    rhs(static_cast<Eigen::Index>(k)) = residuals[order[k]];
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt(A);
  if (ldlt.info() != Eigen::Success)
    throw std::runtime_error("local correction: the system cannot be factored (points that coincide)");
  const Eigen::VectorXd w = ldlt.solve(rhs);
  if (ldlt.info() != Eigen::Success || !w.allFinite())
    throw std::runtime_error("local correction: the system cannot be solved (points that coincide)");
  for (std::size_t k = 0; k < n; ++k)
    c.W[k] = w(static_cast<Eigen::Index>(k));
  return c;
}

double LocalCorrection::evaluate(const Point3& x, Eigen::Vector3d* gradient) const
{
  double f = 0.0, gx = 0.0, gy = 0.0, gz = 0.0;
  if (!W.empty())
  {
    const double r2 = Radius * Radius;
    forCellsNear(x,
      [&](std::size_t first, std::size_t last)
      {
        for (std::size_t l = first; l < last; ++l)
        {
          const double dx = x.x() - PX[l], dy = x.y() - PY[l], dz = x.z() - PZ[l];
          const double d2 = dx * dx + dy * dy + dz * dz;
          if (d2 >= r2)
            continue;
          const double s = std::sqrt(d2) * InverseRadius, t = 1.0 - s, t3 = t * t * t;
          f += W[l] * t3 * t * (4.0 * s + 1.0);
          // d psi / dx = -20 (1 - s)^3 (x - p) / R^2.
          const double g = -20.0 * W[l] * t3 * InverseRadius * InverseRadius;
          gx += g * dx, gy += g * dy, gz += g * dz;
        }
      });
  }
  if (gradient)
    *gradient = Eigen::Vector3d(gx, gy, gz);
  return f;
}
}
