#include "SurfaceCrossings.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace geosketch
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Kernel::Point_3 point(const Point3& p)
{
  return Kernel::Point_3(p.x(), p.y(), p.z());
}

/// Whether the corners of t that are not corners of s all lie strictly on
/// one side of s's plane (then the two meet at most in shared corners), in
/// double precision with a margin.
bool apart(const TriangleMesh& mesh, const std::array<std::int64_t, 3>& s, const std::array<std::int64_t, 3>& t)
{
  const Point3& a = mesh.points[static_cast<std::size_t>(s[0])];
  const Eigen::Vector3d n =
    (mesh.points[static_cast<std::size_t>(s[1])] - a).cross(mesh.points[static_cast<std::size_t>(s[2])] - a);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, scale = 0;
  for (const auto v : t)
  {
    if (v == s[0] || v == s[1] || v == s[2])
      continue;
    const Eigen::Vector3d d = mesh.points[static_cast<std::size_t>(v)] - a;
    const double side = n.dot(d);
    lo = std::min(lo, side), hi = std::max(hi, side);
    scale = std::max(scale, d.norm());
  }
  const double margin = 1e-9 * n.norm() * scale;
  return lo > margin || hi < -margin;
}

/// Whether triangles s and t (vertex indices) cross, as crossingTriangles says.
bool cross(const TriangleMesh& mesh, const std::array<std::int64_t, 3>& s, const std::array<std::int64_t, 3>& t)
{
  int shared = 0, si = -1, ti = -1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (s[static_cast<std::size_t>(i)] == t[static_cast<std::size_t>(j)])
        ++shared, si = i, ti = j;
  if (shared == 3)
    return false;
  if (shared == 2)
  {
    // Folded flat onto each other: the opposite corners in one plane with
    // the edge, on the same side of it.
    int so = 0, to = 0;
    for (int i = 0; i < 3; ++i)
    {
      if (s[static_cast<std::size_t>(i)] != t[0] && s[static_cast<std::size_t>(i)] != t[1] && s[static_cast<std::size_t>(i)] != t[2])
        so = i;
      if (t[static_cast<std::size_t>(i)] != s[0] && t[static_cast<std::size_t>(i)] != s[1] && t[static_cast<std::size_t>(i)] != s[2])
        to = i;
    }
    const auto p = [&](std::int64_t v) { return point(mesh.points[static_cast<std::size_t>(v)]); };
    const Kernel::Point_3 a = p(s[static_cast<std::size_t>((so + 1) % 3)]), b = p(s[static_cast<std::size_t>((so + 2) % 3)]),
                          c = p(s[static_cast<std::size_t>(so)]), d = p(t[static_cast<std::size_t>(to)]);
    return !CGAL::collinear(a, b, c) && CGAL::coplanar(a, b, c, d) && CGAL::coplanar_orientation(a, b, c, d) == CGAL::POSITIVE;
  }
  if (apart(mesh, s, t) || apart(mesh, t, s))
    return false;
  auto corner = [&](const std::array<std::int64_t, 3>& u, int i)
  { return point(mesh.points[static_cast<std::size_t>(u[static_cast<std::size_t>(i)])]); };
  const Kernel::Triangle_3 a(corner(s, 0), corner(s, 1), corner(s, 2)), b(corner(t, 0), corner(t, 1), corner(t, 2));
  // (Degenerate triangles, collinear corners, are not compared: CGAL's
  // predicates want proper ones.)
  if (CGAL::collinear(a[0], a[1], a[2]) || CGAL::collinear(b[0], b[1], b[2]))
    return false;
  if (shared == 0)
    return CGAL::do_intersect(a, b);
  // One shared corner: the edge opposite it in either meets the other.
  const Kernel::Segment_3 sa(corner(s, (si + 1) % 3), corner(s, (si + 2) % 3)), tb(corner(t, (ti + 1) % 3), corner(t, (ti + 2) % 3));
  return CGAL::do_intersect(sa, b) || CGAL::do_intersect(tb, a);
}
}

CrossingIndex::CrossingIndex(const TriangleMesh& mesh, const std::vector<std::size_t>& suspects, const std::vector<Point3>& sweep,
  std::size_t sweepFrom, double cell, const ParallelFor& parallel)
{
  if (suspects.empty() || !(cell > 0))
    return;
  // A triangle's box over all the places its corners may take.
  auto extent = [&](std::size_t t, Point3& lo, Point3& hi)
  {
    lo = Point3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const auto v : mesh.triangles[t])
    {
      const auto u = static_cast<std::size_t>(v);
      lo = lo.cwiseMin(mesh.points[u]), hi = hi.cwiseMax(mesh.points[u]);
      if (u >= sweepFrom && u - sweepFrom < sweep.size())
        lo = lo.cwiseMin(sweep[u - sweepFrom]), hi = hi.cwiseMax(sweep[u - sweepFrom]);
    }
  };
  // The grid over the suspects (with a cell of margin), at most 2^24 cells.
  Low = Point3::Constant(std::numeric_limits<double>::infinity());
  Point3 high = -Low;
  for (const std::size_t t : suspects)
  {
    Point3 a, b;
    extent(t, a, b);
    Low = Low.cwiseMin(a), high = high.cwiseMax(b);
  }
  Low.array() -= cell, high.array() += cell;
  Size = cell;
  while (((high - Low) / Size).array().ceil().prod() > double(1 << 24))
    Size *= 2;
  for (int k = 0; k < 3; ++k)
    Cells[static_cast<std::size_t>(k)] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((high(k) - Low(k)) / Size)));
  // The cells the suspects may touch.
  std::vector<char> touched(static_cast<std::size_t>(Cells[0] * Cells[1] * Cells[2]), 0);
  for (const std::size_t t : suspects)
  {
    Point3 a, b;
    extent(t, a, b);
    std::array<std::int64_t, 6> r;
    range(a, b, r);
    for (std::int64_t k = r[2]; k <= r[5]; ++k)
      for (std::int64_t j = r[1]; j <= r[4]; ++j)
        for (std::int64_t i = r[0]; i <= r[3]; ++i)
          touched[cellIndex(i, j, k)] = 1;
  }
  // The touched cells triangle t may be in: visit(cell) for each, until it
  // returns false.
  auto touchedCells = [&](std::size_t t, const auto& visit)
  {
    Point3 a, b;
    extent(t, a, b);
    std::array<std::int64_t, 6> r;
    if (!range(a, b, r))
      return;
    for (std::int64_t k = r[2]; k <= r[5]; ++k)
      for (std::int64_t j = r[1]; j <= r[4]; ++j)
        for (std::int64_t i = r[0]; i <= r[3]; ++i)
          if (touched[cellIndex(i, j, k)] && !visit(cellIndex(i, j, k)))
            return;
  };
  // Every triangle that may be in a touched cell (found in parallel), listed
  // by cell.
  std::vector<char> near(mesh.triangles.size(), 0);
  parallel(mesh.triangles.size(),
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t t = from; t < to; ++t)
        touchedCells(t,
          [&](std::size_t)
          {
            near[t] = 1;
            return false;
          });
    });
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (near[t])
      touchedCells(t,
        [&](std::size_t c)
        {
          ByCell.emplace_back(c, t);
          return true;
        });
  std::sort(ByCell.begin(), ByCell.end());
}

bool CrossingIndex::range(const Point3& a, const Point3& b, std::array<std::int64_t, 6>& r) const
{
  bool overlaps = true;
  for (int k = 0; k < 3; ++k)
  {
    const std::int64_t last = Cells[static_cast<std::size_t>(k)] - 1;
    const double lo = std::floor((a(k) - Low(k)) / Size), hi = std::floor((b(k) - Low(k)) / Size);
    overlaps = overlaps && hi >= 0 && lo <= double(last);
    r[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(std::clamp(lo, 0.0, double(last)));
    r[static_cast<std::size_t>(k + 3)] = static_cast<std::int64_t>(std::clamp(hi, 0.0, double(last)));
  }
  return overlaps;
}

std::size_t CrossingIndex::cellIndex(std::int64_t i, std::int64_t j, std::int64_t k) const
{
  return static_cast<std::size_t>(i + Cells[0] * (j + Cells[1] * k));
}

std::vector<char> CrossingIndex::crossing(
  const TriangleMesh& mesh, const std::vector<std::size_t>& suspects, const ParallelFor& parallel) const
{
  const std::vector<std::int64_t> partner = partners(mesh, suspects, parallel);
  std::vector<char> out(suspects.size(), 0);
  for (std::size_t q = 0; q < suspects.size(); ++q)
    out[q] = partner[q] >= 0;
  return out;
}

std::vector<std::int64_t> CrossingIndex::partners(
  const TriangleMesh& mesh, const std::vector<std::size_t>& suspects, const ParallelFor& parallel) const
{
  std::vector<std::int64_t> out(suspects.size(), -1);
  if (ByCell.empty())
    return out;
  auto bounds = [&](std::size_t t, Point3& lo, Point3& hi)
  {
    const auto& tri = mesh.triangles[t];
    lo = hi = mesh.points[static_cast<std::size_t>(tri[0])];
    for (int k = 1; k < 3; ++k)
    {
      lo = lo.cwiseMin(mesh.points[static_cast<std::size_t>(tri[static_cast<std::size_t>(k)])]);
      hi = hi.cwiseMax(mesh.points[static_cast<std::size_t>(tri[static_cast<std::size_t>(k)])]);
    }
  };
  parallel(suspects.size(),
    [&](std::size_t from, std::size_t to)
    {
      // The triangles whose boxes meet a suspect's, each once (a triangle
      // is listed in every cell it may touch).
      std::vector<std::size_t> candidates;
      for (std::size_t q = from; q < to; ++q)
      {
        const std::size_t s = suspects[q];
        Point3 a, b;
        bounds(s, a, b);
        std::array<std::int64_t, 6> r;
        if (!range(a, b, r))
          continue;
        candidates.clear();
        for (std::int64_t k = r[2]; k <= r[5]; ++k)
          for (std::int64_t j = r[1]; j <= r[4]; ++j)
          {
            // (The row's cells are consecutive in the sorted list.)
            const std::size_t first = cellIndex(r[0], j, k), last = cellIndex(r[3], j, k);
            for (auto it = std::lower_bound(ByCell.begin(), ByCell.end(), std::make_pair(first, std::size_t(0)));
                 it != ByCell.end() && it->first <= last; ++it)
            {
              const std::size_t t = it->second;
              if (t == s)
                continue;
              Point3 lo, hi;
              bounds(t, lo, hi);
              if ((hi.array() < a.array()).any() || (lo.array() > b.array()).any())
                continue;
              candidates.push_back(t);
            }
          }
        std::sort(candidates.begin(), candidates.end());
        candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
        for (const std::size_t t : candidates)
          if (cross(mesh, mesh.triangles[s], mesh.triangles[t]))
          {
            out[q] = static_cast<std::int64_t>(t);
            break;
          }
      }
    });
  return out;
}

std::vector<char> crossingTriangles(
  const TriangleMesh& mesh, const std::vector<std::size_t>& suspects, double cell, const ParallelFor& parallel)
{
  return CrossingIndex(mesh, suspects, {}, 0, cell, parallel).crossing(mesh, suspects, parallel);
}
}
