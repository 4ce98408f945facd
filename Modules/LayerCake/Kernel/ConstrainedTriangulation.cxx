#include "ConstrainedTriangulation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <unordered_map>

namespace geosketch
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<Kernel>;
using Fb = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
}

PlanarMesh triangulateDomain(const std::vector<Polyline2>& constraints, double edgeLength, double shapeBound)
{
  Cdt cdt;
  for (const Polyline2& line : constraints)
  {
    Cdt::Vertex_handle previous;
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      const Cdt::Vertex_handle v = cdt.insert(Kernel::Point_2(line[i].x(), line[i].y()));
      if (i > 0 && v != previous)
        cdt.insert_constraint(previous, v);
      previous = v;
    }
  }
  PlanarMesh mesh;
  // Constraints on one line (a strip whose guides coincide) bound no area; the
  // mesher would walk off a one-dimensional triangulation, so stop here.
  if (cdt.dimension() < 2)
    return mesh;
  CGAL::refine_Delaunay_mesh_2(cdt, Criteria(shapeBound, edgeLength));

  std::unordered_map<Cdt::Vertex_handle, int> vertexIndex;
  std::unordered_map<Cdt::Face_handle, int> faceIndex;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
  {
    if (!f->is_in_domain())
      continue;
    std::array<int, 3> t{};
    for (int i = 0; i < 3; ++i)
    {
      const auto v = f->vertex(i);
      auto [it, added] = vertexIndex.emplace(v, static_cast<int>(mesh.points.size()));
      if (added)
        mesh.points.emplace_back(v->point().x(), v->point().y());
      t[i] = it->second;
    }
    faceIndex.emplace(f, static_cast<int>(mesh.triangles.size()));
    mesh.triangles.push_back(t);
  }
  mesh.neighbors.assign(mesh.triangles.size(), { -1, -1, -1 });
  mesh.constrained.assign(mesh.triangles.size(), 0);
  for (const auto& [f, index] : faceIndex)
    for (int i = 0; i < 3; ++i)
    {
      if (f->is_constrained(i))
        mesh.constrained[index] |= static_cast<std::uint8_t>(1u << i);
      const auto n = faceIndex.find(f->neighbor(i));
      if (n != faceIndex.end())
        mesh.neighbors[index][i] = n->second;
    }
  return mesh;
}
}
