#include "ImportGeometry.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace geosketch
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Degree = Pi / 180.0;
}

Eigen::Vector3d gempyPole(double azimuth, double dip, double polarity)
{
  const double a = azimuth * Degree, d = dip * Degree;
  return Eigen::Vector3d(std::sin(d) * std::sin(a), std::sin(d) * std::cos(a), std::cos(d)) * polarity;
}

void dipOfNormal(const Eigen::Vector3d& normal, double& dip, double& dipDirection)
{
  const double length = normal.norm();
  if (!(length > 0) || !std::isfinite(length))
    throw std::invalid_argument("the orientation has no direction (zero pole vector)");
  const Eigen::Vector3d n = normal / length;
  dip = std::acos(std::clamp(n.z(), -1.0, 1.0)) / Degree;
  const double horizontal = std::hypot(n.x(), n.y());
  dipDirection = horizontal > 1e-12 ? std::atan2(n.x(), n.y()) / Degree : 0.0;
  if (dipDirection < 0)
    dipDirection += 360.0;
  if (dipDirection >= 360.0)
    dipDirection -= 360.0;
}

bool fitPlane(const std::vector<Point3>& points, Point3& centroid, Eigen::Vector3d& normal)
{
  if (points.size() < 3)
    return false;
  centroid = Point3::Zero();
  for (const auto& p : points)
    centroid += p;
  centroid /= double(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points)
    cov += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d values = eig.eigenvalues(); // ascending
  if (!(values(1) > 1e-12 * std::max(values(2), 1e-300)))
    return false; // on a line
  normal = eig.eigenvectors().col(0).normalized();
  return true;
}

Structure faultFromPlane(const Point3& centre, const Eigen::Vector3d& normalIn, const MapFrame& map)
{
  Eigen::Vector3d n = normalIn.normalized();
  if (n.z() < 0)
    n = -n; // the upward normal leans toward the hanging wall
  const double horizontal = std::hypot(n.x(), n.y());
  if (!(horizontal > 1e-9))
    throw std::invalid_argument("the fault plane is horizontal; a fault needs a dip");
  const Point2 m(n.x() / horizontal, n.y() / horizontal); // dip direction
  const double dip = std::atan2(horizontal, n.z());
  Structure st;
  st.type = StructureType::NormalFault;
  st.dip = dip / Degree;
  st.hangingWall = Side::Right;
  // The plane meets z = top along the strike line through this point.
  const double run = std::abs(n.z()) > 1e-12 ? (map.top - centre.z()) * n.z() / horizontal : 0.0;
  const Point2 onTop = Point2(centre.x(), centre.y()) - m * run;
  const Point2 strike(-m.y(), m.x()); // the dip is to the right of it
  const Box2& b = map.bounds;
  const Point2 middle(0.5 * (b.xmin + b.xmax), 0.5 * (b.ymin + b.ymax));
  const Point2 nearest = onTop + strike * strike.dot(middle - onTop);
  const double d = b.diagonal();
  Point2 a = nearest - strike * d, e = nearest + strike * d;
  double t0 = 0.0, t1 = 1.0;
  if (clipSegment(b, a, e, t0, t1) && t1 > t0)
  {
    const Point2 from = a + (e - a) * t0, to = a + (e - a) * t1;
    a = from;
    e = to;
  }
  else
  {
    a = nearest - strike * (0.5 * d);
    e = nearest + strike * (0.5 * d);
  }
  st.trace = { a, e };
  return st;
}
}
