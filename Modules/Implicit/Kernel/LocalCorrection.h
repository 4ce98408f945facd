// A compactly supported correction that makes an interpolant meet the value
// constraints it misses (multilevel residual correction: Floater and Iske
// 1996; Ohtake, Belyaev and Seidel 2005 for implicit surfaces).
//
//   c(x) = sum_i w_i psi(|x - p_i| / R),  psi(s) = (1 - s)^4 (4 s + 1), s < 1
//
// with Wendland's C2 function psi, positive definite in 3D: the weights
// interpolating given residuals r_i at the points p_i solve a sparse
// symmetric positive definite system (each point sees only the points within
// R), factored by sparse Cholesky (Eigen's SimplicialLDLT). Added to a global
// interpolant s that meets some of the points exactly (greedy centre
// selection on dense data), s + c meets all of them, and c vanishes beyond R
// of every point: away from the data the global field is left as it is.
//
// The support R comes from the points' density, so that a point sees about
// `neighbours` others (the median distance to its neighbours-th nearest
// point): wide enough that the correction is smooth across the gaps of
// scattered picks, narrow enough that it stays local to each surface.
#pragma once

#include "Geometry2.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace geosketch
{
class LocalCorrection
{
public:
  /// A correction that is 0 everywhere.
  LocalCorrection() = default;

  /// The correction meeting residuals[i] at points[i] (any coordinates:
  /// the correction is evaluated in the same), with support `radius`.
  /// Throws std::invalid_argument for mismatched sizes or a radius that is
  /// not positive and finite, std::runtime_error when the system cannot be
  /// factored (points that coincide).
  static LocalCorrection fit(const std::vector<Point3>& points, const std::vector<double>& residuals, double radius);

  /// The support radius at which a point has about `neighbours` others
  /// within it (the median over up to 500 of the points of the distance to
  /// the neighbours-th nearest). 0 for fewer than neighbours + 1 points.
  static double supportRadius(const std::vector<Point3>& points, std::size_t neighbours);

  bool empty() const { return W.empty(); }
  double radius() const { return Radius; }
  std::size_t size() const { return W.size(); }

  /// The value at x, and with it the gradient; the value is the same, bit
  /// for bit, whether the gradient is asked for or not.
  double value(const Point3& x) const { return evaluate(x, nullptr); }
  double valueAndGradient(const Point3& x, Eigen::Vector3d& gradient) const { return evaluate(x, &gradient); }

private:
  double evaluate(const Point3& x, Eigen::Vector3d* gradient) const;
  /// body(first, last) for the runs of sorted points in the cells around
  /// x's (every point within R of x is in one).
  template <class Body>
  void forCellsNear(const Point3& x, Body&& body) const
  {
    int at[3];
    for (int a = 0; a < 3; ++a)
    {
      const double c = std::floor((x(a) - Lo(a)) / Side);
      if (!(c >= -1.0 && c <= static_cast<double>(Cells[a])))
        return; // (more than a cell away from every point, or not a number)
      at[a] = static_cast<int>(c);
    }
    const int i0 = std::max(at[0] - 1, 0), i1 = std::min(at[0] + 1, Cells[0] - 1);
    if (i0 > i1)
      return;
    for (int k = std::max(at[2] - 1, 0); k <= std::min(at[2] + 1, Cells[2] - 1); ++k)
      for (int j = std::max(at[1] - 1, 0); j <= std::min(at[1] + 1, Cells[1] - 1); ++j)
      {
        const std::size_t row = static_cast<std::size_t>(Cells[0]) *
          (static_cast<std::size_t>(j) + static_cast<std::size_t>(Cells[1]) * static_cast<std::size_t>(k));
        body(Start[row + static_cast<std::size_t>(i0)], Start[row + static_cast<std::size_t>(i1) + 1]);
      }
  }

  double Radius = 0.0, InverseRadius = 0.0, Side = 1.0;
  // The points sorted by the cell (of side R) they lie in, and per cell
  // (x fastest) the first of its points: Start[c] .. Start[c + 1].
  Point3 Lo = Point3::Zero();
  int Cells[3] = { 0, 0, 0 };
  std::vector<std::size_t> Start;
  std::vector<double> PX, PY, PZ, W;
};
}
