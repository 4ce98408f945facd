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
#include <CGAL/refine_mesh_3.h>

#include <Eigen/Geometry>

#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <set>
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

using Polyline = std::vector<K::Point_3>;

/// The sharp edges of the surface as polylines. Triangles are grouped into
/// smooth patches (grown across edges whose normals turn by less than
/// `angle`); patches smaller than `minArea` (needles and slivers along a
/// crease, whose normals mean little) join the neighbour they share the
/// longest boundary with; the features are the edges between patches,
/// chained into polylines between corners (vertices of other than two
/// feature edges). Lines shorter than `eps` between two corners are
/// collapsed (their corners merged), and polyline vertices closer than `eps`
/// to the previous one are dropped: Mesh_3's protection balls would
/// otherwise shrink to those distances.
std::vector<Polyline> featurePolylines(const TriangleMesh& surface, double angle, double minArea, double eps)
{
  const std::size_t nt = surface.triangles.size();
  const auto& pts = surface.points;
  const auto at = [&](std::int64_t v) -> const Point3& { return pts[static_cast<std::size_t>(v)]; };
  std::vector<Point3> normal(nt);
  std::vector<double> area(nt);
  for (std::size_t t = 0; t < nt; ++t)
  {
    const auto& tri = surface.triangles[t];
    const Point3 c = (at(tri[1]) - at(tri[0])).cross(at(tri[2]) - at(tri[0]));
    area[t] = 0.5 * c.norm();
    normal[t] = area[t] > 0 ? Point3(c / (2 * area[t])) : Point3(0, 0, 0);
  }
  // Undirected edges with their two triangles (the surface is closed).
  struct Edge
  {
    std::int64_t a, b;
    std::size_t t;
  };
  std::vector<Edge> halves;
  halves.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int e = 0; e < 3; ++e)
    {
      const std::int64_t a = surface.triangles[t][e], b = surface.triangles[t][(e + 1) % 3];
      halves.push_back({ std::min(a, b), std::max(a, b), t });
    }
  std::sort(halves.begin(), halves.end(), [](const Edge& x, const Edge& y) { return std::tie(x.a, x.b, x.t) < std::tie(y.a, y.b, y.t); });
  struct Pair
  {
    std::int64_t a, b;
    std::size_t t0, t1;
    double length;
  };
  std::vector<Pair> edges;
  edges.reserve(halves.size() / 2);
  for (std::size_t k = 0; k + 1 < halves.size(); k += 2)
    edges.push_back({ halves[k].a, halves[k].b, halves[k].t, halves[k + 1].t, (at(halves[k].a) - at(halves[k].b)).norm() });

  std::vector<std::size_t> parent(nt);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  const std::function<std::size_t(std::size_t)> find = [&](std::size_t x)
  {
    while (parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  const double cosine = std::cos(angle * M_PI / 180.0);
  for (const auto& e : edges)
    if (normal[e.t0].dot(normal[e.t1]) >= cosine)
      parent[find(e.t0)] = find(e.t1);
  for (int pass = 0; pass < 10; ++pass)
  {
    std::unordered_map<std::size_t, double> patchArea;
    for (std::size_t t = 0; t < nt; ++t)
      patchArea[find(t)] += area[t];
    std::map<std::pair<std::size_t, std::size_t>, double> shared; // (small patch, neighbour) -> boundary length
    for (const auto& e : edges)
    {
      const std::size_t p = find(e.t0), q = find(e.t1);
      if (p == q)
        continue;
      if (patchArea[p] < minArea)
        shared[{ p, q }] += e.length;
      if (patchArea[q] < minArea)
        shared[{ q, p }] += e.length;
    }
    std::map<std::size_t, std::pair<double, std::size_t>> best;
    for (const auto& [key, length] : shared)
    {
      auto& b = best[key.first];
      if (length > b.first)
        b = { length, key.second };
    }
    std::size_t merged = 0;
    for (const auto& [p, b] : best)
    {
      const std::size_t x = find(p), y = find(b.second);
      if (x != y)
        parent[x] = y, ++merged;
    }
    if (merged == 0)
      break;
  }

  // Feature edges and their chains.
  std::unordered_map<std::int64_t, std::vector<std::int64_t>> adjacent;
  for (const auto& e : edges)
    if (find(e.t0) != find(e.t1))
    {
      adjacent[e.a].push_back(e.b);
      adjacent[e.b].push_back(e.a);
    }
  std::set<std::pair<std::int64_t, std::int64_t>> used;
  const auto key = [](std::int64_t a, std::int64_t b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  const auto walk = [&](std::int64_t start, std::int64_t next)
  {
    std::vector<std::int64_t> line{ start, next };
    used.insert(key(start, next));
    std::int64_t previous = start, current = next;
    while (current != start && adjacent[current].size() == 2)
    {
      const std::int64_t n = adjacent[current][0] == previous ? adjacent[current][1] : adjacent[current][0];
      if (!used.insert(key(current, n)).second)
        break;
      previous = current, current = n;
      line.push_back(current);
    }
    return line;
  };
  std::vector<std::int64_t> vertices;
  for (const auto& [v, n] : adjacent)
    vertices.push_back(v);
  std::sort(vertices.begin(), vertices.end()); // a reproducible order
  std::vector<std::vector<std::int64_t>> lines;
  for (int loops = 0; loops < 2; ++loops) // chains from corners first, then closed loops
    for (const std::int64_t v : vertices)
      if (loops == 1 || adjacent[v].size() != 2)
        for (const std::int64_t w : adjacent[v])
          if (!used.count(key(v, w)))
            lines.push_back(walk(v, w));
  const auto lengthOf = [&](const std::vector<std::int64_t>& line)
  {
    double sum = 0;
    for (std::size_t i = 1; i < line.size(); ++i)
      sum += (at(line[i]) - at(line[i - 1])).norm();
    return sum;
  };
  std::unordered_map<std::int64_t, std::int64_t> corner; // merged corners
  const std::function<std::int64_t(std::int64_t)> cornerOf = [&](std::int64_t v)
  {
    const auto it = corner.find(v);
    return it == corner.end() || it->second == v ? v : (it->second = cornerOf(it->second));
  };
  std::vector<bool> collapsed(lines.size(), false);
  for (std::size_t l = 0; l < lines.size(); ++l)
    if (lines[l].front() != lines[l].back() && lengthOf(lines[l]) < eps)
    {
      collapsed[l] = true;
      const std::int64_t a = cornerOf(lines[l].front()), b = cornerOf(lines[l].back());
      if (a != b)
        corner[b] = a;
    }
  std::vector<Polyline> out;
  const auto point = [&](std::int64_t v) { const Point3& p = at(v); return K::Point_3(p.x(), p.y(), p.z()); };
  for (std::size_t l = 0; l < lines.size(); ++l)
  {
    if (collapsed[l])
      continue;
    const auto& line = lines[l];
    const Point3 last = at(cornerOf(line.back()));
    Point3 kept = at(cornerOf(line.front()));
    Polyline polyline{ point(cornerOf(line.front())) };
    for (std::size_t i = 1; i + 1 < line.size(); ++i)
      if ((at(line[i]) - kept).norm() >= eps && (at(line[i]) - last).norm() >= eps)
      {
        kept = at(line[i]);
        polyline.push_back(point(line[i]));
      }
    polyline.push_back(point(cornerOf(line.back())));
    if (polyline.size() == 2 && polyline.front() == polyline.back())
      continue; // a loop shorter than eps
    if (polyline.size() == 3 && polyline.front() == polyline.back())
      continue; // a loop of two segments: a back-and-forth, not a curve
    out.push_back(std::move(polyline));
  }
  return out;
}

/// Boundary edges of the complex's cells with more than two boundary faces
/// (two wedges of cells meeting along an edge) are made manifold: around
/// such an edge, either every run of outside cells but the largest is
/// added, or every run of inside cells but the largest removed, whichever
/// changes less volume (never adding an infinite cell). A cell is changed
/// once at most in the first eight rounds; after that an edge no option
/// leaves alone is repaired anyway (the cheaper way), and the rounds are
/// bounded, so this ends.
void repairNonManifoldEdges(Complex& complex, std::size_t& repaired)
{
  using Vertex = Triangulation::Vertex_handle;
  using Cell = Triangulation::Cell_handle;
  Triangulation& tr = complex.triangulation();
  std::set<Cell> changed;
  const auto volumeOf = [&](const std::vector<Cell>& cells)
  {
    double sum = 0;
    for (const Cell& c : cells)
    {
      if (tr.is_infinite(c))
        return std::numeric_limits<double>::infinity();
      sum += std::abs(CGAL::volume(tr.point(c->vertex(0)).point(), tr.point(c->vertex(1)).point(),
        tr.point(c->vertex(2)).point(), tr.point(c->vertex(3)).point()));
    }
    return sum;
  };
  for (int round = 0; round < 16; ++round)
  {
    std::map<std::pair<Vertex, Vertex>, std::pair<int, Cell>> uses;
    for (auto c = complex.cells_in_complex_begin(); c != complex.cells_in_complex_end(); ++c)
      for (int i = 0; i < 4; ++i)
        if (!complex.is_in_complex(c->neighbor(i)))
          for (int a = 0; a < 4; ++a)
            for (int b = a + 1; b < 4; ++b)
              if (a != i && b != i)
              {
                Vertex va = c->vertex(a), vb = c->vertex(b);
                if (vb < va)
                  std::swap(va, vb);
                auto& use = uses[{ va, vb }];
                ++use.first;
                use.second = c;
              }
    std::size_t fixed = 0, blocked = 0;
    for (const auto& [edge, use] : uses)
    {
      if (use.first <= 2)
        continue;
      // The status may have changed since the count: look again.
      Cell c;
      int i, j;
      if (!tr.is_edge(edge.first, edge.second, c, i, j))
        continue;
      std::vector<Cell> ring;
      auto circulator = tr.incident_cells(c, i, j), done = circulator;
      do
        ring.push_back(circulator);
      while (++circulator != done);
      const std::size_t m = ring.size();
      std::size_t start = 0;
      while (start < m && complex.is_in_complex(ring[start]) == complex.is_in_complex(ring[(start + m - 1) % m]))
        ++start;
      if (start == m)
        continue; // all in or all out now
      std::vector<std::pair<bool, std::vector<Cell>>> runs;
      for (std::size_t k = 0; k < m; ++k)
      {
        const Cell& cell = ring[(start + k) % m];
        const bool in = complex.is_in_complex(cell);
        if (runs.empty() || runs.back().first != in)
          runs.push_back({ in, {} });
        runs.back().second.push_back(cell);
      }
      if (runs.size() <= 2)
        continue;
      // Per option (fill: outside runs added; otherwise inside runs
      // removed): its cost and the run it keeps.
      double cost[2] = { 0, 0 }, largest[2] = { -1, -1 };
      std::size_t keep[2] = { 0, 0 };
      bool allowed[2] = { true, true };
      for (std::size_t r = 0; r < runs.size(); ++r)
      {
        const int option = runs[r].first ? 0 : 1; // inside runs are what option 0 removes
        const double v = volumeOf(runs[r].second);
        cost[option] += v;
        if (v > largest[option])
          largest[option] = v, keep[option] = r;
      }
      for (int option = 0; option < 2; ++option)
      {
        cost[option] -= largest[option];
        for (std::size_t r = 0; r < runs.size(); ++r)
          if ((runs[r].first ? 0 : 1) == option && r != keep[option])
            for (const Cell& cell : runs[r].second)
              if (changed.count(cell) || tr.is_infinite(cell))
                allowed[option] = false;
      }
      int option = -1;
      if (allowed[0] && (!allowed[1] || cost[0] <= cost[1]))
        option = 0;
      else if (allowed[1])
        option = 1;
      else if (round >= 8)
      {
        // (Late rounds: an edge whose every option changes a cell again is
        // repaired anyway, the cheaper way without an infinite cell; the
        // rounds are bounded, so this still ends.)
        for (int o = 0; o < 2; ++o)
          if (std::isfinite(cost[o]) && (option < 0 || cost[o] < cost[option]))
            option = o;
      }
      if (option < 0)
      {
        ++blocked;
        continue;
      }
      for (std::size_t r = 0; r < runs.size(); ++r)
        if ((runs[r].first ? 0 : 1) == option && r != keep[option])
          for (const Cell& cell : runs[r].second)
          {
            if (option == 0)
              complex.remove_from_complex(cell);
            else
              complex.add_to_complex(cell, 1);
            changed.insert(cell);
          }
      ++fixed;
    }
    repaired += fixed;
    if (fixed == 0 && blocked > 0 && round < 7)
      round = 7; // (on to the rounds that may change a cell again)
    else if (fixed == 0)
      break;
  }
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
  RockVolumeReport local;
  local.size = size;
  std::vector<Polyline> features;
  if (options.featureAngle > 0)
    features = featurePolylines(surface, options.featureAngle, options.patchAreaFactor * size * size,
      options.featureMergeFactor * size);
  const SurfaceMesh polyhedron = toSurfaceMesh(surface);
  Domain domain(polyhedron);
  domain.add_features(features.begin(), features.end());
  local.featureCurves = features.size();
  local.domain = secondsSince(start);

  start = std::chrono::steady_clock::now();
  namespace params = CGAL::parameters;
  const Criteria criteria(params::edge_size = size, params::facet_angle = 25.0, params::facet_size = size,
    params::facet_distance = options.distanceFactor * size, params::cell_radius_edge_ratio = options.radiusEdgeRatio,
    params::cell_size = size);
  CGAL::get_default_random() = CGAL::Random(options.seed);
  Complex complex;
  if (!features.empty())
  {
    // make_mesh_3's protection, with a smallest ball radius: without one,
    // balls shrink to the distance between nearby features and CGAL 5.5
    // refines them without end.
    using Sizing = CGAL::Mesh_3::internal::Edge_criteria_sizing_field_wrapper<Criteria::Edge_criteria>;
    CGAL::Mesh_3::Protect_edges_sizing_field<Complex, Domain, Sizing> protect(
      complex, domain, Sizing(criteria.edge_criteria_object()), options.minimalBallFactor * size);
    protect(true);
  }
  bool initialize = complex.triangulation().dimension() != 3;
  if (!initialize)
  {
    CGAL::Mesh_3::C3T3_helpers<Complex, Domain> helper(complex, domain);
    helper.update_restricted_facets();
    initialize = complex.number_of_facets() == 0;
  }
  if (initialize)
    CGAL::Mesh_3::internal::init_c3t3(complex, domain, criteria, -1);
  CGAL::refine_mesh_3(complex, domain, criteria, params::no_perturb(), params::no_exude(), params::no_reset_c3t3());
  if (options.perturb)
    CGAL::perturb_mesh_3(complex, domain, params::time_limit = 0);
  if (options.exude)
    CGAL::exude_mesh_3(complex, params::time_limit = 0, params::sliver_bound = options.sliverBound);
  local.meshing = secondsSince(start);
  start = std::chrono::steady_clock::now();
  if (options.repair)
    repairNonManifoldEdges(complex, local.repairedEdges);
  local.repair = secondsSince(start);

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
  {
    const TriangleMesh boundary = boundaryOf(out);
    std::map<std::pair<std::int64_t, std::int64_t>, int> uses;
    for (const auto& t : boundary.triangles)
      for (int e = 0; e < 3; ++e)
        ++uses[{ std::min(t[e], t[(e + 1) % 3]), std::max(t[e], t[(e + 1) % 3]) }];
    for (const auto& [edge, n] : uses)
      local.nonManifoldEdges += n != 2;
  }
  if (report)
    *report = local;
  return out;
}
}
