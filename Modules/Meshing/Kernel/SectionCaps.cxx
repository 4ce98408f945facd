#include "SectionCaps.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <list>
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
}
