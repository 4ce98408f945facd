#include "ConstrainedTriangulation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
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

void snapConstraints(std::vector<Polyline2>& lines, double tolerance, double joinDistance)
{
  joinDistance = std::max(joinDistance, tolerance);
  // A grid of cells holding vertices and segments.
  Box2 box{ std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };
  for (const Polyline2& l : lines)
    for (const Point2& p : l)
    {
      box.xmin = std::min(box.xmin, p.x());
      box.ymin = std::min(box.ymin, p.y());
      box.xmax = std::max(box.xmax, p.x());
      box.ymax = std::max(box.ymax, p.y());
    }
  if (!(box.xmax >= box.xmin))
    return;
  double cellSize = std::max({ box.width() / 400.0, box.height() / 400.0, joinDistance });
  if (!(cellSize > 0.0))
    cellSize = 1.0;
  const int nx = std::max(1, static_cast<int>(box.width() / cellSize) + 1);
  const int ny = std::max(1, static_cast<int>(box.height() / cellSize) + 1);
  auto cx = [&](double x) { return std::clamp(static_cast<int>((x - box.xmin) / cellSize), 0, nx - 1); };
  auto cy = [&](double y) { return std::clamp(static_cast<int>((y - box.ymin) / cellSize), 0, ny - 1); };
  auto cell = [&](int i, int j) { return static_cast<std::size_t>(j) * nx + i; };
  // Whether a point at distance d from something of `owners` snaps to it from line `li`.
  auto snaps = [&](double d, const std::vector<int>& owners, int li) {
    return d <= tolerance || (d <= joinDistance && std::find(owners.begin(), owners.end(), li) == owners.end());
  };

  // 1. Each vertex becomes the nearest kept vertex it snaps to, or is kept.
  struct Kept
  {
    Point2 point;
    std::vector<int> lines; // the lines passing through it
  };
  std::vector<Kept> kept;
  std::unordered_map<std::size_t, std::vector<int>> keptIn; // cell -> kept vertices
  for (std::size_t li = 0; li < lines.size(); ++li)
    for (Point2& p : lines[li])
    {
      int best = -1;
      double bestDistance = std::numeric_limits<double>::infinity();
      for (int j = cy(p.y() - joinDistance); j <= cy(p.y() + joinDistance); ++j)
        for (int i = cx(p.x() - joinDistance); i <= cx(p.x() + joinDistance); ++i)
        {
          const auto it = keptIn.find(cell(i, j));
          if (it == keptIn.end())
            continue;
          for (int k : it->second)
          {
            const double d = (kept[k].point - p).norm();
            if (d < bestDistance && snaps(d, kept[k].lines, static_cast<int>(li)))
            {
              best = k;
              bestDistance = d;
            }
          }
        }
      if (best < 0)
      {
        best = static_cast<int>(kept.size());
        kept.push_back({ p, {} });
        keptIn[cell(cx(p.x()), cy(p.y()))].push_back(best);
      }
      p = kept[best].point;
      std::vector<int>& owners = kept[best].lines;
      if (std::find(owners.begin(), owners.end(), static_cast<int>(li)) == owners.end())
        owners.push_back(static_cast<int>(li));
    }
  for (Polyline2& l : lines)
    l.erase(std::unique(l.begin(), l.end()), l.end());

  // The segments of the lines by cell, and where a point falls on one.
  std::unordered_map<std::size_t, std::vector<std::pair<int, int>>> segments; // cell -> (line, segment)
  auto gridSegments = [&]() {
    segments.clear();
    for (std::size_t li = 0; li < lines.size(); ++li)
      for (std::size_t s = 1; s < lines[li].size(); ++s)
      {
        const Point2 a = lines[li][s - 1], b = lines[li][s];
        for (int j = cy(std::min(a.y(), b.y()) - joinDistance); j <= cy(std::max(a.y(), b.y()) + joinDistance); ++j)
          for (int i = cx(std::min(a.x(), b.x()) - joinDistance); i <= cx(std::max(a.x(), b.x()) + joinDistance); ++i)
            segments[cell(i, j)].emplace_back(static_cast<int>(li), static_cast<int>(s - 1));
      }
  };
  // The parameter of p's foot on segment s of line li (NaN off its interior)
  // and the distance to it.
  auto foot = [&](const Point2& p, int li, int s, double& distance) {
    const Point2 a = lines[li][s], b = lines[li][s + 1];
    const Point2 d = b - a;
    distance = std::numeric_limits<double>::infinity();
    if (p == a || p == b || !(d.squaredNorm() > 0.0))
      return std::numeric_limits<double>::quiet_NaN();
    const double t = (p - a).dot(d) / d.squaredNorm();
    if (!(t > 0.0 && t < 1.0))
      return std::numeric_limits<double>::quiet_NaN();
    distance = (a + t * d - p).norm();
    return t;
  };
  // Points to insert into each segment.
  std::vector<std::vector<std::vector<Point2>>> inserts(lines.size());
  for (std::size_t li = 0; li < lines.size(); ++li)
    inserts[li].resize(lines[li].size());
  auto insert = [&](int li, int s, const Point2& p) {
    auto& list = inserts[li][s];
    if (std::find(list.begin(), list.end(), p) == list.end())
      list.push_back(p);
  };

  // 2. A vertex near a segment of an earlier line (within the join distance)
  // moves onto it, and becomes its vertex: earlier lines (the section's
  // outline first) keep their shape.
  gridSegments();
  std::vector<std::pair<int, Point2>> moves; // kept vertex, new place
  for (std::size_t k = 0; k < kept.size(); ++k)
  {
    const auto it = segments.find(cell(cx(kept[k].point.x()), cy(kept[k].point.y())));
    if (it == segments.end())
      continue;
    const int creator = kept[k].lines.front();
    int bestLine = -1, bestSegment = -1;
    double bestDistance = std::numeric_limits<double>::infinity(), bestT = 0;
    for (const auto& [li, s] : it->second)
    {
      double distance;
      const double t = foot(kept[k].point, li, s, distance);
      if (li < creator && distance <= joinDistance && distance > tolerance && distance < bestDistance)
      {
        bestLine = li;
        bestSegment = s;
        bestDistance = distance;
        bestT = t;
      }
    }
    if (bestLine < 0)
      continue;
    const Point2 a = lines[bestLine][bestSegment], b = lines[bestLine][bestSegment + 1];
    const Point2 q = a + bestT * (b - a);
    moves.emplace_back(static_cast<int>(k), q);
    insert(bestLine, bestSegment, q);
  }
  for (const auto& [k, q] : moves)
  {
    for (int li : kept[k].lines)
      for (Point2& p : lines[li])
        if (p == kept[k].point)
          p = q;
    kept[k].point = q;
  }

  // 3. A vertex within the tolerance of a segment, or within the join
  // distance of a later line's segment, becomes a vertex of that segment.
  gridSegments();
  for (const Kept& k : kept)
  {
    const auto it = segments.find(cell(cx(k.point.x()), cy(k.point.y())));
    if (it == segments.end())
      continue;
    for (const auto& [li, s] : it->second)
    {
      double distance;
      foot(k.point, li, s, distance);
      if (distance <= tolerance ||
        (distance <= joinDistance && li > k.lines.front() &&
          std::find(k.lines.begin(), k.lines.end(), li) == k.lines.end()))
        insert(li, s, k.point);
    }
  }
  for (std::size_t li = 0; li < lines.size(); ++li)
  {
    Polyline2 out;
    for (std::size_t s = 0; s < lines[li].size(); ++s)
    {
      out.push_back(lines[li][s]);
      if (s + 1 == lines[li].size())
        break;
      const Point2 a = lines[li][s], d = lines[li][s + 1] - a;
      auto& list = inserts[li][s];
      std::sort(list.begin(), list.end(),
        [&](const Point2& x, const Point2& y) { return (x - a).dot(d) < (y - a).dot(d); });
      for (const Point2& p : list)
        if (p != out.back())
          out.push_back(p);
    }
    out.erase(std::unique(out.begin(), out.end()), out.end());
    lines[li] = std::move(out);
  }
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
