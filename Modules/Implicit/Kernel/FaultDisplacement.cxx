#include "FaultDisplacement.h"

#include <algorithm>
#include <cmath>

namespace geosketch
{
namespace
{
double smoothstep(double t)
{
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}
}

bool isFaultTip(const Point2& p, const Box2& b)
{
  const double tol = 1e-3 * b.diagonal();
  return p.x() > b.xmin + tol && p.x() < b.xmax - tol && p.y() > b.ymin + tol && p.y() < b.ymax - tol;
}

FaultDisplacement::FaultDisplacement(const Structure& fault, const MapFrame& map, Hbrbf surface, double throwValue,
  std::vector<std::array<double, 2>> profile)
  : Surface(std::move(surface))
  , Trace(fault.trace)
  , Throw(std::max(0.0, throwValue))
  , Sense(fault.type == StructureType::ReverseFault ? -1.0 : 1.0)
  , Profile(std::move(profile))
{
  if (!Profile.empty())
  {
    Throw = 0.0;
    for (auto& [z, t] : Profile)
      Throw = std::max(Throw, t = std::max(0.0, t));
  }
  Arc.push_back(0.0);
  for (std::size_t i = 0; i + 1 < Trace.size(); ++i)
    Arc.push_back(Arc.back() + (Trace[i + 1] - Trace[i]).norm());
  Length = Arc.back();
  if (!Trace.empty())
  {
    TaperStart = isFaultTip(Trace.front(), map.bounds);
    TaperEnd = isFaultTip(Trace.back(), map.bounds);
  }
}

double FaultDisplacement::taper(const Point3& x) const
{
  if (!(TaperStart || TaperEnd) || Trace.size() < 2 || !(Length > 0))
    return 1.0;
  // The nearest point of the trace in plan: its arc length, and whether the
  // point lies beyond an end.
  const Point2 p(x.x(), x.y());
  double best = std::numeric_limits<double>::infinity(), s = 0.0;
  for (std::size_t i = 0; i + 1 < Trace.size(); ++i)
  {
    const Point2 a = Trace[i], d = Trace[i + 1] - Trace[i];
    const double l2 = d.squaredNorm();
    double t = l2 > 0 ? (p - a).dot(d) / l2 : 0.0;
    // Beyond the ends of the whole trace, keep the signed overshoot.
    if (i > 0)
      t = std::max(t, 0.0);
    if (i + 2 < Trace.size())
      t = std::min(t, 1.0);
    const Point2 q = a + d * std::clamp(t, 0.0, 1.0);
    const double dist = (p - q).squaredNorm();
    if (dist < best)
    {
      best = dist;
      s = Arc[i] + t * std::sqrt(l2);
    }
  }
  const double ramp = 0.25 * Length;
  double w = 1.0;
  if (TaperStart)
    w = std::min(w, smoothstep(s / ramp));
  if (TaperEnd)
    w = std::min(w, smoothstep((Length - s) / ramp));
  return w;
}

Eigen::Vector3d FaultDisplacement::unitRestoration(const Point3& x) const
{
  // One pass over the centres for the side and the direction together.
  Eigen::Vector3d g;
  if (!(Surface.valueAndGradient(x, g) > 0.0))
    return Eigen::Vector3d::Zero();
  return restorationAlong(x, g);
}

Eigen::Vector3d FaultDisplacement::hangingWallRestoration(const Point3& x) const
{
  return restorationAlong(x, Surface.gradient(x));
}

Eigen::Vector3d FaultDisplacement::restorationAlong(const Point3& x, const Eigen::Vector3d& g) const
{
  const double norm = g.norm();
  if (!(norm > 0))
    return Eigen::Vector3d::Zero();
  const Eigen::Vector3d n = g / norm;
  // The up-dip direction in the fault plane: z projected onto the plane.
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - n.z() * n;
  if (!(up.z() > 1e-9))
    return Eigen::Vector3d::Zero(); // a horizontal fault plane has no dip to move along
  up /= up.z();
  return Sense * taper(x) * up;
}

double FaultDisplacement::throwAt(double z) const
{
  if (Profile.empty())
    return Throw;
  if (!(z > Profile.front()[0]))
    return Profile.front()[1];
  if (!(z < Profile.back()[0]))
    return Profile.back()[1];
  const auto above = std::upper_bound(Profile.begin(), Profile.end(), z,
    [](double v, const std::array<double, 2>& e) { return v < e[0]; });
  const auto& b = *above;
  const auto& a = *(above - 1);
  const double t = (z - a[0]) / (b[0] - a[0]);
  return a[1] + t * (b[1] - a[1]);
}

Point3 FaultDisplacement::restore(const Point3& x) const
{
  if (!(Throw > 0))
    return x;
  return x + throwAt(x.z()) * unitRestoration(x);
}

Point3 FaultDisplacement::restoreAs(const Point3& x, bool hangingWall) const
{
  if (!hangingWall || !(Throw > 0))
    return x;
  return x + throwAt(x.z()) * hangingWallRestoration(x);
}

Point3 FaultDisplacement::restoreHangingWall(const Point3& x, const Eigen::Vector3d& gradient) const
{
  if (!(Throw > 0))
    return x;
  return x + throwAt(x.z()) * restorationAlong(x, gradient);
}
}
