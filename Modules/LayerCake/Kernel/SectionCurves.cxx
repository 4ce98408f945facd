#include "SectionCurves.h"

#include "SegmentPredicates.h"

#include <algorithm>
#include <utility>
#include <cmath>
#include <limits>

namespace geosketch
{
namespace
{
double cross(const Point2& a, const Point2& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

Polyline2 withoutRepeats(const Polyline2& points)
{
  Polyline2 out;
  for (const Point2& p : points)
    if (out.empty() || p != out.back())
      out.push_back(p);
  return out;
}
}

Polyline2 densify(const Polyline2& points, double spacing)
{
  Polyline2 out;
  if (points.empty())
    return out;
  out.push_back(points.front());
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    const Point2 a = points[i - 1], b = points[i];
    const double length = (b - a).norm();
    const int parts = spacing > 0 ? static_cast<int>(std::ceil(length / spacing)) : 1;
    for (int k = 1; k < parts; ++k)
      out.push_back(a + (b - a) * (static_cast<double>(k) / parts));
    out.push_back(b);
  }
  return out;
}

CurveFault checkFunctionOfX(const Polyline2& points)
{
  const Polyline2 p = withoutRepeats(points);
  if (p.size() < 2)
    return CurveFault::NotAFunctionOfX;
  if (findSelfIntersection(p))
    return CurveFault::SelfIntersection;
  int direction = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
  {
    const double dx = p[i].x() - p[i - 1].x();
    if (dx == 0.0)
      return CurveFault::NotAFunctionOfX;
    const int d = dx > 0 ? 1 : -1;
    if (direction != 0 && d != direction)
      return CurveFault::NotAFunctionOfX;
    direction = d;
  }
  return CurveFault::None;
}

Polyline2 orderedByX(const Polyline2& points)
{
  Polyline2 p = withoutRepeats(points);
  if (p.size() >= 2 && p.back().x() < p.front().x())
    std::reverse(p.begin(), p.end());
  return p;
}

double heightAt(const Polyline2& ordered, double x)
{
  if (x <= ordered.front().x())
    return ordered.front().y();
  if (x >= ordered.back().x())
    return ordered.back().y();
  const auto it = std::upper_bound(
    ordered.begin(), ordered.end(), x, [](double v, const Point2& q) { return v < q.x(); });
  const Point2& b = *it;
  const Point2& a = *(it - 1);
  const double t = (x - a.x()) / (b.x() - a.x());
  return a.y() + t * (b.y() - a.y());
}

Polyline2 spanSection(const Polyline2& ordered, double width)
{
  Polyline2 out;
  out.emplace_back(0.0, heightAt(ordered, 0.0));
  for (const Point2& p : ordered)
    if (p.x() > 0.0 && p.x() < width)
      out.push_back(p);
  out.emplace_back(width, heightAt(ordered, width));
  return out;
}

double distanceToPolyline(const Polyline2& line, const Point2& p, Point2* closest)
{
  double best = std::numeric_limits<double>::infinity();
  Point2 at = line.empty() ? p : line.front();
  if (line.size() == 1)
    best = (p - line.front()).norm();
  for (std::size_t i = 1; i < line.size(); ++i)
  {
    const Point2 a = line[i - 1], d = line[i] - a;
    const double l2 = d.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
    const Point2 q = a + t * d;
    const double dist = (p - q).norm();
    if (dist < best)
    {
      best = dist;
      at = q;
    }
  }
  if (closest)
    *closest = at;
  return best;
}

int sideOfCurve(const Polyline2& curve, const Point2& p, double tolerance)
{
  // One pass: the crossings of the ray from p toward +x with the polygon
  // (the curve closed far below), and whether p is on the curve.
  double low = p.y();
  bool inside = false;
  const double t2 = tolerance * tolerance;
  auto edge = [&](const Point2& a, const Point2& b) {
    if ((a.y() > p.y()) != (b.y() > p.y()))
    {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x)
        inside = !inside;
    }
  };
  for (std::size_t i = 1; i < curve.size(); ++i)
  {
    const Point2& a = curve[i - 1];
    const Point2& b = curve[i];
    low = std::min(low, a.y());
    edge(a, b);
    // On the curve? Only segments whose box comes within the tolerance.
    if (p.x() < std::min(a.x(), b.x()) - tolerance || p.x() > std::max(a.x(), b.x()) + tolerance ||
      p.y() < std::min(a.y(), b.y()) - tolerance || p.y() > std::max(a.y(), b.y()) + tolerance)
      continue;
    const Point2 d = b - a;
    const double l2 = d.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
    if ((p - (a + t * d)).squaredNorm() <= t2)
      return 0;
  }
  if (curve.size() == 1 && (p - curve.front()).squaredNorm() <= t2)
    return 0;
  low = std::min(low, curve.back().y());
  low -= 1.0 + std::abs(low);
  // Down the curve's right end, along y = low, up its left end.
  const Point2 rightLow(curve.back().x(), low), leftLow(curve.front().x(), low);
  edge(curve.back(), rightLow);
  edge(rightLow, leftLow);
  edge(leftLow, curve.front());
  return inside ? -1 : 1;
}

bool curvesCross(const Polyline2& a, const Polyline2& b, double width, double tolerance)
{
  // Two curves across the section apart in height (every vertex of one
  // above every vertex of the other) do not cross: what the test below
  // finds too (each vertex of the upper one is above the lower, each of
  // the lower below the upper), without a side test per vertex. A section
  // of many boundaries, folded, asks this of every pair after every fold.
  auto spans = [&](const Polyline2& c) { return !c.empty() && c.front().x() <= 0.0 && c.back().x() >= width; };
  if (spans(a) && spans(b))
  {
    auto range = [](const Polyline2& c)
    {
      double low = c.front().y(), high = low;
      for (const Point2& p : c)
        low = std::min(low, p.y()), high = std::max(high, p.y());
      return std::pair<double, double>(low, high);
    };
    const auto [aLow, aHigh] = range(a);
    const auto [bLow, bHigh] = range(b);
    if (aLow > bHigh || bLow > aHigh)
      return false;
  }
  auto straddles = [&](const Polyline2& points, const Polyline2& curve) {
    bool above = false, below = false;
    for (const Point2& p : points)
    {
      if (p.x() <= 0.0 || p.x() >= width)
        continue;
      const int side = sideOfCurve(curve, p, tolerance);
      above = above || side > 0;
      below = below || side < 0;
      if (above && below)
        return true;
    }
    return false;
  };
  return straddles(a, b) || straddles(b, a);
}

bool curveBelow(const Polyline2& a, const Polyline2& b, double width, double tolerance)
{
  for (const Point2& p : a)
    if (p.x() > 0.0 && p.x() < width)
      if (const int side = sideOfCurve(b, p, tolerance))
        return side < 0;
  for (const Point2& p : b)
    if (p.x() > 0.0 && p.x() < width)
      if (const int side = sideOfCurve(a, p, tolerance))
        return side > 0;
  return false;
}

int sideOfPolyline(const Polyline2& line, const Point2& p)
{
  double best = std::numeric_limits<double>::infinity();
  int side = 0;
  for (std::size_t i = 1; i < line.size(); ++i)
  {
    const Point2 a = line[i - 1], d = line[i] - a;
    const double l2 = d.squaredNorm();
    if (l2 == 0.0)
      continue;
    const double t = (p - a).dot(d) / l2;
    const double tc = std::clamp(t, 0.0, 1.0);
    const double dist = (p - (a + tc * d)).squaredNorm();
    if (dist >= best)
      continue;
    best = dist;
    if (t > 0.0 && t < 1.0)
    {
      const int o = orientation(line[i - 1], line[i], p);
      side = o;
      continue;
    }
    // Nearest to a vertex: an end (continue the end segment's side) or a
    // corner, whose outer side is where the nearest points are.
    const std::size_t v = t <= 0.0 ? i - 1 : i;
    if (v == 0 || v + 1 == line.size())
    {
      side = orientation(line[i - 1], line[i], p);
      continue;
    }
    const double turn = cross(line[v] - line[v - 1], line[v + 1] - line[v]);
    side = turn > 0 ? -1 : turn < 0 ? 1 : orientation(line[i - 1], line[i], p);
  }
  return side;
}

double arcLengthAt(const Polyline2& line, std::size_t segment, const Point2& onSegment)
{
  double s = 0.0;
  for (std::size_t i = 1; i <= segment && i < line.size(); ++i)
    s += (line[i] - line[i - 1]).norm();
  return s + (onSegment - line[segment]).norm();
}

Point2 walkAlong(const Polyline2& line, double start, double distance, Polyline2* path)
{
  const std::size_t n = line.size();
  std::vector<double> s(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    s[i] = s[i - 1] + (line[i] - line[i - 1]).norm();
  const double target = start + distance;
  auto pointAt = [&](double t) -> Point2 {
    if (t <= 0.0)
    {
      const Point2 d = (line[1] - line[0]).normalized();
      return line[0] + t * d;
    }
    if (t >= s[n - 1])
    {
      const Point2 d = (line[n - 1] - line[n - 2]).normalized();
      return line[n - 1] + (t - s[n - 1]) * d;
    }
    const auto it = std::upper_bound(s.begin(), s.end(), t);
    const std::size_t i = static_cast<std::size_t>(it - s.begin());
    const double f = (t - s[i - 1]) / (s[i] - s[i - 1]);
    return line[i - 1] + f * (line[i] - line[i - 1]);
  };
  if (path)
  {
    path->clear();
    if (distance > 0)
    {
      for (std::size_t i = 0; i < n; ++i)
        if (s[i] > start && s[i] < target)
          path->push_back(line[i]);
    }
    else
    {
      for (std::size_t i = n; i-- > 0;)
        if (s[i] < start && s[i] > target)
          path->push_back(line[i]);
    }
  }
  return pointAt(target);
}

std::optional<CurveCrossing> firstCrossing(const Polyline2& curve, const Polyline2& cut)
{
  for (std::size_t i = 1; i < curve.size(); ++i)
  {
    std::optional<CurveCrossing> best;
    double bestT = std::numeric_limits<double>::infinity();
    for (std::size_t j = 1; j < cut.size(); ++j)
    {
      if (!segmentsIntersect(curve[i - 1], curve[i], cut[j - 1], cut[j]))
        continue;
      const auto q = segmentIntersectionPoint(curve[i - 1], curve[i], cut[j - 1], cut[j]);
      if (!q)
        continue;
      const double t = (*q - curve[i - 1]).squaredNorm();
      if (t < bestT)
      {
        bestT = t;
        best = CurveCrossing{ i - 1, j - 1, *q };
      }
    }
    if (best)
      return best;
  }
  return std::nullopt;
}

double signedArea(const Polyline2& polygon)
{
  double a = 0.0;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
    a += cross(polygon[j], polygon[i]);
  return 0.5 * a;
}
}
