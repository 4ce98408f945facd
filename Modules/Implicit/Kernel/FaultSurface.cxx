#include "FaultSurface.h"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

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

std::vector<Point3> smoothedFaultPoints(const std::vector<Point3>& points, double step)
{
  if (points.size() < 6 || !(step > 0))
    return points;
  Point3 centre = Point3::Zero();
  for (const Point3& p : points)
    centre += p;
  centre /= static_cast<double>(points.size());
  Eigen::MatrixXd D(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    D.row(static_cast<Eigen::Index>(i)) = (points[i] - centre).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(D, Eigen::ComputeThinV);
  const Eigen::Vector3d sv = svd.singularValues();
  if (!(sv(1) > 1e-6 * sv(0)))
    return points; // (on a line: no plane to fit over)
  const Eigen::Vector3d e1 = svd.matrixV().col(0), e2 = svd.matrixV().col(1), m = svd.matrixV().col(2);
  // Off the points' own plane, w = f(u, v): a quadric by least squares
  // (a plane where the points do not pin one down), u and v scaled to the
  // points' extent for the fit's conditioning.
  std::vector<double> u(points.size()), v(points.size()), w(points.size());
  double extent = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const Eigen::Vector3d d = points[i] - centre;
    u[i] = d.dot(e1), v[i] = d.dot(e2), w[i] = d.dot(m);
    extent = std::max({ extent, std::abs(u[i]), std::abs(v[i]) });
  }
  auto terms = [&](double a, double b, int count)
  {
    const double x = a / extent, y = b / extent;
    Eigen::VectorXd t(count);
    const double all[6] = { 1.0, x, y, x * x, x * y, y * y };
    for (int k = 0; k < count; ++k)
      t(k) = all[k];
    return t;
  };
  int count = 6;
  Eigen::VectorXd coefficients;
  for (; count >= 3; count -= 3)
  {
    Eigen::MatrixXd A(static_cast<Eigen::Index>(points.size()), count);
    Eigen::VectorXd b(static_cast<Eigen::Index>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      A.row(static_cast<Eigen::Index>(i)) = terms(u[i], v[i], count).transpose();
      b(static_cast<Eigen::Index>(i)) = w[i];
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    if (qr.rank() == count)
    {
      coefficients = qr.solve(b);
      break;
    }
  }
  if (coefficients.size() == 0)
    return points;
  // Sampled every `step` over the points' footprint on the plane (a node
  // within `step` of a point).
  double u0 = u[0], u1 = u[0], v0 = v[0], v1 = v[0];
  for (std::size_t i = 0; i < points.size(); ++i)
    u0 = std::min(u0, u[i]), u1 = std::max(u1, u[i]), v0 = std::min(v0, v[i]), v1 = std::max(v1, v[i]);
  std::vector<Point3> out;
  const int nu = static_cast<int>(std::ceil((u1 - u0) / step)), nv = static_cast<int>(std::ceil((v1 - v0) / step));
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j)
    {
      const double a = u0 + (u1 - u0) * (nu ? double(i) / nu : 0.0), b = v0 + (v1 - v0) * (nv ? double(j) / nv : 0.0);
      bool near = false;
      for (std::size_t k = 0; k < points.size() && !near; ++k)
        near = (u[k] - a) * (u[k] - a) + (v[k] - b) * (v[k] - b) <= step * step;
      if (near)
        out.push_back(centre + a * e1 + b * e2 + terms(a, b, count).dot(coefficients) * m);
    }
  return out;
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
  // Only the part of the trace near the model shapes the surface in it: the
  // map grown by half its diagonal and by the distance the fault travels
  // sideways from the surface to the base. Farther parts are not sampled (a
  // trace reaching kilometres past a small map would otherwise give the
  // solver thousands of points that decide nothing in the box).
  const double reach = 0.5 * map.bounds.diagonal() + height * run;
  const Box2 near{ map.bounds.xmin - reach, map.bounds.ymin - reach, map.bounds.xmax + reach,
    map.bounds.ymax + reach };
  struct Piece
  {
    Point2 a, b;         // the part of a trace segment near the map
    Eigen::Vector3d n;   // the segment's normal
    bool continues;      // the next segment starts at b
  };
  std::vector<Piece> pieces;
  double total = 0.0;
  bool hasLength = false;
  for (std::size_t i = 0; i + 1 < fault.trace.size(); ++i)
  {
    const Point2 a0 = fault.trace[i], b0 = fault.trace[i + 1];
    if ((b0 - a0).norm() == 0.0)
      continue;
    hasLength = true;
    double t0 = 0.0, t1 = 1.0;
    if (!clipSegment(near, a0, b0, t0, t1) || !(t1 > t0))
      continue;
    const Point2 a = t0 == 0.0 ? a0 : Point2(a0 + (b0 - a0) * t0);
    const Point2 b = t1 == 1.0 ? b0 : Point2(a0 + (b0 - a0) * t1);
    if ((b - a).norm() == 0.0)
      continue;
    pieces.push_back({ a, b, faultNormal(b0 - a0, fault.hangingWall, fault.dip),
      t1 == 1.0 && i + 2 < fault.trace.size() });
    total += (b - a).norm();
  }
  // At most MaxTraceSamples points along the trace (a very low dip reaches far).
  constexpr double MaxTraceSamples = 600.0;
  const double step = std::max(spacing, total / MaxTraceSamples);
  FaultConstraints out;
  std::vector<Eigen::Vector3d> planeNormal; // per value: its piece's normal
  for (const Piece& piece : pieces)
  {
    const Point2 a = piece.a, b = piece.b;
    const Eigen::Vector3d& n = piece.n;
    const Point2 m = Point2(n.x(), n.y()) / std::max(std::sin(dip), 1e-300);
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 0; k <= steps; ++k)
    {
      if (k == steps && piece.continues)
        break; // the next segment starts here
      const Point2 p = a + (b - a) * (double(k) / steps);
      for (double depth : { 0.0, 0.5 * height, height })
      {
        const Point2 q = p + m * (depth * run);
        out.values.push_back({ Point3(q.x(), q.y(), map.top - depth), 0.0 });
        planeNormal.push_back(n);
      }
    }
    const Point2 mid = 0.5 * (a + b);
    out.gradients.push_back({ Point3(mid.x(), mid.y(), map.top), n });
  }
  if (out.gradients.empty())
    throw std::invalid_argument(name(fault, structureIndex) +
      (hasLength ? ": the trace passes nowhere near the map" : ": the trace has no length"));
  if (!fault.surfacePoints.empty())
  {
    // Points on the fault itself: the surface follows them (their smooth
    // fit, smoothedFaultPoints), and the plane's points stand only where no
    // point lies within twice `spacing`
    // along the plane (measured in the plane: the points may lie a hundred
    // metres off it, and a plane's point beside them would fold the
    // surface). The normals on the trace still say which side is the
    // hanging wall.
    const double reachAlong = 2 * spacing;
    std::vector<ValueConstraint> kept;
    for (std::size_t k = 0; k < out.values.size(); ++k)
    {
      const Eigen::Vector3d& n = planeNormal[k];
      bool near = false;
      for (std::size_t i = 0; i < fault.surfacePoints.size() && !near; ++i)
      {
        const Eigen::Vector3d d = fault.surfacePoints[i] - out.values[k].position;
        near = (d - d.dot(n) * n).squaredNorm() <= reachAlong * reachAlong;
      }
      if (!near)
        kept.push_back(out.values[k]);
    }
    out.values = std::move(kept);
    for (const Point3& p : smoothedFaultPoints(fault.surfacePoints, 0.5 * spacing))
      out.values.push_back({ p, 0.0 });
  }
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
