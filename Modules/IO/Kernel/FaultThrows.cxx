#include "FaultThrows.h"

#include <Eigen/LU>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <tuple>

namespace geosketch
{
std::optional<HorizonThrow> measureHorizonThrow(const std::string& rock, const std::vector<Point3>& points,
  const Point3& centre, const Eigen::Vector3d& n, const Eigen::Vector3d& strike, double lo, double hi, double band,
  double height, const FaultThrowOptions& options)
{
  const double middle = 0.5 * (lo + hi);
  // Both walls' points in one fit, z = a + b s + c d + t w (w = 1 on the
  // hanging wall): the horizon's slopes shared by the walls, so that the
  // relief of a rough horizon near the fault is not extrapolated twice.
  struct Wall
  {
    std::size_t points = 0;
    double least = std::numeric_limits<double>::infinity(), most = -std::numeric_limits<double>::infinity();
  } walls[2]; // 0: hanging wall, 1: footwall
  std::vector<Eigen::Vector4d> rows;
  std::vector<double> z;
  for (const Point3& p : points)
  {
    const double d = n.dot(p - centre), s = strike.dot(p - centre);
    if (!(std::abs(d) < band) || s < lo || s > hi || d == 0.0)
      continue;
    Wall& w = walls[d > 0 ? 0 : 1];
    rows.emplace_back(1.0, s - middle, d, d > 0 ? 1.0 : 0.0);
    z.push_back(p.z());
    ++w.points;
    w.least = std::min(w.least, s), w.most = std::max(w.most, s);
  }
  bool measured = true;
  for (const Wall& w : walls)
    measured = measured && w.points >= options.minimumPoints && w.most - w.least >= (hi - lo) / 3.0;
  if (!measured)
    return std::nullopt;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), 4);
  Eigen::VectorXd b(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    A.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
    b(static_cast<Eigen::Index>(i)) = z[i];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() != 4)
    return std::nullopt;
  const Eigen::Vector4d x = qr.solve(b);
  // The fit's misfit (its residual's root mean square) and the throw's
  // standard error: a horizon whose walls one set of slopes does not fit
  // (a fold beside the fault) or too few picks pin down is not measured.
  const double sigma2 = (A * x - b).squaredNorm() / std::max(1.0, static_cast<double>(rows.size()) - 4.0);
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(Eigen::Matrix4d(A.transpose() * A));
  if (!lu.isInvertible())
    return std::nullopt;
  const double error = std::sqrt(std::max(0.0, sigma2 * lu.inverse()(3, 3))), misfit = std::sqrt(sigma2);
  if (!(error <= options.maximumError * height) || !(misfit <= options.maximumMisfit * height))
    return std::nullopt;
  // (The cutoffs at s = middle, d = 0: the hanging wall's a + t, the
  // footwall's a.)
  const double cutoff[2] = { x(0) + x(3), x(0) };
  if (!std::isfinite(cutoff[0]) || !std::isfinite(cutoff[1]))
    return std::nullopt;
  HorizonThrow h;
  h.rock = rock;
  h.z = cutoff[0];
  h.measured = cutoff[1] - cutoff[0];
  h.band = band;
  h.error = error;
  h.misfit = misfit;
  h.hangingWallPoints = walls[0].points;
  h.footwallPoints = walls[1].points;
  return h;
}

std::optional<FaultFrame> faultFrame(const Eigen::Vector3d& normal)
{
  Eigen::Vector3d n = normal.normalized();
  if (!n.allFinite())
    return std::nullopt;
  if (n.z() < 0)
    n = -n; // (into the hanging wall)
  Eigen::Vector3d strike(-n.y(), n.x(), 0.0);
  if (!(strike.norm() > 1e-9))
    return std::nullopt;
  return FaultFrame{ n, strike.normalized() };
}

std::pair<double, double> stretchAlong(const std::vector<Point3>& points, const Point3& centre, const Eigen::Vector3d& strike)
{
  double from = strike.dot(points.front() - centre), to = from;
  for (const Point3& p : points)
  {
    const double s = strike.dot(p - centre);
    from = std::min(from, s), to = std::max(to, s);
  }
  return { from, to };
}

double horizonSpacing(const std::vector<Point3>& points)
{
  if (points.empty())
    return 0.0;
  double x0 = points.front().x(), x1 = x0, y0 = points.front().y(), y1 = y0;
  for (const Point3& p : points)
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  return std::sqrt((x1 - x0) * (y1 - y0) / static_cast<double>(points.size()));
}

std::vector<HorizonThrow> measureFaultThrows(const MapDocument& doc, const Point3& centre, const Eigen::Vector3d& normalIn,
  const std::vector<Point3>& faultPoints, const FaultThrowOptions& options)
{
  std::vector<HorizonThrow> out;
  const std::optional<FaultFrame> frame = faultFrame(normalIn);
  if (!frame)
    return out;
  const Eigen::Vector3d &n = frame->normal, &strike = frame->strike;
  // The stretch along the strike where the fault is known.
  double from = -std::numeric_limits<double>::infinity(), to = -from;
  if (!faultPoints.empty())
    std::tie(from, to) = stretchAlong(faultPoints, centre, strike);
  std::map<std::string, std::vector<Point3>> horizons;
  for (const ContactObservation& o : doc.contactObservations)
    horizons[o.rock].push_back(o.position);
  for (const auto& [rock, points] : horizons)
  {
    if (points.size() < 2 * options.minimumPoints)
      continue;
    const double spacing = horizonSpacing(points);
    // (Where the fault is known, the band is a share of its own stretch, at
    // least a point spacing: the same band however densely the horizon is
    // picked. Else a few spacings of the horizon's picks.)
    const double band = faultPoints.empty() || !(to > from) ? options.bandFactor * spacing
                                                            : std::max(options.stretchShare * (to - from), spacing);
    if (!(band > 0))
      continue;
    // The stretch: the fault's own, else where this horizon is near the plane.
    double lo = from, hi = to;
    if (faultPoints.empty())
    {
      lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const Point3& p : points)
        if (std::abs(n.dot(p - centre)) < band)
        {
          const double s = strike.dot(p - centre);
          lo = std::min(lo, s), hi = std::max(hi, s);
        }
      if (!(hi > lo))
        continue;
    }
    if (const std::optional<HorizonThrow> h =
          measureHorizonThrow(rock, points, centre, n, strike, lo, hi, band, doc.map.top - doc.map.bottom, options))
      out.push_back(*h);
  }
  std::sort(out.begin(), out.end(), [](const HorizonThrow& a, const HorizonThrow& b) { return a.z < b.z; });
  return out;
}
}
