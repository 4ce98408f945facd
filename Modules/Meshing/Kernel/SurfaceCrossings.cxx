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

/// A double-precision answer that is sure, or not (then CGAL's exact
/// predicates decide).
enum class Sure
{
  No,
  Yes,
  Unsure
};

/// Whether segment pq meets triangle abc (n its normal, (b - a) x (c - a)),
/// sure only where every sign is far above its rounding: the segment's ends
/// on opposite sides of the plane, and where it crosses the plane inside the
/// triangle or outside one of its edges. (The point where it crosses is
/// found to about 1e-6 of the segment, as its ends are at least 1e-9 of
/// the scale off the plane; the margins allow for that.)
Sure segmentMeetsTriangle(const Point3& p, const Point3& q, const Point3& a, const Point3& b, const Point3& c,
  const Eigen::Vector3d& n)
{
  const double ab = (b - a).norm(), ac = (c - a).norm(), bc = (c - b).norm();
  const double edge = std::max({ ab, ac, bc }), length = (q - p).norm();
  const double dp = n.dot(p - a), dq = n.dot(q - a);
  const double m = 1e-9 * ab * ac * std::max((p - a).norm(), (q - a).norm());
  if ((dp > m && dq > m) || (dp < -m && dq < -m))
    return Sure::No;
  if (!((dp > m && dq < -m) || (dp < -m && dq > m)))
    return Sure::Unsure;
  const Point3 x = p + dp / (dp - dq) * (q - p);
  const double moved = 2e-6 * length;
  const double area = n.norm();
  bool inside = true;
  const Point3* corner[3] = { &a, &b, &c };
  for (int k = 0; k < 3; ++k)
  {
    const Point3& u = *corner[k];
    const Point3& w = *corner[(k + 1) % 3];
    const double side = n.dot((w - u).cross(x - u));
    const double margin = (w - u).norm() * (area * moved + 1e-9 * edge * edge * ((x - u).norm() + edge));
    if (side < -margin)
      return Sure::No;
    inside = inside && side > margin;
  }
  return inside ? Sure::Yes : Sure::Unsure;
}

/// Whether triangles s and t (corners, normals) that share no corner meet,
/// sure only where every sign is far above its rounding: each with its
/// corners plainly off the other's plane and across it, the planes not near
/// parallel, and the two segments where each meets the other's plane, on
/// the line where the planes meet, plainly overlapping or apart.
Sure trianglesMeet(const Point3* s, const Eigen::Vector3d& ns, const Point3* t, const Eigen::Vector3d& nt)
{
  // Where triangle u (normal of its own nu) meets the plane through v[0]
  // with normal nv: the interval along direction d; false when unsure.
  auto interval = [](const Point3* u, const Point3* v, const Eigen::Vector3d& nv, const Eigen::Vector3d& d, double& lo,
                    double& hi, double& reach)
  {
    const double e1 = (v[1] - v[0]).norm(), e2 = (v[2] - v[0]).norm();
    double side[3], far = 0;
    for (int k = 0; k < 3; ++k)
    {
      side[k] = nv.dot(u[k] - v[0]);
      far = std::max(far, (u[k] - v[0]).norm());
    }
    const double m = 1e-9 * e1 * e2 * far;
    int lone = -1;
    for (int k = 0; k < 3; ++k)
    {
      if (std::abs(side[k]) <= m)
        return false;
      if ((side[k] > 0) != (side[(k + 1) % 3] > 0) && (side[k] > 0) != (side[(k + 2) % 3] > 0))
        lone = k;
    }
    if (lone < 0)
      return false; // (all on one side: apart, which the caller has ruled out)
    lo = std::numeric_limits<double>::infinity(), hi = -lo, reach = 0;
    for (const int k : { (lone + 1) % 3, (lone + 2) % 3 })
    {
      const Point3 x = u[lone] + side[lone] / (side[lone] - side[k]) * (u[k] - u[lone]);
      const double at = d.dot(x);
      lo = std::min(lo, at), hi = std::max(hi, at);
      reach = std::max(reach, (u[k] - u[lone]).norm());
    }
    return true;
  };
  const Eigen::Vector3d d = ns.cross(nt);
  if (!(d.norm() > 1e-6 * ns.norm() * nt.norm()))
    return Sure::Unsure; // (near parallel planes)
  double slo, shi, sreach, tlo, thi, treach;
  if (!interval(s, t, nt, d, slo, shi, sreach) || !interval(t, s, ns, d, tlo, thi, treach))
    return Sure::Unsure;
  double far = 0;
  for (int k = 0; k < 3; ++k)
    far = std::max({ far, s[k].norm(), t[k].norm() });
  const double margin = d.norm() * (2e-6 * (sreach + treach) + 1e-12 * far);
  const double overlap = std::min(shi, thi) - std::max(slo, tlo);
  if (overlap > margin)
    return Sure::Yes;
  if (overlap < -margin)
    return Sure::No;
  return Sure::Unsure;
}

/// Whether triangles s and t (corners, vertex indices) plainly meet at most
/// in shared corners, seen along axis `axis`: an edge of either, in the
/// plane of the other two axes, has the other's corners that are not its own
/// outside it, by far more than rounding (then their shadows meet at most in
/// the shared corners, and so do they). Neighbours on a surface that is
/// nearly flat, whose corners lie in each other's planes to rounding, are
/// told apart so.
bool apartSeenAlong(const Point3* s, const std::array<std::int64_t, 3>& si, const Point3* t,
  const std::array<std::int64_t, 3>& ti, int axis)
{
  const int x = (axis + 1) % 3, y = (axis + 2) % 3;
  auto orient = [&](const Point3& u, const Point3& w, const Point3& p)
  { return (w(x) - u(x)) * (p(y) - u(y)) - (w(y) - u(y)) * (p(x) - u(x)); };
  auto separates = [&](const Point3* a, const std::array<std::int64_t, 3>& ai, const Point3* b,
                     const std::array<std::int64_t, 3>& bi)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      const double own = orient(a[k], a[k1], a[k2]);
      if (!(std::abs(own) > 1e-6 * (a[k1] - a[k]).norm() * (a[k2] - a[k]).norm()))
        return false; // (a shadow near a segment: no sure side)
      bool all = true;
      for (int j = 0; j < 3 && all; ++j)
      {
        const auto v = bi[static_cast<std::size_t>(j)];
        if (v == ai[static_cast<std::size_t>(k)] || v == ai[static_cast<std::size_t>(k1)])
          continue; // (a shared corner on this edge)
        const double side = own > 0 ? orient(a[k], a[k1], b[j]) : -orient(a[k], a[k1], b[j]);
        all = side < -1e-9 * (a[k1] - a[k]).norm() * (b[j] - a[k]).norm();
      }
      if (all)
        return true;
    }
    return false;
  };
  return separates(s, si, t, ti) || separates(t, ti, s, si);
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
  // (Mostly decided in double precision; CGAL where that is not sure, and
  // for slivers, whose normals rounding may turn.)
  {
    const Point3 sc[3] = { mesh.points[static_cast<std::size_t>(s[0])], mesh.points[static_cast<std::size_t>(s[1])],
      mesh.points[static_cast<std::size_t>(s[2])] };
    const Point3 tc[3] = { mesh.points[static_cast<std::size_t>(t[0])], mesh.points[static_cast<std::size_t>(t[1])],
      mesh.points[static_cast<std::size_t>(t[2])] };
    auto longest = [](const Point3* u)
    { return std::max({ (u[1] - u[0]).squaredNorm(), (u[2] - u[1]).squaredNorm(), (u[0] - u[2]).squaredNorm() }); };
    if (ps.length > 1e-6 * longest(sc) && pt.length > 1e-6 * longest(tc))
    {
      // Seen along the axis both face most.
      int axis = 0;
      double best = -1;
      for (int a = 0; a < 3; ++a)
      {
        const double facing = std::min(std::abs(ps.n(a)) / ps.length, std::abs(pt.n(a)) / pt.length);
        if (facing > best)
          best = facing, axis = a;
      }
      if (apartSeenAlong(sc, s, tc, t, axis))
        return false;
      Sure answer = Sure::Unsure;
      if (shared == 0)
        answer = trianglesMeet(sc, ps.n, tc, pt.n);
      else
      {
        // (The edge opposite the shared corner in either meeting the other.)
        const int sa = (si + 1) % 3, sb = (si + 2) % 3, ta = (ti + 1) % 3, tb = (ti + 2) % 3;
        const Sure first = segmentMeetsTriangle(sc[sa], sc[sb], tc[0], tc[1], tc[2], pt.n);
        const Sure second = first == Sure::Yes ? Sure::Yes : segmentMeetsTriangle(tc[ta], tc[tb], sc[0], sc[1], sc[2], ps.n);
        answer = first == Sure::Yes || second == Sure::Yes ? Sure::Yes
          : first == Sure::No && second == Sure::No        ? Sure::No
                                                           : Sure::Unsure;
      }
      if (answer != Sure::Unsure)
        return answer == Sure::Yes;
    }
  }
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
  // Each point's cells along each axis over all the places it may take
  // (clamped to one cell beyond the grid): a triangle's cells are those of
  // its corners together, as range() gives them for its extent (the same
  // rounding, and floor and clamp keep the order).
  std::vector<std::array<std::int32_t, 6>> pointCells(mesh.points.size());
  parallel(mesh.points.size(),
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t u = from; u < to; ++u)
      {
        Point3 lo = mesh.points[u], hi = lo;
        if (u >= sweepFrom && u - sweepFrom < sweep.size())
          lo = lo.cwiseMin(sweep[u - sweepFrom]), hi = hi.cwiseMax(sweep[u - sweepFrom]);
        for (int k = 0; k < 3; ++k)
        {
          const double beyond = static_cast<double>(Cells[static_cast<std::size_t>(k)]);
          const double a = std::floor((lo(k) - Low(k)) * InverseSize), b = std::floor((hi(k) - Low(k)) * InverseSize);
          pointCells[u][static_cast<std::size_t>(k)] = static_cast<std::int32_t>(a < -1 ? -1 : a > beyond ? beyond : a);
          pointCells[u][static_cast<std::size_t>(k + 3)] = static_cast<std::int32_t>(b < -1 ? -1 : b > beyond ? beyond : b);
        }
      }
    });
  // Triangle t's cells (clamped to the grid); false when it is beside the grid.
  auto triangleRange = [&](std::size_t t, std::array<std::int64_t, 6>& r)
  {
    const auto& tri = mesh.triangles[t];
    const auto& c0 = pointCells[static_cast<std::size_t>(tri[0])];
    const auto& c1 = pointCells[static_cast<std::size_t>(tri[1])];
    const auto& c2 = pointCells[static_cast<std::size_t>(tri[2])];
    bool overlaps = true;
    for (std::size_t k = 0; k < 3; ++k)
    {
      const std::int64_t last = Cells[k] - 1;
      const std::int64_t lo = std::min({ c0[k], c1[k], c2[k] }), hi = std::max({ c0[k + 3], c1[k + 3], c2[k + 3] });
      overlaps = overlaps && hi >= 0 && lo <= last;
      r[k] = std::clamp<std::int64_t>(lo, 0, last);
      r[k + 3] = std::clamp<std::int64_t>(hi, 0, last);
    }
    return overlaps;
  };
  // The cells the suspects may touch.
  // (A bit per cell, and per word of bits the count of those before it:
  // the touched cells are numbered by rank, so only they take room.)
  Touched.assign((cellCount + 63) / 64, 0);
  for (const std::size_t t : suspects)
  {
    std::array<std::int64_t, 6> r;
    triangleRange(t, r);
    for (std::int64_t k = r[2]; k <= r[5]; ++k)
      for (std::int64_t j = r[1]; j <= r[4]; ++j)
        for (std::int64_t i = r[0]; i <= r[3]; ++i)
          Touched[cellIndex(i, j, k) >> 6] |= std::uint64_t(1) << (cellIndex(i, j, k) & 63);
  }
  // The touched cells triangle t may be in: visit(cell) for each, until it
  // returns false.
  auto touchedCells = [&](std::size_t t, const auto& visit)
  {
    std::array<std::int64_t, 6> r;
    if (!triangleRange(t, r))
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
        triangleRange(Near[n], ranges[n]);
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
    std::int32_t cell[3]; // the cell of the box's low corner, as cellOf gives it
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
        {
          c.box[k] = lo(k), c.box[k + 3] = hi(k);
          c.cell[k] = static_cast<std::int32_t>(cellOf(k, lo(k)));
        }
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
                const std::size_t t = Near[n];
                const double* u = candidateN.box;
                if (t == s || (t < s && candidateN.suspect >= 0 && indexed[q]))
                  continue; // (itself, or a suspect that looks at this pair)
                if (u[3] < a.x() || u[4] < a.y() || u[5] < a.z() || u[0] > b.x() || u[1] > b.y() || u[2] > b.z())
                  continue;
                // (A pair is looked at once: in the cell of the low corner
                // of where the two boxes overlap, which both are listed in.)
                // (The same rounding as range's: the corner lies in both
                // boxes, so its cell is in both ranges. cellOf is monotone,
                // so the corner's cell is the larger of the two boxes' low
                // cells along each axis: range's r[0..2] and the candidate's.)
                if (std::max<std::int64_t>(r[0], candidateN.cell[0]) != i || std::max<std::int64_t>(r[1], candidateN.cell[1]) != j ||
                  std::max<std::int64_t>(r[2], candidateN.cell[2]) != k)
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

bool trianglesCross(const TriangleMesh& mesh, std::size_t s, std::size_t t)
{
  if (s == t)
    return false;
  const auto& a = mesh.triangles[s];
  const auto& b = mesh.triangles[t];
  for (int k = 0; k < 3; ++k)
  {
    auto coordinate = [&](const std::array<std::int64_t, 3>& u, int i) { return mesh.points[static_cast<std::size_t>(u[static_cast<std::size_t>(i)])](k); };
    const double alo = std::min({ coordinate(a, 0), coordinate(a, 1), coordinate(a, 2) }),
                 ahi = std::max({ coordinate(a, 0), coordinate(a, 1), coordinate(a, 2) });
    const double blo = std::min({ coordinate(b, 0), coordinate(b, 1), coordinate(b, 2) }),
                 bhi = std::max({ coordinate(b, 0), coordinate(b, 1), coordinate(b, 2) });
    if (ahi < blo || bhi < alo)
      return false;
  }
  return cross(mesh, a, planeOf(mesh, a), b, planeOf(mesh, b));
}

std::vector<char> crossingTriangles(
  const TriangleMesh& mesh, const std::vector<std::size_t>& suspects, double cell, const ParallelFor& parallel)
{
  return CrossingIndex(mesh, suspects, {}, 0, cell, parallel).crossing(mesh, suspects, parallel);
}
}
