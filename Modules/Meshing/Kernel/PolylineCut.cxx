#include "PolylineCut.h"

#include "PolylineFilters.h"

#include "DocumentError.h"
#include "SegmentPredicates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace geosketch
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/// The right-hand normal of a direction (x, y): (y, -x).
Point2 rightNormal(const Point2& t)
{
  return Point2(t.y(), -t.x());
}

double cross(const Point2& a, const Point2& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

/// Rotation by a multiple of 90 degrees (exact): quarter 0 identity, 1 by
/// -90 degrees (so +y becomes +x), 2 by 180, 3 by +90 (so -y becomes +x).
Point2 rotate(const Point2& p, int quarter)
{
  switch (quarter)
  {
    case 1: return Point2(p.y(), -p.x());
    case 2: return Point2(-p.x(), -p.y());
    case 3: return Point2(-p.y(), p.x());
    default: return p;
  }
}

/// Whether direction d points exactly along +x after rotation by `quarter`.
bool alongPlusX(const Point2& d, int quarter)
{
  const Point2 r = rotate(d, quarter);
  return r.y() == 0.0 && r.x() > 0.0;
}
} // namespace

/// The nearest piece of the line: a segment or ray interior, or a vertex.
struct PolylineCut::Nearest
{
  enum Kind
  {
    Segment,  // interior of segment `index`
    Vertex,   // vertex `index`
    StartRay, // interior of the ray before the first point
    EndRay    // interior of the ray after the last point
  };
  Kind kind = Segment;
  std::size_t index = 0;
  Point2 point = Point2::Zero(); // the nearest point
  double distance = 0.0;
};

PolylineCut::PolylineCut(const Polyline2& polyline)
{
  for (const Point2& p : polyline)
  {
    if (!p.allFinite())
      throw std::invalid_argument("a cut line's points must be finite numbers");
    if (Points.empty() || p != Points.back())
      Points.push_back(p);
  }
  if (Points.size() < 2)
    throw std::invalid_argument("a cut line needs at least two distinct points (found " +
      std::to_string(Points.size()) + " after dropping repeated points)");
  const std::size_t n = Points.size();
  for (std::size_t i = 0; i + 1 < n; ++i)
    Tangents.push_back((Points[i + 1] - Points[i]).normalized());
  StartRay = -Tangents.front();
  EndRay = Tangents.back();
  VertexNormals.resize(n);
  VertexNormals.front() = rightNormal(Tangents.front());
  VertexNormals.back() = rightNormal(Tangents.back());
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    const Point2 sum = rightNormal(Tangents[i - 1]) + rightNormal(Tangents[i]);
    // Zero only where the line turns back exactly onto itself; that is a
    // self-intersection, and the even-odd rule decides there.
    const double length = sum.norm();
    VertexNormals[i] = length > 0 ? Point2(sum / length) : rightNormal(Tangents[i - 1]);
  }
  Point2 low = Points.front(), high = Points.front();
  for (const Point2& p : Points)
  {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  Scale = std::max((high - low).norm(), std::numeric_limits<double>::min());

  // Self-intersection of the line with its rays. Every crossing of a ray
  // with a segment lies in the polyline's bounding box, so the rays stand in
  // as segments long enough to leave it; the two rays may also meet far
  // away, which is checked apart.
  const double reach = 2.0 * Scale + 1.0;
  Polyline2 extended;
  extended.reserve(n + 2);
  extended.push_back(Points.front() + StartRay * reach);
  extended.insert(extended.end(), Points.begin(), Points.end());
  extended.push_back(Points.back() + EndRay * reach);
  SelfIntersecting = findSelfIntersection(extended).has_value();
  if (!SelfIntersecting)
  {
    const Point2 p = Points.front(), q = Points.back();
    const double denominator = cross(StartRay, EndRay);
    if (denominator != 0.0)
    {
      const double s = cross(q - p, EndRay) / denominator;
      const double t = cross(q - p, StartRay) / denominator;
      SelfIntersecting = s >= 0.0 && t >= 0.0;
    }
  }
}

PolylineCut::Nearest PolylineCut::nearest(const Point2& q) const
{
  Nearest best;
  double bestSquared = std::numeric_limits<double>::infinity();
  auto consider = [&](Nearest::Kind kind, std::size_t index, const Point2& point)
  {
    const double d2 = (q - point).squaredNorm();
    if (d2 < bestSquared)
    {
      bestSquared = d2;
      best.kind = kind;
      best.index = index;
      best.point = point;
    }
  };
  const std::size_t n = Points.size();
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    const Point2 a = Points[i], b = Points[i + 1];
    const double length = (b - a).norm();
    const double s = (q - a).dot(Tangents[i]);
    if (s <= 0.0)
      consider(Nearest::Vertex, i, a);
    else if (s >= length)
      consider(Nearest::Vertex, i + 1, b);
    else
      consider(Nearest::Segment, i, a + Tangents[i] * s);
  }
  const double before = (q - Points.front()).dot(StartRay);
  if (before > 0.0)
    consider(Nearest::StartRay, 0, Points.front() + StartRay * before);
  const double after = (q - Points.back()).dot(EndRay);
  if (after > 0.0)
    consider(Nearest::EndRay, n - 1, Points.back() + EndRay * after);
  best.distance = std::sqrt(bestSquared);
  return best;
}

bool PolylineCut::oddCrossings(const Point2& query) const
{
  // Cast a ray from the query point along one of +x, +y, -x, -y (rotated to
  // +x) that neither ray of the line points along, and count its crossings
  // with the segments, the two rays and the closing arc at infinity, with
  // the half-open rule "a point is above when its y exceeds the query's".
  int quarter = 0;
  while (alongPlusX(StartRay, quarter) || alongPlusX(EndRay, quarter))
    ++quarter;
  const Point2 q = rotate(query, quarter);
  auto above = [&](const Point2& p) { return p.y() > q.y(); };
  bool odd = false;
  const std::size_t n = Points.size();
  Point2 a = rotate(Points.front(), quarter);
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    const Point2 b = rotate(Points[i + 1], quarter);
    if (above(a) != above(b))
    {
      // The crossing lies ahead (x > q.x) when q is left of an upward
      // segment or right of a downward one.
      const int side = orientation(a, b, q);
      if ((b.y() > a.y() && side > 0) || (b.y() < a.y() && side < 0))
        odd = !odd;
    }
    a = b;
  }
  // The rays: from p along d; the far end is above when d points up.
  auto rayCrosses = [&](const Point2& p, const Point2& d)
  {
    if (d.y() == 0.0 || above(p) == (d.y() > 0.0))
      return false;
    const double side = cross(d, q - p); // > 0: q left of the ray
    return (d.y() > 0.0 && side > 0.0) || (d.y() < 0.0 && side < 0.0);
  };
  if (rayCrosses(rotate(Points.front(), quarter), rotate(StartRay, quarter)))
    odd = !odd;
  if (rayCrosses(rotate(Points.back(), quarter), rotate(EndRay, quarter)))
    odd = !odd;
  // The arc at infinity turns clockwise from the end ray's direction to the
  // start ray's (a full turn when they point the same way); it crosses the
  // query ray when direction +x (angle 0) lies inside that turn.
  const Point2 endDirection = rotate(EndRay, quarter), startDirection = rotate(StartRay, quarter);
  const double beta = std::atan2(endDirection.y(), endDirection.x());
  const double alpha = std::atan2(startDirection.y(), startDirection.x());
  auto clockwise = [](double from, double to)
  {
    double turn = std::fmod(from - to, 2.0 * Pi);
    if (turn <= 0.0)
      turn += 2.0 * Pi;
    return turn; // in (0, 2 pi]
  };
  const bool sameDirection =
    orientation(Point2::Zero(), endDirection, startDirection) == 0 && endDirection.dot(startDirection) > 0;
  const double sweep = sameDirection ? 2.0 * Pi : clockwise(beta, alpha);
  if (clockwise(beta, 0.0) < sweep)
    odd = !odd;
  return odd;
}

double PolylineCut::value(const Point2& q, Point2* gradient) const
{
  const Nearest near = nearest(q);
  double sign;
  Point2 normal; // the positive side's normal of the nearest piece
  switch (near.kind)
  {
    case Nearest::Segment: normal = rightNormal(Tangents[near.index]); break;
    case Nearest::StartRay: normal = rightNormal(Tangents.front()); break;
    case Nearest::EndRay: normal = rightNormal(Tangents.back()); break;
    default: normal = VertexNormals[near.index]; break;
  }
  if (!SelfIntersecting)
  {
    if (near.kind == Nearest::Vertex)
      sign = (q - near.point).dot(normal) >= 0.0 ? 1.0 : -1.0;
    else
    {
      // A segment or a ray: the signed distance to its line, exactly.
      const Point2 origin = near.kind == Nearest::EndRay ? Points.back()
        : near.kind == Nearest::StartRay                 ? Points.front()
                                                         : Points[near.index];
      const double signedDistance = (q - origin).dot(normal);
      if (gradient)
        *gradient = normal;
      return signedDistance;
    }
  }
  else if (near.distance > 0.0)
    sign = oddCrossings(q) ? 1.0 : -1.0;
  else
  {
    // On the line: orient the piece's normal toward the positive side.
    sign = oddCrossings(q + normal * (1e-9 * Scale)) ? 1.0 : -1.0;
  }
  if (gradient)
    *gradient = near.distance > 0.0 ? Point2(sign * (q - near.point) / near.distance) : Point2(sign * normal);
  return sign * near.distance;
}

double PolylineCut::value(const Point3& x, Eigen::Vector3d* gradient) const
{
  Point2 g;
  const double v = value(Point2(x.x(), x.y()), gradient ? &g : nullptr);
  if (gradient)
    *gradient = Eigen::Vector3d(g.x(), g.y(), 0.0);
  return v;
}

std::optional<PolylineCut> documentCut(const MapDocument& document, const std::string& file)
{
  const std::optional<CutLine> line = document.cutLine();
  if (!line)
    return std::nullopt;
  try
  {
    PolylineCut raw(line->points); // at least two distinct points
    // De-noised as a contact stroke is (super-sampled at one pixel, reverse
    // Chaikin four times): a hand-drawn cut is as shaky as a contact.
    const Stroke& stroke = document.strokes[line->stroke];
    const double spacing = strokeSpacing(document.map.bounds, stroke.zoom ? &*stroke.zoom : nullptr);
    const Polyline2 smooth = processStroke(raw.points(), spacing, 4);
    return smooth.size() >= 2 ? PolylineCut(smooth) : raw;
  }
  catch (const std::invalid_argument& e)
  {
    throw DocumentError(file, appendPointer(appendPointer("/strokes", line->stroke), "points"), e.what());
  }
}
} // namespace geosketch
