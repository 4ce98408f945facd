#include "GradientLengths.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_map>

namespace geosketch
{
namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v)
{
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  const double upper = v[mid];
  if (v.size() % 2)
    return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)));
}

// One surface's points in map view, in square cells of the search radius.
class SurfaceHeights
{
public:
  SurfaceHeights(std::vector<Point3> points, const GradientLengthOptions& options)
    : Points(std::move(points)), Options(options)
  {
    Eigen::Vector2d lo = Points.front().head<2>(), hi = lo;
    for (const auto& p : Points)
      lo = lo.cwiseMin(p.head<2>()), hi = hi.cwiseMax(p.head<2>());
    const double area = std::max((hi - lo).prod(), 1e-12);
    Radius = options.radiusFactor * std::sqrt(area / static_cast<double>(Points.size()));
    for (std::size_t i = 0; i < Points.size(); ++i)
      Cells[key(cell(Points[i].x()), cell(Points[i].y()))].push_back(i);
  }

  /// The median height of the points around (x, y), where they surround it.
  std::optional<double> heightAt(double x, double y) const
  {
    std::vector<double> heights;
    std::vector<std::size_t> near;
    int quadrants = 0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
    const long long cx = cell(x), cy = cell(y);
    for (long long i = cx - 1; i <= cx + 1; ++i)
      for (long long j = cy - 1; j <= cy + 1; ++j)
      {
        const auto it = Cells.find(key(i, j));
        if (it == Cells.end())
          continue;
        for (const std::size_t k : it->second)
        {
          const Eigen::Vector2d d(Points[k].x() - x, Points[k].y() - y);
          if (d.squaredNorm() > Radius * Radius)
            continue;
          heights.push_back(Points[k].z());
          near.push_back(k);
          quadrants |= 1 << ((d.x() >= 0 ? 1 : 0) + (d.y() >= 0 ? 2 : 0));
          sum += d;
          second += d * d.transpose();
        }
      }
    if (heights.size() < Options.minimumNeighbours || quadrants != 15)
      return std::nullopt;
    const double n = static_cast<double>(heights.size());
    const Eigen::Matrix2d covariance = second / n - (sum / n) * (sum / n).transpose();
    const Eigen::Vector2d spread = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(covariance).eigenvalues();
    if (!(spread(0) >= spread(1) / 9.0)) // the smaller axis a third of the larger
      return std::nullopt;
    // The height of the quadric fitted to them by least squares (a median or
    // a plane would lie below a dome's top), or their median where they do
    // not determine one.
    if (heights.size() >= 12)
    {
      Eigen::MatrixXd a(static_cast<Eigen::Index>(near.size()), 6);
      Eigen::VectorXd b(static_cast<Eigen::Index>(near.size()));
      for (std::size_t i = 0; i < near.size(); ++i)
      {
        const double u = (Points[near[i]].x() - x) / Radius, v = (Points[near[i]].y() - y) / Radius;
        a.row(static_cast<Eigen::Index>(i)) << 1.0, u, v, u * u, u * v, v * v;
        b(static_cast<Eigen::Index>(i)) = Points[near[i]].z();
      }
      const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
      if (qr.rank() == 6)
      {
        const double fitted = qr.solve(b)(0);
        if (std::isfinite(fitted))
          return fitted;
      }
    }
    return median(std::move(heights));
  }

private:
  long long cell(double v) const { return static_cast<long long>(std::floor(v / Radius)); }
  static long long key(long long i, long long j) { return i * 1000003LL + j; }

  std::vector<Point3> Points;
  GradientLengthOptions Options;
  double Radius = 0.0;
  std::unordered_map<long long, std::vector<std::size_t>> Cells;
};

// Where an orientation lies among the rocks: the rocks whose ratio it takes
// and their local thicknesses.
struct Placement
{
  bool onSurface = false;
  int rock[2] = { -1, -1 };
  double thickness[2] = { NaN, NaN };
};
}

GradientLengths gradientLengths(const std::vector<Point3>& points, const std::vector<int>& surfaces, int rocks,
  const std::vector<GradientConstraint>& gradients, const GradientLengthOptions& options)
{
  GradientLengths out;
  out.factor.assign(gradients.size(), 1.0);
  out.medianThickness.assign(static_cast<std::size_t>(std::max(rocks, 0)), NaN);
  std::vector<std::vector<Point3>> bySurface(out.medianThickness.size());
  for (std::size_t i = 0; i < points.size() && i < surfaces.size(); ++i)
    if (surfaces[i] >= 0 && surfaces[i] < rocks)
      bySurface[static_cast<std::size_t>(surfaces[i])].push_back(points[i]);
  std::vector<std::optional<SurfaceHeights>> heights(bySurface.size());
  std::size_t dense = 0;
  for (std::size_t s = 0; s < bySurface.size(); ++s)
    if (!bySurface[s].empty() && bySurface[s].size() >= options.minimumPoints)
      heights[s].emplace(std::move(bySurface[s]), options), ++dense;
  if (dense < 2)
    return out; // no rock has both its base and its top known as surfaces

  // Each orientation's place among the surfaces under it.
  std::vector<Placement> placement(gradients.size());
  std::vector<std::vector<double>> measured(out.medianThickness.size());
  for (std::size_t k = 0; k < gradients.size(); ++k)
  {
    const Point3& q = gradients[k].position;
    const double length = gradients[k].gradient.norm();
    const double up = length > 0 ? gradients[k].gradient.z() / length : 0.0;
    if (!(up > 0.1))
      continue; // steep or overturned beds: their thickness is not measured vertically
    std::vector<double> z(heights.size(), NaN);
    for (std::size_t s = 0; s < heights.size(); ++s)
      if (heights[s])
        if (const auto h = heights[s]->heightAt(q.x(), q.y()))
          z[s] = *h;
    // Rock a lies between surface a (its base) and surface a + 1.
    auto thickness = [&](int a)
    {
      if (a < 0 || a + 1 >= static_cast<int>(z.size()))
        return NaN;
      const double t = (z[static_cast<std::size_t>(a) + 1] - z[static_cast<std::size_t>(a)]) * up;
      return t > 0 ? t : NaN; // (NaN stays NaN)
    };
    Placement& p = placement[k];
    for (int s = 0; s < static_cast<int>(z.size()) && p.rock[0] < 0; ++s)
    {
      if (std::isnan(z[static_cast<std::size_t>(s)]))
        continue;
      const double above = thickness(s), below = thickness(s - 1);
      double near = std::numeric_limits<double>::infinity();
      for (const double t : { above, below })
        if (!std::isnan(t))
          near = std::min(near, 0.1 * t / up);
      if (std::isfinite(near) && std::abs(q.z() - z[static_cast<std::size_t>(s)]) <= near)
      {
        p.onSurface = true;
        p.rock[0] = s, p.thickness[0] = above;
        p.rock[1] = s - 1, p.thickness[1] = below;
      }
      else if (!std::isnan(above) && q.z() > z[static_cast<std::size_t>(s)] &&
        q.z() < z[static_cast<std::size_t>(s) + 1])
        p.rock[0] = s, p.thickness[0] = above;
    }
    for (int side = 0; side < 2; ++side)
      if (p.rock[side] >= 0 && !std::isnan(p.thickness[side]))
        measured[static_cast<std::size_t>(p.rock[side])].push_back(p.thickness[side]);
  }
  for (std::size_t a = 0; a < measured.size(); ++a)
    if (measured[a].size() >= options.minimumMeasures)
      out.medianThickness[a] = median(measured[a]);

  const double most = std::max(options.maximumFactor, 1.0);
  for (std::size_t k = 0; k < gradients.size(); ++k)
  {
    const Placement& p = placement[k];
    double logRatio = 0.0;
    int rocksTaken = 0;
    for (int side = 0; side < 2; ++side)
    {
      const int a = p.rock[side];
      if (a < 0)
        continue;
      const double m = out.medianThickness[static_cast<std::size_t>(a)];
      if (!std::isnan(m) && !std::isnan(p.thickness[side]))
        logRatio += std::log(m / p.thickness[side]), ++rocksTaken;
    }
    if (rocksTaken == 0)
      continue;
    // On a surface: the geometric mean of the two rocks' ratios (a rock not
    // measured counting 1); within a rock: its ratio.
    const double f = std::clamp(std::exp(p.onSurface ? 0.5 * logRatio : logRatio), 1.0 / most, most);
    out.factor[k] = f;
    if (f != 1.0)
    {
      if (out.lengthened == 0)
        out.smallest = out.largest = f;
      out.smallest = std::min(out.smallest, f), out.largest = std::max(out.largest, f);
      ++out.lengthened;
    }
  }
  return out;
}
}
