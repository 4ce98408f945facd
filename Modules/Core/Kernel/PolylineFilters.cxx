#include "PolylineFilters.h"

#include <algorithm>
#include <cmath>

namespace geosketch
{
double polylineLength(const Polyline2& points, bool closed)
{
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i)
    length += (points[i] - points[i - 1]).norm();
  if (closed && points.size() > 2)
    length += (points.front() - points.back()).norm();
  return length;
}

Polyline2 resampleEquidistant(const Polyline2& input, double spacing)
{
  Polyline2 points;
  points.reserve(input.size());
  for (const auto& p : input)
    if (points.empty() || p != points.back())
      points.push_back(p);
  if (points.size() < 2 || !(spacing > 0))
    return points;
  const double length = polylineLength(points);
  const std::size_t intervals =
    std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(length / spacing - 1e-9)));
  // Cap the count so that absurd zooms cannot exhaust memory.
  const std::size_t count = std::min<std::size_t>(intervals, 1000000);
  const double step = length / static_cast<double>(count);
  Polyline2 out;
  out.reserve(count + 1);
  out.push_back(points.front());
  std::size_t segment = 0;
  double segmentStart = 0.0;
  double segmentLength = (points[1] - points[0]).norm();
  for (std::size_t k = 1; k < count; ++k)
  {
    const double s = step * static_cast<double>(k);
    while (segment + 2 < points.size() && segmentStart + segmentLength < s)
    {
      segmentStart += segmentLength;
      ++segment;
      segmentLength = (points[segment + 1] - points[segment]).norm();
    }
    const double t = segmentLength > 0 ? std::clamp((s - segmentStart) / segmentLength, 0.0, 1.0) : 0.0;
    out.push_back(points[segment] + t * (points[segment + 1] - points[segment]));
  }
  out.push_back(points.back());
  return out;
}

Polyline2 reverseChaikin(const Polyline2& f, bool closed)
{
  const std::size_t n = f.size();
  if (n < 8)
    return f;
  Polyline2 c;
  if (closed)
  {
    const std::size_t m = n / 2;
    c.reserve(m);
    for (std::size_t i = 0; i < m; ++i)
    {
      const std::size_t base = (2 * i + n - 2) % n;
      const Point2& a = f[base];
      const Point2& b = f[(base + 1) % n];
      const Point2& d = f[(base + 2) % n];
      const Point2& e = f[(base + 3) % n];
      c.push_back(-0.25 * a + 0.75 * b + 0.75 * d - 0.25 * e);
    }
    return c;
  }
  c.reserve(n / 2 + 2);
  c.push_back(f.front());
  // Interior coarse point j from fine points 2j-1 .. 2j+2; the ends are kept.
  for (std::size_t j = 1; 2 * j + 2 <= n - 1; ++j)
    c.push_back(-0.25 * f[2 * j - 1] + 0.75 * f[2 * j] + 0.75 * f[2 * j + 1] - 0.25 * f[2 * j + 2]);
  if (c.back() != f.back())
    c.push_back(f.back());
  return c;
}

Polyline2 chaikin(const Polyline2& c, bool closed)
{
  const std::size_t n = c.size();
  if (n < 2)
    return c;
  Polyline2 f;
  const std::size_t segments = closed ? n : n - 1;
  f.reserve(2 * segments + 2);
  if (!closed)
    f.push_back(c.front());
  for (std::size_t i = 0; i < segments; ++i)
  {
    const Point2& a = c[i];
    const Point2& b = c[(i + 1) % n];
    f.push_back(0.75 * a + 0.25 * b);
    f.push_back(0.25 * a + 0.75 * b);
  }
  if (!closed)
    f.push_back(c.back());
  return f;
}

Polyline2 processStroke(const Polyline2& points, double spacing, int levels)
{
  Polyline2 out = resampleEquidistant(points, spacing);
  for (int level = 0; level < levels; ++level)
    out = reverseChaikin(out, false);
  return out;
}

double strokeSpacing(const Box2& bounds, const double* zoom)
{
  if (zoom && *zoom > 0)
    return *zoom;
  return std::max(bounds.width(), bounds.height()) / 1000.0;
}
}
