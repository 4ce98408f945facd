#include "PolylineFilters.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
  // Cap the count (before any cast: length / spacing may be infinite) so that
  // absurd spacings cannot exhaust memory.
  const double intervals = std::ceil(length / spacing - 1e-9);
  const std::size_t count = intervals >= MaximumResampledPoints
    ? MaximumResampledPoints
    : std::max<std::size_t>(1, static_cast<std::size_t>(intervals));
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

namespace
{
/// Solves the symmetric tridiagonal Toeplitz system with `diagonal` and
/// `offDiagonal` (Thomas algorithm); rhs is overwritten with the solution.
void solveTridiagonal(double diagonal, double offDiagonal, std::vector<Point2>& rhs)
{
  const std::size_t n = rhs.size();
  std::vector<double> c(n);
  double denominator = diagonal;
  c[0] = offDiagonal / denominator;
  rhs[0] /= denominator;
  for (std::size_t i = 1; i < n; ++i)
  {
    denominator = diagonal - offDiagonal * c[i - 1];
    c[i] = offDiagonal / denominator;
    rhs[i] = (rhs[i] - offDiagonal * rhs[i - 1]) / denominator;
  }
  for (std::size_t i = n - 1; i-- > 0;)
    rhs[i] -= c[i] * rhs[i + 1];
}

/// The same with the two corner entries (periodic), by Sherman-Morrison.
void solveCyclicTridiagonal(double diagonal, double offDiagonal, std::vector<Point2>& rhs)
{
  const std::size_t n = rhs.size();
  // A = T + u v^T with T tridiagonal whose first and last diagonal entries are
  // changed, u = (gamma, 0, ..., 0, offDiagonal), v = (1, 0, ..., 0, offDiagonal / gamma).
  const double gamma = -diagonal;
  std::vector<double> lower(n, offDiagonal), diag(n, diagonal), upper(n, offDiagonal);
  diag[0] -= gamma;
  diag[n - 1] -= offDiagonal * offDiagonal / gamma;
  auto solve = [&](auto& x)
  {
    std::vector<double> c(n);
    double d = diag[0];
    c[0] = upper[0] / d;
    x[0] = x[0] / d;
    for (std::size_t i = 1; i < n; ++i)
    {
      d = diag[i] - lower[i] * c[i - 1];
      c[i] = upper[i] / d;
      x[i] = (x[i] - lower[i] * x[i - 1]) / d;
    }
    for (std::size_t i = n - 1; i-- > 0;)
      x[i] = x[i] - c[i] * x[i + 1];
  };
  solve(rhs);
  std::vector<double> z(n, 0.0);
  z[0] = gamma;
  z[n - 1] = offDiagonal;
  solve(z);
  const double factorDenominator = 1.0 + z[0] + offDiagonal * z[n - 1] / gamma;
  const Point2 factor = (rhs[0] + offDiagonal * rhs[n - 1] / gamma) / factorDenominator;
  for (std::size_t i = 0; i < n; ++i)
    rhs[i] -= factor * z[i];
}
}

Polyline2 reverseChaikin(const Polyline2& input, bool closed)
{
  if (input.size() < 8)
    return input;
  Polyline2 f = input;
  // Chaikin doubles a count; an odd count loses the point next to the end
  // (for a closed curve, its last point) so that the data match a subdivision.
  if (f.size() % 2)
    f.erase(closed ? f.end() - 1 : f.end() - 2);
  const std::size_t n = f.size();
  // Least squares: the coarse points c whose Chaikin subdivision P c is
  // closest to f, from the normal equations (P^T P) c = P^T f. Every coarse
  // point enters four fine points (weights 1/4, 3/4, 3/4, 1/4), so P^T P is
  // tridiagonal: 20/16 on the diagonal, 6/16 beside it.
  constexpr double Diagonal = 1.25, Beside = 0.375;
  if (closed)
  {
    const std::size_t m = n / 2;
    std::vector<Point2> c(m);
    for (std::size_t j = 0; j < m; ++j)
    {
      const std::size_t e = 2 * j, b = (2 * j + n - 2) % n;
      c[j] = 0.75 * f[e] + 0.25 * f[e + 1] + 0.25 * f[b] + 0.75 * f[b + 1];
    }
    solveCyclicTridiagonal(Diagonal, Beside, c);
    return Polyline2(c.begin(), c.end());
  }
  // Open: fine f[0] = c[0], f[2i+1] = 3/4 c[i] + 1/4 c[i+1],
  // f[2i+2] = 1/4 c[i] + 3/4 c[i+1], f[2m+1] = c[m]; the ends are kept.
  const std::size_t m = n / 2 - 1;
  std::vector<Point2> c(m - 1);
  for (std::size_t j = 1; j < m; ++j)
    c[j - 1] = 0.25 * f[2 * j - 1] + 0.75 * f[2 * j] + 0.75 * f[2 * j + 1] + 0.25 * f[2 * j + 2];
  c.front() -= Beside * f.front();
  c.back() -= Beside * f.back();
  solveTridiagonal(Diagonal, Beside, c);
  Polyline2 out;
  out.reserve(m + 1);
  out.push_back(f.front());
  out.insert(out.end(), c.begin(), c.end());
  out.push_back(f.back());
  return out;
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
  // One pixel; never finer than 1/100000 of the map's diagonal (a 1000-pixel
  // canvas zoomed in a hundred times), which bounds the work per stroke.
  const double finest = bounds.diagonal() * 1e-5;
  const double pixel = (zoom && *zoom > 0) ? *zoom : std::max(bounds.width(), bounds.height()) / 1000.0;
  return std::max(pixel, finest);
}

double segmentDistance(const Point2& a, const Point2& b, const Point2& p)
{
  const Point2 d = b - a, q = p - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp(q.dot(d) / l2, 0.0, 1.0) : 0.0;
  return (q - t * d).norm();
}

std::size_t nearestSegment(const Polyline2& points, const Point2& p, double* distance)
{
  std::size_t found = points.size();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    if (points[i] == points[i - 1])
      continue;
    const double d = segmentDistance(points[i - 1], points[i], p);
    if (d < best)
      best = d, found = i - 1;
  }
  if (distance)
    *distance = best;
  return found;
}

Polyline2 simplifyPolyline(const Polyline2& points, double tolerance)
{
  if (points.size() <= 2 || !(tolerance > 0))
    return points;
  std::vector<char> keep(points.size(), 0);
  keep.front() = keep.back() = 1;
  // (An explicit stack of spans: a long stroke would recurse deeply.)
  std::vector<std::pair<std::size_t, std::size_t>> spans{ { 0, points.size() - 1 } };
  while (!spans.empty())
  {
    const auto [a, b] = spans.back();
    spans.pop_back();
    double farthest = -1;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i)
    {
      const double dist = segmentDistance(points[a], points[b], points[i]);
      if (dist > farthest)
        farthest = dist, at = i;
    }
    if (farthest > tolerance)
    {
      keep[at] = 1;
      spans.emplace_back(a, at);
      spans.emplace_back(at, b);
    }
  }
  Polyline2 out;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (keep[i])
      out.push_back(points[i]);
  return out;
}
}
