#include "ConstrainedTriangulation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

namespace
{
/// Exact coordinates as a hash key (-0 and +0 made one).
struct PointKey
{
  double x, y;
  bool operator==(const PointKey& o) const { return x == o.x && y == o.y; }
};
struct PointKeyHash
{
  std::size_t operator()(const PointKey& k) const
  {
    const std::size_t h = std::hash<double>()(k.x + 0.0);
    return h ^ (std::hash<double>()(k.y + 0.0) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2));
  }
};
PointKey keyOf(const Point2& p)
{
  return { p.x() + 0.0, p.y() + 0.0 };
}

bool contains(const std::vector<int>& list, int value)
{
  return std::find(list.begin(), list.end(), value) != list.end();
}

void addOnce(std::vector<int>& list, int value)
{
  if (!contains(list, value))
    list.push_back(value);
}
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

  // The lines through each distinct point. Points are snapped as a whole, so
  // lines that shared a vertex (or a segment) still do afterwards.
  std::unordered_map<PointKey, std::vector<int>, PointKeyHash> linesAt;
  for (std::size_t li = 0; li < lines.size(); ++li)
    for (const Point2& p : lines[li])
      addOnce(linesAt[keyOf(p)], static_cast<int>(li));

  // 1. Each distinct point becomes the nearest kept point within the
  // tolerance, or within the join distance when no line passes through both
  // (a line's own vertices are never joined); otherwise it is kept. Lines are
  // taken in order, so a kept point's first line is its earliest.
  struct Kept
  {
    Point2 point;
    std::vector<int> lines; // every line through it
  };
  std::vector<Kept> kept;
  std::unordered_map<std::size_t, std::vector<int>> keptIn; // cell -> kept points
  std::unordered_map<PointKey, int, PointKeyHash> keptOf;
  std::vector<std::vector<int>> chain(lines.size()); // each line as kept points
  for (std::size_t li = 0; li < lines.size(); ++li)
    for (const Point2& p : lines[li])
    {
      const PointKey key = keyOf(p);
      auto found = keptOf.find(key);
      int k = -1;
      if (found != keptOf.end())
        k = found->second;
      else
      {
        const std::vector<int>& own = linesAt[key];
        double bestDistance = std::numeric_limits<double>::infinity();
        for (int j = cy(p.y() - joinDistance); j <= cy(p.y() + joinDistance); ++j)
          for (int i = cx(p.x() - joinDistance); i <= cx(p.x() + joinDistance); ++i)
          {
            const auto it = keptIn.find(cell(i, j));
            if (it == keptIn.end())
              continue;
            for (int c : it->second)
            {
              const double d = (kept[c].point - p).norm();
              if (!(d < bestDistance))
                continue;
              const bool shared = std::any_of(
                own.begin(), own.end(), [&](int l) { return contains(kept[c].lines, l); });
              if (d <= tolerance || (d <= joinDistance && !shared))
              {
                k = c;
                bestDistance = d;
              }
            }
          }
        if (k < 0)
        {
          k = static_cast<int>(kept.size());
          kept.push_back({ p, {} });
          keptIn[cell(cx(p.x()), cy(p.y()))].push_back(k);
        }
        for (int l : own)
          addOnce(kept[k].lines, l);
        keptOf.emplace(key, k);
      }
      if (chain[li].empty() || chain[li].back() != k)
        chain[li].push_back(k);
    }

  // The segments by cell, and the foot of a point on one.
  std::unordered_map<std::size_t, std::vector<std::pair<int, int>>> segments; // cell -> (line, segment)
  auto gridSegments = [&]() {
    segments.clear();
    for (std::size_t li = 0; li < chain.size(); ++li)
      for (std::size_t s = 1; s < chain[li].size(); ++s)
      {
        const Point2 a = kept[chain[li][s - 1]].point, b = kept[chain[li][s]].point;
        for (int j = cy(std::min(a.y(), b.y()) - joinDistance); j <= cy(std::max(a.y(), b.y()) + joinDistance); ++j)
          for (int i = cx(std::min(a.x(), b.x()) - joinDistance); i <= cx(std::max(a.x(), b.x()) + joinDistance); ++i)
            segments[cell(i, j)].emplace_back(static_cast<int>(li), static_cast<int>(s - 1));
      }
  };
  // The parameter of kept point k's foot on segment s of line li, and the
  // distance to it (infinite when the foot is not inside the segment or k
  // ends it).
  auto foot = [&](int k, int li, int s, double& distance) {
    const int ka = chain[li][s], kb = chain[li][s + 1];
    const Point2 p = kept[k].point, a = kept[ka].point, d = kept[kb].point - a;
    distance = std::numeric_limits<double>::infinity();
    if (k == ka || k == kb || !(d.squaredNorm() > 0.0))
      return 0.0;
    const double t = (p - a).dot(d) / d.squaredNorm();
    if (t > 0.0 && t < 1.0)
      distance = (a + t * d - p).norm();
    return t;
  };
  // The lines having each segment (by its two kept points, lower first).
  std::unordered_map<std::uint64_t, std::vector<int>> linesOfSegment;
  auto segmentKey = [](int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b))) << 32) |
      static_cast<std::uint32_t>(std::max(a, b));
  };
  for (std::size_t li = 0; li < chain.size(); ++li)
    for (std::size_t s = 1; s < chain[li].size(); ++s)
      addOnce(linesOfSegment[segmentKey(chain[li][s - 1], chain[li][s])], static_cast<int>(li));
  // Whether the segment is also one of k's own lines' (a line through k that
  // has that segment too would pass through k twice if it were joined).
  auto ownSegment = [&](int k, int li, int s) {
    const std::vector<int>& having = linesOfSegment[segmentKey(chain[li][s], chain[li][s + 1])];
    return std::any_of(having.begin(), having.end(), [&](int l) { return contains(kept[k].lines, l); });
  };
  std::vector<std::vector<std::vector<int>>> inserts(chain.size()); // kept points per segment
  for (std::size_t li = 0; li < chain.size(); ++li)
    inserts[li].resize(chain[li].size());

  // 2. A point within the join distance of an earlier line's segment moves
  // onto the nearest such segment and becomes its vertex: earlier lines (the
  // section's outline first) keep their shape, and every line through the
  // point moves with it.
  gridSegments();
  std::vector<std::pair<int, Point2>> moves;
  for (int k = 0; k < static_cast<int>(kept.size()); ++k)
  {
    const auto it = segments.find(cell(cx(kept[k].point.x()), cy(kept[k].point.y())));
    if (it == segments.end())
      continue;
    const int first = kept[k].lines.front();
    int bestLine = -1, bestSegment = -1;
    double bestDistance = std::numeric_limits<double>::infinity(), bestT = 0.0;
    for (const auto& [li, s] : it->second)
    {
      if (li >= first || contains(kept[k].lines, li) || ownSegment(k, li, s))
        continue;
      double distance;
      const double t = foot(k, li, s, distance);
      if (distance > tolerance && distance <= joinDistance && distance < bestDistance)
      {
        bestLine = li;
        bestSegment = s;
        bestDistance = distance;
        bestT = t;
      }
    }
    if (bestLine < 0)
      continue;
    const Point2 a = kept[chain[bestLine][bestSegment]].point, b = kept[chain[bestLine][bestSegment + 1]].point;
    moves.emplace_back(k, a + bestT * (b - a));
    addOnce(inserts[bestLine][bestSegment], k);
  }
  for (const auto& [k, q] : moves)
    kept[k].point = q;

  // 3. A point within the tolerance of a segment, or within the join distance
  // of a later line's segment (not one of its own lines' segments), becomes a
  // vertex of that segment.
  gridSegments();
  for (int k = 0; k < static_cast<int>(kept.size()); ++k)
  {
    const auto it = segments.find(cell(cx(kept[k].point.x()), cy(kept[k].point.y())));
    if (it == segments.end())
      continue;
    for (const auto& [li, s] : it->second)
    {
      double distance;
      foot(k, li, s, distance);
      if (distance <= tolerance ||
        (distance <= joinDistance && li > kept[k].lines.front() && !contains(kept[k].lines, li) &&
          !ownSegment(k, li, s)))
        addOnce(inserts[li][s], k);
    }
  }
  for (std::size_t li = 0; li < chain.size(); ++li)
  {
    Polyline2 out;
    for (std::size_t s = 0; s < chain[li].size(); ++s)
    {
      out.push_back(kept[chain[li][s]].point);
      if (s + 1 == chain[li].size())
        break;
      const Point2 a = kept[chain[li][s]].point, d = kept[chain[li][s + 1]].point - a;
      std::vector<int>& list = inserts[li][s];
      std::sort(list.begin(), list.end(),
        [&](int x, int y) { return (kept[x].point - a).dot(d) < (kept[y].point - a).dot(d); });
      for (int k : list)
        if (kept[k].point != out.back())
          out.push_back(kept[k].point);
    }
    out.erase(std::unique(out.begin(), out.end()), out.end());
    lines[li] = std::move(out);
  }
  // The joins were found on the segments as they were: once more at the
  // tolerance only, so that no point is left a rounding error off a segment
  // the joins made.
  if (joinDistance > tolerance)
    snapConstraints(lines, tolerance, tolerance);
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
