#include "SurfaceCrossings.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace geosketch
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Kernel::Point_3 point(const Point3& p)
{
  return Kernel::Point_3(p.x(), p.y(), p.z());
}

/// A triangle's normal n, the cross product of its edges from its first
/// corner (not normalised), and |n|.
struct Plane
{
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  double length = 0;
};

Plane planeOf(const TriangleMesh& mesh, const std::array<std::int64_t, 3>& s)
{
  const Point3& a = mesh.points[static_cast<std::size_t>(s[0])];
  Plane p;
  p.n = (mesh.points[static_cast<std::size_t>(s[1])] - a).cross(mesh.points[static_cast<std::size_t>(s[2])] - a);
  p.length = p.n.norm();
  return p;
}

/// Whether the corners of t that are not corners of s all lie strictly on
/// one side of s's plane (then the two meet at most in shared corners), in
/// double precision with a margin far above its rounding.
bool apart(const TriangleMesh& mesh, const std::array<std::int64_t, 3>& s, const Plane& plane,
  const std::array<std::int64_t, 3>& t)
{
  const Point3& a = mesh.points[static_cast<std::size_t>(s[0])];
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, scale = 0;
  for (const auto v : t)
  {
    if (v == s[0] || v == s[1] || v == s[2])
      continue;
    const Eigen::Vector3d d = mesh.points[static_cast<std::size_t>(v)] - a;
    const double side = plane.n.dot(d);
    lo = std::min(lo, side), hi = std::max(hi, side);
    scale = std::max(scale, d.squaredNorm());
  }
  const double margin = 1e-9 * plane.length * std::sqrt(scale);
  return lo > margin || hi < -margin;
}

/// Whether triangles s and t (vertex indices) cross, as crossingTriangles says.
bool cross(const TriangleMesh& mesh, const std::array<std::int64_t, 3>& s, const Plane& ps, const std::array<std::int64_t, 3>& t,
  const Plane& pt)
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
    // (Most neighbours are plainly not in one plane: decided in double
    // precision with a margin far above its rounding.)
    {
      const Point3& a = mesh.points[static_cast<std::size_t>(s[static_cast<std::size_t>((so + 1) % 3)])];
      const Eigen::Vector3d u = mesh.points[static_cast<std::size_t>(s[static_cast<std::size_t>((so + 2) % 3)])] - a,
                            v = mesh.points[static_cast<std::size_t>(s[static_cast<std::size_t>(so)])] - a,
                            w = mesh.points[static_cast<std::size_t>(t[static_cast<std::size_t>(to)])] - a;
      const double volume = u.cross(v).dot(w);
      if (std::abs(volume) > 1e-9 * u.norm() * v.norm() * w.norm())
        return false;
    }
    const auto p = [&](std::int64_t v) { return point(mesh.points[static_cast<std::size_t>(v)]); };
    const Kernel::Point_3 a = p(s[static_cast<std::size_t>((so + 1) % 3)]), b = p(s[static_cast<std::size_t>((so + 2) % 3)]),
                          c = p(s[static_cast<std::size_t>(so)]), d = p(t[static_cast<std::size_t>(to)]);
    return !CGAL::collinear(a, b, c) && CGAL::coplanar(a, b, c, d) && CGAL::coplanar_orientation(a, b, c, d) == CGAL::POSITIVE;
  }
  if (apart(mesh, s, ps, t) || apart(mesh, t, pt, s))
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
  if (mesh.triangles.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("surface crossings: more than 2^32 triangles");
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
  InverseSize = 1.0 / Size;
  for (int k = 0; k < 3; ++k)
    Cells[static_cast<std::size_t>(k)] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((high(k) - Low(k)) / Size)));
  const std::size_t cellCount = static_cast<std::size_t>(Cells[0] * Cells[1] * Cells[2]);
  // The cells the suspects may touch.
  // (A bit per cell, and per word of bits the count of those before it:
  // the touched cells are numbered by rank, so only they take room.)
  Touched.assign((cellCount + 63) / 64, 0);
  for (const std::size_t t : suspects)
  {
    Point3 a, b;
    extent(t, a, b);
    std::array<std::int64_t, 6> r;
    range(a, b, r);
    for (std::int64_t k = r[2]; k <= r[5]; ++k)
      for (std::int64_t j = r[1]; j <= r[4]; ++j)
        for (std::int64_t i = r[0]; i <= r[3]; ++i)
          Touched[cellIndex(i, j, k) >> 6] |= std::uint64_t(1) << (cellIndex(i, j, k) & 63);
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
          if (isTouched(cellIndex(i, j, k)) && !visit(cellIndex(i, j, k)))
            return;
  };
  // Every triangle that may be in a touched cell (found in parallel), then
  // listed cell by cell (a counting sort).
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
      Near.push_back(static_cast<std::uint32_t>(t));
  std::vector<std::array<std::int64_t, 6>> ranges(Near.size());
  parallel(Near.size(),
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t n = from; n < to; ++n)
      {
        Point3 a, b;
        extent(Near[n], a, b);
        range(a, b, ranges[n]);
      }
    });
  auto forCells = [&](std::size_t n, const auto& visit)
  {
    const auto& r = ranges[n];
    for (std::int64_t k = r[2]; k <= r[5]; ++k)
      for (std::int64_t j = r[1]; j <= r[4]; ++j)
        for (std::int64_t i = r[0]; i <= r[3]; ++i)
          if (isTouched(cellIndex(i, j, k)))
            visit(slotOf(cellIndex(i, j, k)));
  };
  Rank.resize(Touched.size());
  std::uint32_t slots = 0;
  for (std::size_t w = 0; w < Touched.size(); ++w)
  {
    Rank[w] = slots;
    slots += static_cast<std::uint32_t>(__builtin_popcountll(Touched[w]));
  }
  Start.assign(std::size_t(slots) + 1, 0);
  for (std::size_t n = 0; n < Near.size(); ++n)
    forCells(n, [&](std::size_t c) { ++Start[c + 1]; });
  for (std::size_t c = 0; c < slots; ++c)
    Start[c + 1] += Start[c];
  Entry.resize(Start[slots]);
  std::vector<std::uint32_t> fill(Start.begin(), Start.end() - 1);
  for (std::size_t n = 0; n < Near.size(); ++n)
    forCells(n, [&](std::size_t c) { Entry[fill[c]++] = static_cast<std::uint32_t>(n); });
}

bool CrossingIndex::range(const Point3& a, const Point3& b, std::array<std::int64_t, 6>& r) const
{
  bool overlaps = true;
  for (int k = 0; k < 3; ++k)
  {
    const double last = static_cast<double>(Cells[static_cast<std::size_t>(k)] - 1);
    overlaps = overlaps && std::floor((b(k) - Low(k)) * InverseSize) >= 0 && std::floor((a(k) - Low(k)) * InverseSize) <= last;
    r[static_cast<std::size_t>(k)] = cellOf(k, a(k));
    r[static_cast<std::size_t>(k + 3)] = cellOf(k, b(k));
  }
  return overlaps;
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
  std::vector<std::int64_t> result(suspects.size(), -1);
  if (Entry.empty())
    return result;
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
  // The indexed triangles' boxes and normals where their points are now,
  // side by side, and which of them are suspects (by their place in
  // `suspects`): a pair of suspects is looked at once, from the one
  // listed first in the mesh, and both learn of a crossing.
  // (One cache line per triangle: what the look at a candidate reads.)
  struct alignas(64) Candidate
  {
    double box[6];
    std::uint32_t triangle;
    std::int32_t suspect; // its place in `suspects`, or -1
  };
  std::vector<Candidate> candidate(Near.size());
  std::vector<Plane> plane(Near.size());
  // (A suspect not in the index is found by no other: it looks at all its
  // pairs itself.)
  std::vector<std::int64_t> suspectAt(Near.size(), -1);
  std::vector<char> indexed(suspects.size(), 0);
  for (std::size_t q = 0; q < suspects.size(); ++q)
  {
    const auto it = std::lower_bound(Near.begin(), Near.end(), static_cast<std::uint32_t>(suspects[q]));
    if (it != Near.end() && *it == suspects[q])
    {
      suspectAt[static_cast<std::size_t>(it - Near.begin())] = static_cast<std::int64_t>(q);
      indexed[q] = 1;
    }
  }
  parallel(Near.size(),
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t n = from; n < to; ++n)
      {
        Point3 lo, hi;
        bounds(Near[n], lo, hi);
        Candidate& c = candidate[n];
        for (int k = 0; k < 3; ++k)
          c.box[k] = lo(k), c.box[k + 3] = hi(k);
        c.triangle = Near[n];
        c.suspect = static_cast<std::int32_t>(suspectAt[n]);
        plane[n] = planeOf(mesh, mesh.triangles[Near[n]]);
      }
    });
  // (Each suspect keeps the first in the mesh of the triangles it crosses,
  // whichever thread finds which: the answer does not depend on timing.)
  constexpr std::int64_t none = std::numeric_limits<std::int64_t>::max();
  std::vector<std::atomic<std::int64_t>> out(suspects.size());
  for (auto& o : out)
    o.store(none, std::memory_order_relaxed);
  auto keep = [&](std::size_t q, std::int64_t t)
  {
    std::int64_t seen = out[q].load(std::memory_order_relaxed);
    while (t < seen && !out[q].compare_exchange_weak(seen, t, std::memory_order_relaxed))
    {
    }
  };
  parallel(suspects.size(),
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t q = from; q < to; ++q)
      {
        const std::size_t s = suspects[q];
        Point3 a, b;
        bounds(s, a, b);
        const Plane ps = planeOf(mesh, mesh.triangles[s]);
        std::array<std::int64_t, 6> r;
        if (!range(a, b, r))
          continue;
        for (std::int64_t k = r[2]; k <= r[5]; ++k)
          for (std::int64_t j = r[1]; j <= r[4]; ++j)
            for (std::int64_t i = r[0]; i <= r[3]; ++i)
            {
              const std::size_t cell = cellIndex(i, j, k);
              if (!isTouched(cell))
                continue;
              const std::size_t c = slotOf(cell);
              for (std::uint32_t e = Start[c]; e < Start[c + 1]; ++e)
              {
                const std::uint32_t n = Entry[e];
                const Candidate& candidateN = candidate[n];
                const std::size_t t = candidateN.triangle;
                const double* u = candidateN.box;
                if (t == s || (t < s && candidateN.suspect >= 0 && indexed[q]))
                  continue; // (itself, or a suspect that looks at this pair)
                if (u[3] < a.x() || u[4] < a.y() || u[5] < a.z() || u[0] > b.x() || u[1] > b.y() || u[2] > b.z())
                  continue;
                // (A pair is looked at once: in the cell of the low corner
                // of where the two boxes overlap, which both are listed in.)
                // (The same rounding as range's: the corner lies in both
                // boxes, so its cell is in both ranges.)
                if (cellOf(0, std::max(a.x(), u[0])) != i || cellOf(1, std::max(a.y(), u[1])) != j ||
                  cellOf(2, std::max(a.z(), u[2])) != k)
                  continue;
                if (cross(mesh, mesh.triangles[s], ps, mesh.triangles[t], plane[n]))
                {
                  keep(q, static_cast<std::int64_t>(t));
                  if (candidateN.suspect >= 0)
                    keep(static_cast<std::size_t>(candidateN.suspect), static_cast<std::int64_t>(s));
                }
              }
            }
      }
    });
  for (std::size_t q = 0; q < suspects.size(); ++q)
  {
    const std::int64_t t = out[q].load(std::memory_order_relaxed);
    result[q] = t == none ? -1 : t;
  }
  return result;
}

std::vector<char> crossingTriangles(
  const TriangleMesh& mesh, const std::vector<std::size_t>& suspects, double cell, const ParallelFor& parallel)
{
  return CrossingIndex(mesh, suspects, {}, 0, cell, parallel).crossing(mesh, suspects, parallel);
}
}
