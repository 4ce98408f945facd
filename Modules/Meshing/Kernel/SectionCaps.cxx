#include "SectionCaps.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <list>
#include <map>
#include <stdexcept>
#include <string>

namespace geosketch
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::int64_t, Kernel>;
using FaceBase = CGAL::Triangulation_face_base_with_info_2<int, Kernel, CGAL::Constrained_triangulation_face_base_2<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Crossing segments are an error, not new points (a segment through a
// point is split there).
using Cdt =
  CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;
}

std::vector<std::array<std::int64_t, 3>> capSection(
  const std::vector<Point2>& points, const std::vector<std::pair<std::int64_t, std::int64_t>>& segments)
{
  std::vector<std::array<std::int64_t, 3>> out;
  if (segments.empty())
    return out;
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handle(points.size());
  std::vector<char> used(points.size(), 0);
  for (const auto& [a, b] : segments)
  {
    if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= points.size() || static_cast<std::size_t>(b) >= points.size() || a == b)
      throw std::invalid_argument("section caps: a segment with a bad end");
    used[static_cast<std::size_t>(a)] = used[static_cast<std::size_t>(b)] = 1;
  }
  for (std::size_t p = 0; p < points.size(); ++p)
    if (used[p])
    {
      const std::size_t before = cdt.number_of_vertices();
      handle[p] = cdt.insert(Kernel::Point_2(points[p].x(), points[p].y()));
      if (cdt.number_of_vertices() == before)
        throw std::invalid_argument("section caps: points " + std::to_string(handle[p]->info()) + " and " +
          std::to_string(p) + " coincide");
      handle[p]->info() = static_cast<std::int64_t>(p);
    }
  try
  {
    for (const auto& [a, b] : segments)
      cdt.insert_constraint(handle[static_cast<std::size_t>(a)], handle[static_cast<std::size_t>(b)]);
  }
  catch (const std::exception&)
  {
    throw std::invalid_argument("section caps: segments cross (the section's loops are not simple)");
  }
  // The nesting depth of every face, from the infinite face (0) inward,
  // across constrained edges only (CGAL's polygon triangulation example).
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
    f->info() = -1;
  std::list<Cdt::Edge> border;
  auto flood = [&](Cdt::Face_handle start, int depth)
  {
    if (start->info() != -1)
      return;
    std::list<Cdt::Face_handle> queue{ start };
    while (!queue.empty())
    {
      const Cdt::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info() != -1)
        continue;
      f->info() = depth;
      for (int i = 0; i < 3; ++i)
      {
        const Cdt::Face_handle n = f->neighbor(i);
        if (n->info() != -1)
          continue;
        if (cdt.is_constrained(Cdt::Edge(f, i)))
          border.emplace_back(f, i);
        else
          queue.push_back(n);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty())
  {
    const Cdt::Edge e = border.front();
    border.pop_front();
    const Cdt::Face_handle n = e.first->neighbor(e.second);
    if (n->info() == -1)
      flood(n, e.first->info() + 1);
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() % 2 == 1)
      out.push_back({ f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info() });
  return out;
}

ClippedSurface clipWithPlane(const std::vector<Point3>& points, const std::vector<std::array<std::int64_t, 3>>& triangles,
  const Point3& origin, const Point3& normal)
{
  const double length = normal.norm();
  if (!(length > 0) || !std::isfinite(length))
    throw std::invalid_argument("clip with a plane: the plane's normal is zero");
  const Point3 n = normal / length;
  const std::int64_t count = static_cast<std::int64_t>(points.size());
  for (const auto& t : triangles)
    for (const std::int64_t p : t)
      if (p < 0 || p >= count)
        throw std::invalid_argument("clip with a plane: a triangle with a bad point");
  // The side of every point: -1 kept, +1 removed, 0 on the plane (its
  // distance within the rounding of points meant to lie on it).
  double reach = 0;
  for (const Point3& p : points)
    reach = std::max(reach, (p - origin).norm());
  const double onPlane = OnPlane * reach;
  std::vector<double> distance(points.size());
  std::vector<signed char> side(points.size());
  for (std::size_t p = 0; p < points.size(); ++p)
  {
    distance[p] = n.dot(points[p] - origin);
    side[p] = static_cast<signed char>(distance[p] < -onPlane ? -1 : distance[p] > onPlane ? 1 : 0);
  }

  // The kept triangles and the cut ones' pieces, on the surface's points
  // (0..count-1) and the crossings (count + k), fanned from their first
  // point.
  std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> crossingOf; // (kept end, removed end)
  std::vector<Point3> crossings;
  auto crossing = [&](std::int64_t kept, std::int64_t removed)
  {
    const auto it = crossingOf.emplace(std::make_pair(kept, removed), count + static_cast<std::int64_t>(crossings.size()));
    if (it.second)
    {
      const std::size_t a = static_cast<std::size_t>(kept), b = static_cast<std::size_t>(removed);
      const double t = distance[a] / (distance[a] - distance[b]);
      crossings.push_back(points[a] + t * (points[b] - points[a]));
    }
    return it.first->second;
  };
  std::vector<std::array<std::int64_t, 3>> pieces;
  for (const auto& t : triangles)
  {
    const int s[3] = { side[static_cast<std::size_t>(t[0])], side[static_cast<std::size_t>(t[1])], side[static_cast<std::size_t>(t[2])] };
    const bool kept = s[0] < 0 || s[1] < 0 || s[2] < 0, removed = s[0] > 0 || s[1] > 0 || s[2] > 0;
    if (!kept)
      continue; // (on the removed side, or in the plane: the caps have it)
    if (!removed)
    {
      pieces.push_back(t);
      continue;
    }
    std::int64_t polygon[4];
    int m = 0;
    for (int i = 0; i < 3; ++i)
    {
      const int j = (i + 1) % 3;
      if (s[i] <= 0)
        polygon[m++] = t[static_cast<std::size_t>(i)];
      if (s[i] * s[j] < 0)
        polygon[m++] = s[i] < 0 ? crossing(t[static_cast<std::size_t>(i)], t[static_cast<std::size_t>(j)])
                                : crossing(t[static_cast<std::size_t>(j)], t[static_cast<std::size_t>(i)]);
    }
    for (int i = 1; i + 1 < m; ++i)
      pieces.push_back({ polygon[0], polygon[i], polygon[i + 1] });
  }

  // The points used, the surface's in their order, then the crossings.
  ClippedSurface out;
  std::vector<std::int64_t> id(points.size() + crossings.size(), -1);
  for (const auto& t : pieces)
    for (const std::int64_t p : t)
      id[static_cast<std::size_t>(p)] = 0;
  for (std::size_t p = 0; p < id.size(); ++p)
    if (id[p] == 0)
    {
      id[p] = static_cast<std::int64_t>(out.points.size());
      const bool own = p < points.size();
      out.points.push_back(own ? points[p] : crossings[p - points.size()]);
      out.source.push_back(own ? static_cast<std::int64_t>(p) : -1);
    }
  for (const auto& t : pieces)
    out.triangles.push_back({ id[static_cast<std::size_t>(t[0])], id[static_cast<std::size_t>(t[1])], id[static_cast<std::size_t>(t[2])] });
  out.capsFrom = out.triangles.size();

  // The section: the edges used by one triangle whose ends both lie on
  // the plane (on it, or crossings), in the plane's coordinates u, v with
  // u x v = n, so the caps (counter-clockwise there) face n.
  std::vector<char> inPlane(out.points.size());
  for (std::size_t p = 0; p < out.points.size(); ++p)
    inPlane[p] = out.source[p] < 0 || side[static_cast<std::size_t>(out.source[p])] == 0;
  std::map<std::pair<std::int64_t, std::int64_t>, int> uses; // (the edges in the plane only)
  for (const auto& t : out.triangles)
    for (std::size_t k = 0; k < 3; ++k)
    {
      const std::int64_t a = t[k], b = t[(k + 1) % 3];
      if (inPlane[static_cast<std::size_t>(a)] && inPlane[static_cast<std::size_t>(b)])
        ++uses[{ std::min(a, b), std::max(a, b) }];
    }
  std::vector<std::pair<std::int64_t, std::int64_t>> segments;
  std::vector<std::int64_t> local(out.points.size(), -1), global;
  auto index = [&](std::int64_t p)
  {
    std::int64_t& l = local[static_cast<std::size_t>(p)];
    if (l < 0)
    {
      l = static_cast<std::int64_t>(global.size());
      global.push_back(p);
    }
    return l;
  };
  for (const auto& [edge, used] : uses)
    if (used == 1)
      segments.emplace_back(index(edge.first), index(edge.second));
  if (segments.empty())
    return out;
  const Point3 u = n.unitOrthogonal(), v = n.cross(u);
  std::vector<Point2> plane(global.size());
  for (std::size_t k = 0; k < global.size(); ++k)
  {
    const Point3 d = out.points[static_cast<std::size_t>(global[k])] - origin;
    plane[k] = Point2(d.dot(u), d.dot(v));
  }
  for (const auto& t : capSection(plane, segments))
    out.triangles.push_back(
      { global[static_cast<std::size_t>(t[0])], global[static_cast<std::size_t>(t[1])], global[static_cast<std::size_t>(t[2])] });

  // Where the part kept touches itself at a point on the plane (pieces of
  // the solid meeting there only: around the point, the kept surface and
  // its caps are parted by sectors of the plane outside the solid, as where
  // the plane runs along a face with the solid beyond it), two fans of
  // triangles meet at the point. Each fan after the first takes its own
  // copy of the point (as csgTetrahedra's corners touching at a point do),
  // so every point has one fan. (Only a point on the plane can be one: a
  // crossing has one fan.)
  std::map<std::int64_t, std::vector<std::pair<std::size_t, std::size_t>>> corners; // point -> (triangle, corner)
  for (std::size_t t = 0; t < out.triangles.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k)
    {
      const std::int64_t p = out.triangles[t][k], from = out.source[static_cast<std::size_t>(p)];
      if (from >= 0 && side[static_cast<std::size_t>(from)] == 0)
        corners[p].emplace_back(t, k);
    }
  for (const auto& [p, at] : corners)
  {
    // The fans: each corner's triangle followed to the next around p
    // (the one whose corner at p comes after this one's far point).
    std::map<std::int64_t, std::size_t> byNext; // the point after p in a triangle -> its entry in `at`
    for (std::size_t e = 0; e < at.size(); ++e)
      byNext[out.triangles[at[e].first][(at[e].second + 1) % 3]] = e;
    std::vector<int> fan(at.size(), -1);
    int fans = 0;
    for (std::size_t first = 0; first < at.size(); ++first)
    {
      if (fan[first] >= 0)
        continue;
      for (std::size_t e = first; fan[e] < 0;)
      {
        fan[e] = fans;
        const std::int64_t after = out.triangles[at[e].first][(at[e].second + 2) % 3];
        const auto next = byNext.find(after);
        if (next == byNext.end())
          break;
        e = next->second;
      }
      ++fans;
    }
    if (fans < 2)
      continue;
    std::vector<std::int64_t> copy(static_cast<std::size_t>(fans), p);
    for (int f = 1; f < fans; ++f)
    {
      copy[static_cast<std::size_t>(f)] = static_cast<std::int64_t>(out.points.size());
      out.points.push_back(out.points[static_cast<std::size_t>(p)]);
      out.source.push_back(out.source[static_cast<std::size_t>(p)]);
    }
    for (std::size_t e = 0; e < at.size(); ++e)
      out.triangles[at[e].first][at[e].second] = copy[static_cast<std::size_t>(fan[e])];
  }
  return out;
}
}
