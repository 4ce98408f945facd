// Orientations of dense surfaces (SurfaceOrientations.h).
#include "SurfaceOrientations.h"

#include "ImportGeometry.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>

namespace geosketch
{
namespace
{
/// A surface's points hashed by x-y cell, for the points near a place.
class PointGrid
{
public:
  PointGrid(const std::vector<Point3>& points, double cell)
    : Points(points)
    , Cell(cell)
  {
    for (std::size_t i = 0; i < points.size(); ++i)
      Cells[key(cellOf(points[i].x()), cellOf(points[i].y()))].push_back(i);
  }
  /// The points within `radius` of p (in 3D, or in map view when
  /// `mapView`), passing `keep`.
  template <class Keep>
  void near(const Point3& p, double radius, Keep&& keep, std::vector<std::size_t>& found, bool mapView = false) const
  {
    found.clear();
    const long x0 = cellOf(p.x() - radius), x1 = cellOf(p.x() + radius), y0 = cellOf(p.y() - radius), y1 = cellOf(p.y() + radius);
    for (long x = x0; x <= x1; ++x)
      for (long y = y0; y <= y1; ++y)
      {
        const auto it = Cells.find(key(x, y));
        if (it == Cells.end())
          continue;
        for (std::size_t i : it->second)
          if ((mapView ? (Points[i] - p).head<2>().squaredNorm() : (Points[i] - p).squaredNorm()) <= radius * radius && keep(Points[i]))
            found.push_back(i);
      }
  }

private:
  long cellOf(double v) const { return static_cast<long>(std::floor(v / Cell)); }
  static std::uint64_t key(long x, long y)
  {
    return (std::uint64_t(static_cast<std::uint32_t>(x)) << 32) | std::uint64_t(static_cast<std::uint32_t>(y));
  }
  const std::vector<Point3>& Points;
  double Cell;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> Cells;
};
}

std::vector<SurfaceOrientationReport> addSurfaceOrientations(MapDocument& document,
  const std::vector<std::pair<Point3, Eigen::Vector3d>>& faults, const SurfaceOrientationOptions& options)
{
  std::map<std::string, std::vector<Point3>> pointsOf;
  for (const ContactObservation& c : document.contactObservations)
    pointsOf[c.rock].push_back(c.position);
  // The next younger and older rock of each rock's series.
  std::map<std::string, std::pair<std::string, std::string>> neighbours; // rock: younger, older
  for (const ColumnSeries& s : document.column)
    for (std::size_t i = 0; i < s.rocks.size(); ++i)
      neighbours[s.rocks[i]] = { i + 1 < s.rocks.size() ? s.rocks[i + 1] : std::string(), i > 0 ? s.rocks[i - 1] : std::string() };
  auto side = [&](const Point3& p)
  {
    std::uint64_t bits = 0;
    for (std::size_t f = 0; f < faults.size() && f < 64; ++f)
      if ((p - faults[f].first).dot(faults[f].second) >= 0)
        bits |= std::uint64_t(1) << f;
    return bits;
  };

  std::vector<SurfaceOrientationReport> reports;
  std::vector<OrientationObservation> added;
  for (const ColumnSeries& s : document.column)
    for (const std::string& rock : s.rocks)
    {
      const auto it = pointsOf.find(rock);
      if (it == pointsOf.end() || it->second.size() < options.minimumPoints)
        continue;
      const std::vector<Point3>& points = it->second;
      SurfaceOrientationReport report;
      report.rock = rock;
      report.points = points.size();
      Eigen::Vector2d lo(points[0].x(), points[0].y()), hi = lo;
      for (const Point3& p : points)
      {
        lo = lo.cwiseMin(Eigen::Vector2d(p.x(), p.y()));
        hi = hi.cwiseMax(Eigen::Vector2d(p.x(), p.y()));
      }
      const double area = std::max((hi - lo).prod(), 1e-12);
      const double h = std::sqrt(area / double(points.size()));
      report.cell = options.cellFactor * h;
      report.radius = options.radiusFactor * h;
      if (!(h > 0) || !std::isfinite(h))
        continue;
      // Sites: per cell, the point nearest its centre.
      std::map<std::pair<long, long>, std::size_t> site;
      for (std::size_t i = 0; i < points.size(); ++i)
      {
        const double cx = (points[i].x() - lo.x()) / report.cell, cy = (points[i].y() - lo.y()) / report.cell;
        const std::pair<long, long> c(static_cast<long>(std::floor(cx)), static_cast<long>(std::floor(cy)));
        auto distance = [&](std::size_t k)
        {
          const double dx = (points[k].x() - lo.x()) / report.cell - (c.first + 0.5), dy = (points[k].y() - lo.y()) / report.cell - (c.second + 0.5);
          return dx * dx + dy * dy;
        };
        const auto [at, fresh] = site.try_emplace(c, i);
        if (!fresh && distance(i) < distance(at->second))
          at->second = i;
      }
      const PointGrid grid(points, report.radius);
      const auto& [younger, older] = neighbours[rock];
      const std::vector<Point3> none;
      const std::vector<Point3>& youngerPoints = pointsOf.count(younger) ? pointsOf[younger] : none;
      const std::vector<Point3>& olderPoints = pointsOf.count(older) ? pointsOf[older] : none;
      const PointGrid youngerGrid(youngerPoints, 2 * report.radius), olderGrid(olderPoints, 2 * report.radius);
      std::vector<std::size_t> found;
      for (const auto& [cell, i] : site)
      {
        const Point3& p = points[i];
        const std::uint64_t wall = side(p);
        auto sameWall = [&](const Point3& q) { return side(q) == wall; };
        grid.near(p, report.radius, sameWall, found);
        if (found.size() < options.minimumNeighbours)
          continue;
        Point3 centre = Point3::Zero();
        for (std::size_t k : found)
          centre += points[k];
        centre /= double(found.size());
        Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
        for (std::size_t k : found)
        {
          const Eigen::Vector3d d = points[k] - centre;
          covariance += d * d.transpose();
        }
        covariance /= double(found.size());
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes(covariance);
        const Eigen::Vector3d spread = axes.eigenvalues().cwiseMax(0.0); // ascending
        if (spread[1] < 0.01 * spread[2] || std::sqrt(spread[0]) > 0.25 * report.radius)
          continue; // on a line, or no plane
        Eigen::Vector3d normal = axes.eigenvectors().col(0).normalized();
        // Turned to the younger side.
        auto sideOf = [&](const PointGrid& g, const std::vector<Point3>& from, double& sum)
        {
          std::vector<std::size_t> near;
          g.near(p, 2 * report.radius, sameWall, near, true);
          sum = 0;
          for (std::size_t k : near)
            sum += (from[k] - p).dot(normal);
          return !near.empty();
        };
        double sum = 0;
        if (sideOf(youngerGrid, youngerPoints, sum) && sum != 0)
        {
          if (sum < 0)
            normal = -normal;
          ++report.byYounger;
        }
        else if (sideOf(olderGrid, olderPoints, sum) && sum != 0)
        {
          if (sum > 0)
            normal = -normal;
          ++report.byOlder;
        }
        else
        {
          if (normal.z() < 0)
            normal = -normal;
          ++report.upwards;
        }
        OrientationObservation o;
        o.position = p;
        o.rock = rock;
        dipOfNormal(normal, o.dip, o.dipDirection);
        added.push_back(o);
        ++report.added;
      }
      reports.push_back(report);
    }
  document.orientationObservations.insert(document.orientationObservations.end(), added.begin(), added.end());
  return reports;
}
}
