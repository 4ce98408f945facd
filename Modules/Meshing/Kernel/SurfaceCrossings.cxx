#include "SurfaceCrossings.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>

namespace geosketch
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Kernel::Point_3 point(const Point3& p)
{
  return Kernel::Point_3(p.x(), p.y(), p.z());
}

/// Whether triangles s and t (vertex indices) cross, as crossingTriangles says.
bool cross(const TriangleMesh& mesh, const std::array<std::int64_t, 3>& s, const std::array<std::int64_t, 3>& t)
{
  int shared = 0, si = -1, ti = -1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (s[static_cast<std::size_t>(i)] == t[static_cast<std::size_t>(j)])
        ++shared, si = i, ti = j;
  auto corner = [&](const std::array<std::int64_t, 3>& u, int i) { return point(mesh.points[static_cast<std::size_t>(u[static_cast<std::size_t>(i)])]); };
  if (shared >= 2)
    return false;
  const Kernel::Triangle_3 a(corner(s, 0), corner(s, 1), corner(s, 2)), b(corner(t, 0), corner(t, 1), corner(t, 2));
  if (a.is_degenerate() || b.is_degenerate())
    return false;
  if (shared == 0)
    return CGAL::do_intersect(a, b);
  // One shared corner: the edge opposite it in either meets the other.
  const Kernel::Segment_3 sa(corner(s, (si + 1) % 3), corner(s, (si + 2) % 3)), tb(corner(t, (ti + 1) % 3), corner(t, (ti + 2) % 3));
  return CGAL::do_intersect(sa, b) || CGAL::do_intersect(tb, a);
}
}

std::vector<char> crossingTriangles(
  const TriangleMesh& mesh, const std::vector<std::size_t>& suspects, double cell, const ParallelFor& parallel)
{
  std::vector<char> out(suspects.size(), 0);
  if (suspects.empty() || !(cell > 0))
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
  // The grid over the suspects (with a cell of margin), at most 2^24 cells.
  Point3 lo = Point3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const std::size_t t : suspects)
  {
    Point3 a, b;
    bounds(t, a, b);
    lo = lo.cwiseMin(a), hi = hi.cwiseMax(b);
  }
  lo.array() -= cell, hi.array() += cell;
  double size = cell;
  while (((hi - lo) / size).array().ceil().prod() > double(1 << 24))
    size *= 2;
  const std::array<std::int64_t, 3> n = { static_cast<std::int64_t>(std::ceil((hi.x() - lo.x()) / size)),
    static_cast<std::int64_t>(std::ceil((hi.y() - lo.y()) / size)), static_cast<std::int64_t>(std::ceil((hi.z() - lo.z()) / size)) };
  auto range = [&](const Point3& a, const Point3& b, std::array<std::int64_t, 6>& r)
  {
    for (int k = 0; k < 3; ++k)
    {
      r[static_cast<std::size_t>(k)] = std::clamp(static_cast<std::int64_t>(std::floor((a(k) - lo(k)) / size)), std::int64_t(0), n[static_cast<std::size_t>(k)] - 1);
      r[static_cast<std::size_t>(k + 3)] = std::clamp(static_cast<std::int64_t>(std::floor((b(k) - lo(k)) / size)), std::int64_t(0), n[static_cast<std::size_t>(k)] - 1);
    }
    return a.x() <= hi.x() && a.y() <= hi.y() && a.z() <= hi.z() && b.x() >= lo.x() && b.y() >= lo.y() && b.z() >= lo.z();
  };
  auto cellIndex = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return static_cast<std::size_t>(i + n[0] * (j + n[1] * k)); };
  // The cells the suspects touch.
  std::vector<char> touched(static_cast<std::size_t>(n[0] * n[1] * n[2]), 0);
  for (const std::size_t t : suspects)
  {
    Point3 a, b;
    bounds(t, a, b);
    std::array<std::int64_t, 6> r;
    range(a, b, r);
    for (std::int64_t k = r[2]; k <= r[5]; ++k)
      for (std::int64_t j = r[1]; j <= r[4]; ++j)
        for (std::int64_t i = r[0]; i <= r[3]; ++i)
          touched[cellIndex(i, j, k)] = 1;
  }
  // Every triangle in a touched cell, listed by cell.
  std::vector<char> near(mesh.triangles.size(), 0);
  parallel(mesh.triangles.size(),
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t t = from; t < to; ++t)
      {
        Point3 a, b;
        bounds(t, a, b);
        std::array<std::int64_t, 6> r;
        if (!range(a, b, r))
          continue;
        for (std::int64_t k = r[2]; k <= r[5] && !near[t]; ++k)
          for (std::int64_t j = r[1]; j <= r[4] && !near[t]; ++j)
            for (std::int64_t i = r[0]; i <= r[3]; ++i)
              if (touched[cellIndex(i, j, k)])
              {
                near[t] = 1;
                break;
              }
      }
    });
  std::vector<std::pair<std::size_t, std::size_t>> byCell; // cell, triangle
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (near[t])
    {
      Point3 a, b;
      bounds(t, a, b);
      std::array<std::int64_t, 6> r;
      range(a, b, r);
      for (std::int64_t k = r[2]; k <= r[5]; ++k)
        for (std::int64_t j = r[1]; j <= r[4]; ++j)
          for (std::int64_t i = r[0]; i <= r[3]; ++i)
            if (touched[cellIndex(i, j, k)])
              byCell.emplace_back(cellIndex(i, j, k), t);
    }
  std::sort(byCell.begin(), byCell.end());
  parallel(suspects.size(),
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t q = from; q < to; ++q)
      {
        const std::size_t s = suspects[q];
        Point3 a, b;
        bounds(s, a, b);
        std::array<std::int64_t, 6> r;
        range(a, b, r);
        for (std::int64_t k = r[2]; k <= r[5] && !out[q]; ++k)
          for (std::int64_t j = r[1]; j <= r[4] && !out[q]; ++j)
            for (std::int64_t i = r[0]; i <= r[3] && !out[q]; ++i)
            {
              auto it = std::lower_bound(byCell.begin(), byCell.end(), std::make_pair(cellIndex(i, j, k), std::size_t(0)));
              for (; it != byCell.end() && it->first == cellIndex(i, j, k); ++it)
              {
                const std::size_t t = it->second;
                if (t == s)
                  continue;
                Point3 c, d;
                bounds(t, c, d);
                if ((d.array() < a.array()).any() || (c.array() > b.array()).any())
                  continue;
                if (cross(mesh, mesh.triangles[s], mesh.triangles[t]))
                {
                  out[q] = 1;
                  break;
                }
              }
            }
      }
    });
  return out;
}
}
