#include "FaultSurface.h"

#include <cmath>
#include <stdexcept>

namespace geosketch
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

std::string name(const Structure& fault, int index)
{
  return std::string(structureTypeName(fault.type)) +
    (index >= 0 ? " (structure " + std::to_string(index) + ")" : std::string());
}
}

Eigen::Vector3d faultNormal(const Point2& along, Side hangingWall, double dipDegrees)
{
  const Point2 t = along.normalized();
  // Left of the direction (x, y) is (-y, x).
  const Point2 m = hangingWall == Side::Left ? Point2(-t.y(), t.x()) : Point2(t.y(), -t.x());
  const double dip = dipDegrees * Pi / 180.0;
  return Eigen::Vector3d(std::sin(dip) * m.x(), std::sin(dip) * m.y(), std::cos(dip));
}

FaultConstraints faultConstraints(
  const Structure& fault, const MapFrame& map, double spacing, int structureIndex)
{
  if (!isFault(fault.type))
    throw std::invalid_argument(name(fault, structureIndex) + " is not a fault");
  if (!(fault.dip > 0.0))
    throw std::invalid_argument(name(fault, structureIndex) + ": a fault needs a dip above 0 degrees");
  if (fault.hangingWall == Side::Unspecified)
    throw std::invalid_argument(name(fault, structureIndex) + ": the hanging wall side is missing");
  if (!(spacing > 0))
    throw std::invalid_argument("fault constraints: spacing must be positive");
  const double dip = fault.dip * Pi / 180.0;
  const double height = map.top - map.bottom;
  // Horizontal distance the fault travels per unit of depth toward the hanging wall.
  const double run = std::cos(dip) / std::sin(dip);
  FaultConstraints out;
  for (std::size_t i = 0; i + 1 < fault.trace.size(); ++i)
  {
    const Point2 a = fault.trace[i], b = fault.trace[i + 1];
    const double length = (b - a).norm();
    if (length == 0.0)
      continue;
    const Eigen::Vector3d n = faultNormal(b - a, fault.hangingWall, fault.dip);
    const Point2 m = Point2(n.x(), n.y()) / std::max(std::sin(dip), 1e-300);
    const int steps = std::max(1, static_cast<int>(std::ceil(length / spacing)));
    for (int k = 0; k <= steps; ++k)
    {
      if (k == steps && i + 2 < fault.trace.size())
        break; // the next segment starts here
      const Point2 p = a + (b - a) * (double(k) / steps);
      for (double depth : { 0.0, 0.5 * height, height })
      {
        const Point2 q = p + m * (depth * run);
        out.values.push_back({ Point3(q.x(), q.y(), map.top - depth), 0.0 });
      }
    }
    const Point2 mid = 0.5 * (a + b);
    out.gradients.push_back({ Point3(mid.x(), mid.y(), map.top), n });
  }
  if (out.gradients.empty())
    throw std::invalid_argument(name(fault, structureIndex) + ": the trace has no length");
  return out;
}

Hbrbf solveFaultSurface(
  const Structure& fault, const MapFrame& map, int structureIndex, HbrbfReport* report)
{
  const Box2& b = map.bounds;
  const double spacing = b.diagonal() / 20.0;
  const FaultConstraints c = faultConstraints(fault, map, spacing, structureIndex);
  const Box3 box{ Point3(b.xmin, b.ymin, map.bottom), Point3(b.xmax, b.ymax, map.top) };
  return Hbrbf::solve(c.values, c.gradients, box, 1e-9, report);
}
}
