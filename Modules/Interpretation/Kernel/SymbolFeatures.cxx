#include "SymbolFeatures.h"

#include "PolylineFilters.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace geosketch
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/// Whether segments ab and cd meet (closed segments), and where.
bool segmentsMeet(const Point2& a, const Point2& b, const Point2& c, const Point2& d, Point2& at)
{
  const Point2 r = b - a, s = d - c;
  const double denom = r.x() * s.y() - r.y() * s.x();
  if (std::abs(denom) <= 1e-14 * r.norm() * s.norm())
    return false; // parallel (an overlap along the trace is no crossing)
  const Point2 q = c - a;
  const double t = (q.x() * s.y() - q.y() * s.x()) / denom, u = (q.x() * r.y() - q.y() * r.x()) / denom;
  if (t < 0 || t > 1 || u < 0 || u > 1)
    return false;
  at = a + t * r;
  return true;
}

/// The strokes' dominant direction folded into [0, 90) degrees (a cross's
/// two arms as one), weighted by length: the circular mean of 4 theta.
/// (The strokes are evenly resampled.)
double dominantCrossDirection(const std::vector<Polyline2>& strokes)
{
  double c = 0, s = 0;
  // (Over chords of six spacings, so that the pen's wobble does not turn
  // the short segments.)
  constexpr std::size_t Chord = 6;
  for (const Polyline2& p : strokes)
    for (std::size_t i = Chord; i < p.size(); i += Chord)
    {
      const Point2 d = p[i] - p[i - Chord];
      const double l = d.norm();
      if (l <= 0)
        continue;
      const double theta = std::atan2(d.y(), d.x());
      c += l * std::cos(4 * theta);
      s += l * std::sin(4 * theta);
    }
  return std::atan2(s, c) / 4;
}
}

double symbolInkDistance(const SymbolFeatures& a, const SymbolFeatures& b)
{
  if (a.ink.empty() || b.ink.empty())
    return std::numeric_limits<double>::infinity();
  auto oneWay = [](const std::vector<Point2>& from, const std::vector<Point2>& to, double sx, double sy)
  {
    double sum = 0;
    for (const Point2& p : from)
    {
      const Point2 q(sx * p.x(), sy * p.y());
      double best = std::numeric_limits<double>::infinity();
      for (const Point2& r : to)
        best = std::min(best, (r - q).squaredNorm());
      sum += std::sqrt(best);
    }
    return sum / static_cast<double>(from.size());
  };
  double best = std::numeric_limits<double>::infinity();
  for (const double sx : { 1.0, -1.0 })
    for (const double sy : { 1.0, -1.0 })
      best = std::min(best, 0.5 * (oneWay(a.ink, b.ink, sx, sy) + oneWay(b.ink, a.ink, sx, sy)));
  return best;
}

Point2 toSymbolFrame(const SymbolFeatures& f, const Point2& p)
{
  const Point2 d = p - f.centre;
  return Point2(d.dot(f.axis), d.dot(f.normal)) / f.scale;
}

SymbolFeatures symbolFeatures(const std::vector<Polyline2>& fixedPart, const Polyline2* base, const SymbolFeatureOptions& options)
{
  SymbolFeatures f;
  double total = 0;
  for (const Polyline2& s : fixedPart)
    total += polylineLength(s);
  if (!(total > 0) || !std::isfinite(total))
    throw std::invalid_argument("a symbol's fixed part has no length");
  f.length = total;
  const double spacing = total / 128.0;
  std::vector<Polyline2> strokes;
  std::vector<Point2> ink;
  for (const Polyline2& s : fixedPart)
  {
    if (s.size() < 2)
      continue;
    strokes.push_back(resampleEquidistant(s, spacing));
    ink.insert(ink.end(), strokes.back().begin(), strokes.back().end());
  }
  Point2 mean = Point2::Zero();
  for (const Point2& p : ink)
    mean += p;
  mean /= static_cast<double>(ink.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const Point2& p : ink)
    cov += (p - mean) * (p - mean).transpose();
  cov /= static_cast<double>(ink.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(cov);
  Point2 axis = eigen.eigenvectors().col(1); // (ascending eigenvalues: the largest last)
  const double major = eigen.eigenvalues()(1), minor = eigen.eigenvalues()(0);
  if (options.alignIsotropicToStrokes && major < 1.6 * minor)
  {
    const double theta = dominantCrossDirection(strokes) + Pi / 4;
    axis = Point2(std::cos(theta), std::sin(theta));
  }
  Point2 normal(-axis.y(), axis.x());
  // Each axis toward the half with more ink.
  int along[2] = { 0, 0 }, across[2] = { 0, 0 };
  for (const Point2& p : ink)
  {
    const Point2 d = p - mean;
    const double x = d.dot(axis), y = d.dot(normal);
    if (x != 0)
      ++along[x > 0];
    if (y != 0)
      ++across[y > 0];
  }
  if (along[0] > along[1])
    axis = -axis;
  if (across[0] > across[1])
    normal = -normal;
  f.centre = mean;
  f.axis = axis;
  f.normal = normal;
  // The aligned box, centred and scaled by its larger side.
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  for (const Point2& p : ink)
  {
    const Point2 d = p - mean;
    const double q[2] = { d.dot(axis), d.dot(normal) };
    for (int k = 0; k < 2; ++k)
      lo[k] = std::min(lo[k], q[k]), hi[k] = std::max(hi[k], q[k]);
  }
  const double width = hi[0] - lo[0], height = hi[1] - lo[1];
  const double side = std::max(width, height);
  f.ratio = width / std::max(height, 1e-3 * side);
  f.scale = side;
  f.centre = mean + axis * (lo[0] + hi[0]) / 2 + normal * (lo[1] + hi[1]) / 2;
  // The 64 vertical lines' crossings (and the horizontal ones').
  auto count = [](double x0, double x1, std::array<double, SymbolProfileBins>& profile)
  {
    const double a = std::min(x0, x1), b = std::max(x0, x1);
    // Lines x_b = (2b + 1) / 128 - 0.5 with a < x_b <= b, ends on a line
    // counted on their right.
    const int first = static_cast<int>(std::floor((a + 0.5) * 64.0 - 0.5)) + 1;
    for (int k = std::max(first, 0); k < SymbolProfileBins; ++k)
    {
      const double x = (2.0 * k + 1) / 128.0 - 0.5;
      if (x > b)
        break;
      if (x > a && (x0 < x) != (x1 < x))
        profile[static_cast<std::size_t>(k)] += 1;
    }
  };
  for (const Polyline2& s : strokes)
    for (std::size_t i = 1; i < s.size(); ++i)
    {
      const Point2 p0 = toSymbolFrame(f, s[i - 1]), p1 = toSymbolFrame(f, s[i]);
      count(p0.x(), p1.x(), f.profile);
      if (options.acrossProfile)
        count(p0.y(), p1.y(), f.acrossProfile);
    }
  f.ink.reserve(ink.size());
  for (const Point2& p : ink)
    f.ink.push_back(toSymbolFrame(f, p));
  // The crossings with the base stroke.
  if (base && base->size() >= 2)
  {
    f.hasBase = true;
    Point2 sum = Point2::Zero();
    // (On the resampled strokes, and the base at 256 points at most: a
    // bounded count of segment pairs, however many points the pen gave.)
    const double baseLength = polylineLength(*base);
    const Polyline2 trace = baseLength > 0 && std::isfinite(baseLength) ? resampleEquidistant(*base, baseLength / 256.0) : *base;
    // (A crossing at a shared end of two segments is one crossing.)
    std::vector<Point2> found;
    for (const Polyline2& s : strokes)
      for (std::size_t i = 1; i < s.size(); ++i)
        for (std::size_t j = 1; j < trace.size(); ++j)
        {
          Point2 at;
          if (!segmentsMeet(s[i - 1], s[i], trace[j - 1], trace[j], at))
            continue;
          const Point2 q = toSymbolFrame(f, at);
          bool seen = false;
          for (const Point2& r : found)
            seen = seen || (r - q).norm() < 1e-9;
          if (seen)
            continue;
          found.push_back(q);
          sum += q;
          ++f.crossingCount;
        }
    if (f.crossingCount > 0)
      f.crossings = sum / f.crossingCount;
  }
  return f;
}
}
