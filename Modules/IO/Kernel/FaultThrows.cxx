#include "FaultThrows.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace geosketch
{
std::vector<HorizonThrow> measureFaultThrows(const MapDocument& doc, const Point3& centre, const Eigen::Vector3d& normalIn,
  const std::vector<Point3>& faultPoints, const FaultThrowOptions& options)
{
  std::vector<HorizonThrow> out;
  Eigen::Vector3d n = normalIn.normalized();
  if (!n.allFinite())
    return out;
  if (n.z() < 0)
    n = -n; // (into the hanging wall)
  Eigen::Vector3d strike(-n.y(), n.x(), 0.0);
  if (!(strike.norm() > 1e-9))
    return out; // a horizontal plane: no walls side by side
  strike.normalize();
  // The stretch along the strike where the fault is known.
  double from = -std::numeric_limits<double>::infinity(), to = -from;
  if (!faultPoints.empty())
  {
    from = to = strike.dot(faultPoints.front() - centre);
    for (const Point3& p : faultPoints)
    {
      const double s = strike.dot(p - centre);
      from = std::min(from, s), to = std::max(to, s);
    }
  }
  std::map<std::string, std::vector<Point3>> horizons;
  for (const ContactObservation& o : doc.contactObservations)
    horizons[o.rock].push_back(o.position);
  for (const auto& [rock, points] : horizons)
  {
    if (points.size() < 2 * options.minimumPoints)
      continue;
    // The horizon's spacing: its map area per point.
    double x0 = points.front().x(), x1 = x0, y0 = points.front().y(), y1 = y0;
    for (const Point3& p : points)
      x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    const double spacing = std::sqrt((x1 - x0) * (y1 - y0) / static_cast<double>(points.size()));
    const double band = options.bandFactor * spacing;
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
    const double middle = 0.5 * (lo + hi);
    struct Wall
    {
      std::vector<Eigen::Vector3d> rows; // (1, s, d)
      std::vector<double> z;
      double least = std::numeric_limits<double>::infinity(), most = -std::numeric_limits<double>::infinity();
    } walls[2]; // 0: hanging wall, 1: footwall
    for (const Point3& p : points)
    {
      const double d = n.dot(p - centre), s = strike.dot(p - centre);
      if (!(std::abs(d) < band) || s < lo || s > hi || d == 0.0)
        continue;
      Wall& w = walls[d > 0 ? 0 : 1];
      w.rows.emplace_back(1.0, s - middle, d);
      w.z.push_back(p.z());
      w.least = std::min(w.least, s), w.most = std::max(w.most, s);
    }
    double cutoff[2];
    bool measured = true;
    for (int k = 0; k < 2 && measured; ++k)
    {
      const Wall& w = walls[k];
      measured = w.rows.size() >= options.minimumPoints && w.most - w.least >= (hi - lo) / 3.0;
      if (!measured)
        break;
      Eigen::MatrixXd A(static_cast<Eigen::Index>(w.rows.size()), 3);
      Eigen::VectorXd b(static_cast<Eigen::Index>(w.rows.size()));
      for (std::size_t i = 0; i < w.rows.size(); ++i)
      {
        A.row(static_cast<Eigen::Index>(i)) = w.rows[i].transpose();
        b(static_cast<Eigen::Index>(i)) = w.z[i];
      }
      const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
      measured = qr.rank() == 3;
      if (measured)
        cutoff[k] = qr.solve(b)(0); // (at s = middle, d = 0)
      measured = measured && std::isfinite(cutoff[k]);
    }
    if (!measured)
      continue;
    HorizonThrow h;
    h.rock = rock;
    h.z = cutoff[0];
    h.measured = cutoff[1] - cutoff[0];
    h.band = band;
    h.hangingWallPoints = walls[0].rows.size();
    h.footwallPoints = walls[1].rows.size();
    out.push_back(h);
  }
  std::sort(out.begin(), out.end(), [](const HorizonThrow& a, const HorizonThrow& b) { return a.z < b.z; });
  return out;
}
}
