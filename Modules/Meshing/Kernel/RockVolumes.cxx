#include "RockVolumes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Handle_hash_function.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <Eigen/Geometry>

#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

namespace geosketch
{
namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
using Domain = CGAL::Polyhedral_mesh_domain_with_features_3<K, SurfaceMesh>;
using Triangulation = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using Complex = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation, Domain::Corner_index, Domain::Curve_index>;
using Criteria = CGAL::Mesh_criteria_3<Triangulation>;

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string describeEdge(const TriangleMesh& surface, std::int64_t a, std::int64_t b)
{
  std::ostringstream s;
  const Point3& p = surface.points[static_cast<std::size_t>(a)];
  const Point3& q = surface.points[static_cast<std::size_t>(b)];
  s << "edge " << a << "-" << b << " from (" << p.x() << ", " << p.y() << ", " << p.z() << ") to (" << q.x() << ", "
    << q.y() << ", " << q.z() << ")";
  return s.str();
}

/// Throws std::invalid_argument unless every undirected edge is used by
/// exactly two triangles, once in each direction.
void requireClosed(const TriangleMesh& surface)
{
  if (surface.triangles.empty())
    throw std::invalid_argument("tetrahedralize: the surface has no triangles");
  const auto n = static_cast<std::int64_t>(surface.points.size());
  // (low, high, +1 when the triangle runs low -> high)
  std::vector<std::tuple<std::int64_t, std::int64_t, int>> edges;
  edges.reserve(3 * surface.triangles.size());
  for (std::size_t t = 0; t < surface.triangles.size(); ++t)
  {
    const auto& tri = surface.triangles[t];
    for (int e = 0; e < 3; ++e)
    {
      const std::int64_t a = tri[e], b = tri[(e + 1) % 3];
      if (a < 0 || a >= n || b < 0 || b >= n)
        throw std::invalid_argument("tetrahedralize: triangle " + std::to_string(t) + " refers to a point that does not exist");
      if (a == b)
        throw std::invalid_argument("tetrahedralize: triangle " + std::to_string(t) + " repeats a point");
      edges.emplace_back(std::min(a, b), std::max(a, b), a < b ? 1 : -1);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t k = 0; k < edges.size();)
  {
    std::size_t end = k;
    int forward = 0, backward = 0;
    for (; end < edges.size() && std::get<0>(edges[end]) == std::get<0>(edges[k]) &&
         std::get<1>(edges[end]) == std::get<1>(edges[k]);
         ++end)
      (std::get<2>(edges[end]) > 0 ? forward : backward) += 1;
    if (forward != 1 || backward != 1)
    {
      const std::int64_t a = std::get<0>(edges[k]), b = std::get<1>(edges[k]);
      const std::string why = forward + backward == 1 ? "is used by one triangle only (the surface is open)"
        : forward + backward == 2                      ? "is used twice in the same direction (inconsistent orientation)"
                                                       : "is used by " + std::to_string(forward + backward) +
            " triangles (the surface is not 2-manifold)";
      throw std::invalid_argument("tetrahedralize: not a closed surface: " + describeEdge(surface, a, b) + " " + why);
    }
    k = end;
  }
}

double meanEdgeLength(const TriangleMesh& surface)
{
  double sum = 0;
  for (const auto& t : surface.triangles)
    for (int e = 0; e < 3; ++e)
      sum += (surface.points[static_cast<std::size_t>(t[(e + 1) % 3])] - surface.points[static_cast<std::size_t>(t[e])]).norm();
  return sum / (3.0 * static_cast<double>(surface.triangles.size()));
}

/// The surface as a CGAL Surface_mesh; a vertex where two cones of
/// triangles touch (a pinched vertex, allowed between closed components) is
/// duplicated, one copy per cone.
SurfaceMesh toSurfaceMesh(const TriangleMesh& surface)
{
  std::vector<K::Point_3> points;
  points.reserve(surface.points.size());
  for (const auto& p : surface.points)
    points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(surface.triangles.size());
  for (const auto& t : surface.triangles)
    polygons.push_back({ static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]) });
  namespace PMP = CGAL::Polygon_mesh_processing;
  PMP::orient_polygon_soup(points, polygons);
  SurfaceMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (!CGAL::is_closed(mesh))
    throw std::invalid_argument("tetrahedralize: the surface is not closed once pinched vertices are separated");
  return mesh;
}
}

double tetrahedronVolume(const Point3& a, const Point3& b, const Point3& c, const Point3& d)
{
  return (b - a).cross(c - a).dot(d - a) / 6.0;
}

double tetrahedraVolume(const TetrahedralMesh& mesh)
{
  double sum = 0;
  for (const auto& t : mesh.tetrahedra)
    sum += tetrahedronVolume(mesh.points[static_cast<std::size_t>(t[0])], mesh.points[static_cast<std::size_t>(t[1])],
      mesh.points[static_cast<std::size_t>(t[2])], mesh.points[static_cast<std::size_t>(t[3])]);
  return sum;
}

TriangleMesh boundaryOf(const TetrahedralMesh& mesh)
{
  // Outward faces of a positive tetrahedron, opposite its points 0..3.
  static constexpr int faces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
  std::map<std::array<std::int64_t, 3>, std::pair<int, std::array<std::int64_t, 3>>> uses;
  for (const auto& t : mesh.tetrahedra)
    for (const auto& f : faces)
    {
      const std::array<std::int64_t, 3> face = { t[f[0]], t[f[1]], t[f[2]] };
      std::array<std::int64_t, 3> key = face;
      std::sort(key.begin(), key.end());
      auto& use = uses[key];
      ++use.first;
      use.second = face;
    }
  TriangleMesh boundary;
  boundary.points.assign(mesh.points.begin(), mesh.points.end());
  for (const auto& [key, use] : uses)
    if (use.first == 1)
      boundary.triangles.push_back(use.second);
  return boundary;
}

TetrahedralMesh tetrahedralize(const TriangleMesh& surface, const RockVolumeOptions& options, RockVolumeReport* report)
{
  requireClosed(surface);
  const double size = options.size > 0 ? options.size : options.sizeFactor * meanEdgeLength(surface);
  if (!(size > 0) || !std::isfinite(size))
    throw std::invalid_argument("tetrahedralize: the size bound must be positive (size " + std::to_string(options.size) +
      ", size factor " + std::to_string(options.sizeFactor) + ")");
  if (!(options.distanceFactor > 0) || !(options.radiusEdgeRatio >= 2) || !(options.featureAngle >= 0))
    throw std::invalid_argument("tetrahedralize: the distance factor must be positive, the feature angle not "
                                "negative and the radius-edge ratio at least 2");

  auto start = std::chrono::steady_clock::now();
  const SurfaceMesh polyhedron = toSurfaceMesh(surface);
  Domain domain(polyhedron);
  if (options.featureAngle > 0)
    domain.detect_features(options.featureAngle);
  RockVolumeReport local;
  local.size = size;
  domain.get_curves(boost::make_function_output_iterator([&](const auto&) { ++local.featureCurves; }));
  local.domain = secondsSince(start);

  start = std::chrono::steady_clock::now();
  namespace params = CGAL::parameters;
  const Criteria criteria(params::edge_size = size, params::facet_angle = 25.0, params::facet_size = size,
    params::facet_distance = options.distanceFactor * size, params::cell_radius_edge_ratio = options.radiusEdgeRatio,
    params::cell_size = size);
  CGAL::get_default_random() = CGAL::Random(options.seed);
  Complex complex = CGAL::make_mesh_3<Complex>(domain, criteria, params::no_perturb(), params::no_exude());
  if (options.perturb)
    CGAL::perturb_mesh_3(complex, domain, params::time_limit = 0);
  if (options.exude)
    CGAL::exude_mesh_3(complex, params::time_limit = 0);
  local.meshing = secondsSince(start);

  TetrahedralMesh out;
  const Triangulation& tr = complex.triangulation();
  const auto bare = tr.geom_traits().construct_point_3_object();
  std::unordered_map<Triangulation::Vertex_handle, std::int64_t, CGAL::Handle_hash_function> ids;
  out.tetrahedra.reserve(complex.number_of_cells_in_complex());
  for (auto c = complex.cells_in_complex_begin(); c != complex.cells_in_complex_end(); ++c)
  {
    std::array<std::int64_t, 4> tet;
    for (int i = 0; i < 4; ++i)
    {
      const auto v = c->vertex(i);
      const auto [it, added] = ids.emplace(v, static_cast<std::int64_t>(out.points.size()));
      if (added)
      {
        const K::Point_3 p = bare(tr.point(v));
        out.points.emplace_back(p.x(), p.y(), p.z());
      }
      tet[static_cast<std::size_t>(i)] = it->second;
    }
    // Cells of a CGAL triangulation are positively oriented (exact
    // predicates); the rounded coordinates are checked all the same.
    const auto at = [&](int i) -> const Point3& { return out.points[static_cast<std::size_t>(tet[static_cast<std::size_t>(i)])]; };
    if (tetrahedronVolume(at(0), at(1), at(2), at(3)) < 0)
      std::swap(tet[2], tet[3]);
    out.tetrahedra.push_back(tet);
  }
  if (out.tetrahedra.empty())
    throw std::runtime_error("tetrahedralize: no tetrahedron inside the surface at size " + std::to_string(size) +
      " (a solid thinner than the size everywhere)");
  if (report)
    *report = local;
  return out;
}
}
