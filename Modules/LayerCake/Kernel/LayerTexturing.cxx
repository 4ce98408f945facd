#include "LayerTexturing.h"

#include "ConstrainedTriangulation.h"
#include "SectionCurves.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace geosketch
{
namespace
{
enum class EdgeKind : unsigned char
{
  Bottom,
  Top,
  Side
};

struct BoundaryEdge
{
  int from, to;
  EdgeKind kind;
};

/// Pins of a piece whose outer boundary is one bottom run and one top run
/// (with the sides between them), at a rectangle's edges by arc length;
/// false when the boundary is not of that shape.
bool pinToRectangle(const std::vector<Point2>& points, double area, const std::vector<BoundaryEdge>& edges,
  bool arcLength, std::vector<UvPin>& pins)
{
  std::unordered_map<int, std::size_t> outgoing;
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (!outgoing.emplace(edges[e].from, e).second)
      return false; // a vertex the boundary passes twice
  // The loops; the outer one has the largest area.
  std::vector<char> used(edges.size(), 0);
  std::vector<std::size_t> outer;
  double outerArea = 0.0;
  for (std::size_t start = 0; start < edges.size(); ++start)
  {
    if (used[start])
      continue;
    std::vector<std::size_t> loop;
    Polyline2 polygon;
    std::size_t e = start;
    while (!used[e])
    {
      used[e] = 1;
      loop.push_back(e);
      polygon.push_back(points[edges[e].from]);
      const auto next = outgoing.find(edges[e].to);
      if (next == outgoing.end())
        return false;
      e = next->second;
    }
    if (e != start)
      return false;
    const double a = signedArea(polygon);
    if (a > outerArea)
    {
      outerArea = a;
      outer = std::move(loop);
    }
  }
  const std::size_t m = outer.size();
  if (m < 3)
    return false;
  // One run of bottom edges and one of top edges.
  int bottomRuns = 0, topRuns = 0;
  std::size_t firstBottom = m;
  for (std::size_t i = 0; i < m; ++i)
  {
    const EdgeKind k = edges[outer[i]].kind, before = edges[outer[(i + m - 1) % m]].kind;
    if (k != before || m == 1)
    {
      if (k == EdgeKind::Bottom)
      {
        ++bottomRuns;
        firstBottom = i;
      }
      if (k == EdgeKind::Top)
        ++topRuns;
    }
  }
  if (bottomRuns != 1 || topRuns != 1)
    return false;
  std::rotate(outer.begin(), outer.begin() + static_cast<std::ptrdiff_t>(firstBottom), outer.end());
  // Runs in order: bottom, side, top, side (sides possibly empty).
  std::array<std::vector<std::size_t>, 4> runs;
  int run = 0;
  for (std::size_t e : outer)
  {
    const EdgeKind k = edges[e].kind;
    const int wanted = k == EdgeKind::Bottom ? 0 : k == EdgeKind::Top ? 2 : (run <= 1 ? 1 : 3);
    if (wanted < run)
      return false;
    run = wanted;
    runs[run].push_back(e);
  }
  auto length = [&](const std::vector<std::size_t>& r) {
    double s = 0.0;
    for (std::size_t e : r)
      s += (points[edges[e].to] - points[edges[e].from]).norm();
    return s;
  };
  const double lb = length(runs[0]), lt = length(runs[2]);
  const double l = 0.5 * (lb + lt);
  if (!(l > 0) || !(area > 0))
    return false;
  const double t = area / l;
  if (!arcLength)
  {
    // v = 0 along the bottom, v = t along the top, rising evenly along the
    // ends; u = 0 at the bottom's start and free elsewhere. v is then the
    // harmonic function of that outline and u its conjugate: the map is
    // conformal, and the pattern's rows follow the layer.
    std::unordered_map<int, double> v;
    auto pinV = [&](int vertex, double value) {
      auto [it, added] = v.emplace(vertex, value);
      if (!added && it->second != value)
        it->second = 0.5 * t; // a pinched corner, on the bottom and the top: half-way
    };
    const std::array<double, 4> from{ 0.0, 0.0, t, t }, to{ 0.0, t, t, 0.0 };
    for (int r = 0; r < 4; ++r)
    {
      const double total = length(runs[r]);
      double s = 0.0;
      for (std::size_t e : runs[r])
      {
        pinV(edges[e].from, from[r] + (total > 0 ? s / total : 0.0) * (to[r] - from[r]));
        s += (points[edges[e].to] - points[edges[e].from]).norm();
      }
      if (!runs[r].empty())
        pinV(edges[runs[r].back()].to, to[r]);
    }
    for (const auto& [vertex, value] : v)
      pins.push_back({ vertex, 1, value });
    pins.push_back({ edges[runs[0].front()].from, 0, 0.0 });
    return true;
  }
  // The paper's pinning: the whole outline at the rectangle's edges by arc length.
  const std::array<Point2, 4> from{ Point2(0, 0), Point2(l, 0), Point2(l, t), Point2(0, t) };
  const std::array<Point2, 4> to{ Point2(l, 0), Point2(l, t), Point2(0, t), Point2(0, 0) };
  std::unordered_map<int, Point2> at;
  for (int r = 0; r < 4; ++r)
  {
    const double total = length(runs[r]);
    double s = 0.0;
    for (std::size_t e : runs[r])
    {
      const double f = total > 0 ? s / total : 0.0;
      at.emplace(edges[e].from, from[r] + f * (to[r] - from[r]));
      s += (points[edges[e].to] - points[edges[e].from]).norm();
    }
  }
  // Where a side is missing (the layer pinches out), the corner is shared
  // by the bottom and the top: it goes half-way up the rectangle's side.
  if (runs[1].empty())
    at[edges[runs[2].front()].from] = Point2(l, 0.5 * t);
  if (runs[3].empty())
    at[edges[runs[0].front()].from] = Point2(0, 0.5 * t);
  for (const auto& [v, uv] : at)
  {
    pins.push_back({ v, 0, uv.x() });
    pins.push_back({ v, 1, uv.y() });
  }
  return true;
}

/// Two pins at the leftmost and rightmost points, at their own coordinates:
/// a level, undistorted pattern.
void pinLevel(const std::vector<Point2>& points, const std::vector<std::array<int, 3>>& triangles,
  std::vector<UvPin>& pins)
{
  std::vector<int> used;
  for (const auto& t : triangles)
    used.insert(used.end(), t.begin(), t.end());
  int left = used.front(), right = used.front();
  for (int v : used)
  {
    if (points[v].x() < points[left].x())
      left = v;
    if (points[v].x() > points[right].x())
      right = v;
  }
  if (left == right)
    for (int v : used)
      if (v != left)
        right = v;
  pins = { { left, 0, points[left].x() }, { left, 1, points[left].y() }, { right, 0, points[right].x() },
    { right, 1, points[right].y() } };
}

/// A triangle whose three corners are all pinned to one v (or one u) would
/// be mapped flat: where the outline turns sharply, the mesh has such ears
/// along it. The corner with the largest angle (the turn) is unpinned in
/// that coordinate, so the map stays one to one there.
void freeCollapsingCorners(
  const std::vector<Point2>& points, const std::vector<std::array<int, 3>>& triangles, std::vector<UvPin>& pins)
{
  for (int c = 0; c < 2; ++c)
  {
    std::unordered_map<int, double> pinned;
    for (const UvPin& p : pins)
      if (p.component == c)
        pinned[p.vertex] = p.value;
    std::unordered_map<int, char> unpin;
    for (const auto& t : triangles)
    {
      const auto a = pinned.find(t[0]), b = pinned.find(t[1]), d = pinned.find(t[2]);
      if (a == pinned.end() || b == pinned.end() || d == pinned.end())
        continue;
      const double scale = std::max({ std::abs(a->second), std::abs(b->second), std::abs(d->second), 1.0 });
      if (std::abs(a->second - b->second) > 1e-12 * scale || std::abs(a->second - d->second) > 1e-12 * scale)
        continue;
      int widest = 0;
      double best = -2.0;
      for (int i = 0; i < 3; ++i)
      {
        const Point2 u = (points[t[(i + 1) % 3]] - points[t[i]]).normalized();
        const Point2 v = (points[t[(i + 2) % 3]] - points[t[i]]).normalized();
        const double cosine = -u.dot(v); // larger for a wider angle
        if (cosine > best)
        {
          best = cosine;
          widest = i;
        }
      }
      unpin[t[widest]] = 1;
    }
    pins.erase(std::remove_if(pins.begin(), pins.end(),
                 [&](const UvPin& p) { return p.component == c && unpin.count(p.vertex); }),
      pins.end());
  }
}

/// Maps one connected set of triangles (local indices), boundary edges
/// classified; returns uv per local point and whether the rectangle pinning held.
bool mapPiece(const std::vector<Point2>& points, const std::vector<std::array<int, 3>>& triangles,
  const std::vector<BoundaryEdge>& edges, bool arcLength, std::vector<Point2>& uv)
{
  double area = 0.0;
  for (const auto& t : triangles)
    area += triangleArea(points[t[0]], points[t[1]], points[t[2]]);
  std::vector<UvPin> pins;
  const bool rectangle = pinToRectangle(points, area, edges, arcLength, pins);
  if (!rectangle)
  {
    pins.clear();
    pinLevel(points, triangles, pins);
  }
  freeCollapsingCorners(points, triangles, pins);
  try
  {
    uv = leastSquaresConformalMap(points, triangles, pins);
    return rectangle;
  }
  catch (const std::invalid_argument&)
  {
    // A part of the piece the pins do not reach (a strip whose guides meet
    // cuts itself in two): pinned level instead, or left as it lies.
  }
  pins.clear();
  pinLevel(points, triangles, pins);
  try
  {
    uv = leastSquaresConformalMap(points, triangles, pins);
  }
  catch (const std::invalid_argument&)
  {
    uv = points;
  }
  return false;
}
}

SectionTexture textureSection(const LayerCakeModel& model, const SectionMesh& mesh, const SectionTextureOptions& options,
  const ParallelFor& parallel)
{
  const double h = model.frame.height;
  const double tolerance = 1e-9 * std::hypot(model.frame.width, h);
  SectionTexture texture;
  texture.uv.assign(mesh.triangles.size(), {});
  const int pieces = static_cast<int>(mesh.pieceBlock.size());
  std::vector<std::vector<int>> trianglesOf(pieces);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    trianglesOf[mesh.piece[t]].push_back(static_cast<int>(t));

  // The layers a texture stroke guides (the last stroke for a layer wins).
  std::vector<const LayerTexture*> guided(model.layerCount(), nullptr);
  for (const LayerTexture& t : model.textures)
    guided[t.layer] = &t;
  std::vector<StripMap> strips(model.layerCount());
  const double edge = std::hypot(model.frame.width, h) / 40.0;
  for (int layer = 0; layer < model.layerCount(); ++layer)
    if (guided[layer])
      strips[layer] = mapStrip(
        guided[layer]->bottom, guided[layer]->top, model.frame.width, edge, joinDistance(model.frame), options);

  // The pieces are mapped independently, in parallel.
  std::vector<char> level(pieces, 0);
  parallel(static_cast<std::size_t>(pieces), [&](std::size_t first, std::size_t last) {
    for (int p = static_cast<int>(first); p < static_cast<int>(last); ++p)
    {
      std::unordered_map<int, int> local;
      const std::vector<int>& tris = trianglesOf[p];
      if (tris.empty())
        continue;
      const int layer = mesh.layer[tris.front()];
      // A strip of no area (guides that coincide) guides nothing: the piece
      // is mapped as if unguided.
      if (guided[layer] && !strips[layer].mesh.triangles.empty())
      {
        for (int t : tris)
          for (int i = 0; i < 3; ++i)
            texture.uv[t][i] = strips[layer].at(mesh.points[mesh.triangles[t][i]]);
        continue;
      }
      std::vector<Point2> points;
      std::vector<std::array<int, 3>> triangles;
      std::vector<BoundaryEdge> edges;
      for (int t : tris)
      {
        std::array<int, 3> lt{};
        for (int i = 0; i < 3; ++i)
        {
          const int v = mesh.triangles[t][i];
          const auto [it, added] = local.emplace(v, static_cast<int>(points.size()));
          if (added)
            points.push_back(mesh.points[v]);
          lt[i] = it->second;
        }
        triangles.push_back(lt);
      }
      for (int t : tris)
        for (int i = 0; i < 3; ++i)
        {
          const int n = mesh.neighbors[t][i];
          if (n >= 0 && mesh.piece[n] == p)
            continue;
          const int a = mesh.triangles[t][(i + 1) % 3], b = mesh.triangles[t][(i + 2) % 3];
          EdgeKind kind = EdgeKind::Side;
          if (mesh.faultEdges[t] & (1u << i))
            kind = EdgeKind::Side;
          else if (n < 0)
          {
            const double ya = mesh.points[a].y(), yb = mesh.points[b].y();
            if (std::abs(ya) <= tolerance && std::abs(yb) <= tolerance)
              kind = EdgeKind::Bottom;
            else if (std::abs(ya - h) <= tolerance && std::abs(yb - h) <= tolerance)
              kind = EdgeKind::Top;
          }
          else if (mesh.layer[n] > layer)
            kind = EdgeKind::Top;
          else if (mesh.layer[n] < layer)
            kind = EdgeKind::Bottom;
          edges.push_back({ local.at(a), local.at(b), kind });
        }
      std::vector<Point2> uv;
      if (!mapPiece(points, triangles, edges, options.arcLengthPins, uv))
        level[p] = 1;
      for (std::size_t k = 0; k < tris.size(); ++k)
        for (int i = 0; i < 3; ++i)
          texture.uv[tris[k]][i] = uv[triangles[k][i]];
    }
  });
  for (char l : level)
    texture.levelPieces += l;
  return texture;
}

StripMap mapStrip(const Polyline2& bottom, const Polyline2& top, double width, double edgeLength,
  double joinDistance, const SectionTextureOptions& options)
{
  StripMap strip;
  std::vector<Polyline2> outline{ bottom, top, { bottom.front(), top.front() }, { bottom.back(), top.back() } };
  double extent = width;
  for (const Polyline2& l : outline)
    for (const Point2& p : l)
      extent = std::max(extent, std::abs(p.y()));
  snapConstraints(outline, 1e-9 * extent, joinDistance);
  strip.bottom = outline[0]; // as meshed
  strip.top = outline[1];
  strip.mesh = triangulateDomain(outline, edgeLength);
  const PlanarMesh& m = strip.mesh;
  const double tolerance = 1e-9 * extent;
  std::vector<BoundaryEdge> edges;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i)
    {
      if (m.neighbors[t][i] >= 0)
        continue;
      const int a = m.triangles[t][(i + 1) % 3], b = m.triangles[t][(i + 2) % 3];
      const Point2 pa = m.points[a], pb = m.points[b];
      EdgeKind kind = EdgeKind::Top;
      if ((std::abs(pa.x()) <= tolerance && std::abs(pb.x()) <= tolerance) ||
        (std::abs(pa.x() - width) <= tolerance && std::abs(pb.x() - width) <= tolerance))
        kind = EdgeKind::Side;
      else if (distanceToPolyline(strip.bottom, 0.5 * (pa + pb)) <= 1e-7 * extent)
        kind = EdgeKind::Bottom;
      edges.push_back({ a, b, kind });
    }
  if (!m.triangles.empty())
    mapPiece(m.points, m.triangles, edges, options.arcLengthPins, strip.uv);

  // A grid of the triangles for point location.
  Box2& box = strip.bounds;
  box = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };
  for (const Point2& p : m.points)
  {
    box.xmin = std::min(box.xmin, p.x());
    box.ymin = std::min(box.ymin, p.y());
    box.xmax = std::max(box.xmax, p.x());
    box.ymax = std::max(box.ymax, p.y());
  }
  const int cells = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(m.triangles.size()))));
  strip.nx = strip.ny = cells;
  std::vector<std::vector<int>> lists(static_cast<std::size_t>(cells) * cells);
  auto cellX = [&](double x) {
    return std::clamp(static_cast<int>((x - box.xmin) / (box.width() + 1e-300) * cells), 0, cells - 1);
  };
  auto cellY = [&](double y) {
    return std::clamp(static_cast<int>((y - box.ymin) / (box.height() + 1e-300) * cells), 0, cells - 1);
  };
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
  {
    const auto& tri = m.triangles[t];
    double x0 = m.points[tri[0]].x(), x1 = x0, y0 = m.points[tri[0]].y(), y1 = y0;
    for (int v : tri)
    {
      x0 = std::min(x0, m.points[v].x());
      x1 = std::max(x1, m.points[v].x());
      y0 = std::min(y0, m.points[v].y());
      y1 = std::max(y1, m.points[v].y());
    }
    for (int j = cellY(y0); j <= cellY(y1); ++j)
      for (int i = cellX(x0); i <= cellX(x1); ++i)
        lists[static_cast<std::size_t>(j) * cells + i].push_back(static_cast<int>(t));
  }
  strip.gridStart.push_back(0);
  for (const auto& l : lists)
  {
    strip.grid.insert(strip.grid.end(), l.begin(), l.end());
    strip.gridStart.push_back(static_cast<int>(strip.grid.size()));
  }
  return strip;
}

int StripMap::locate(const Point2& p, std::array<double, 3>& bestWeights) const
{
  if (mesh.triangles.empty())
    return -1;
  auto cell = [&](double v, double lo, double extent, int n) {
    return std::clamp(static_cast<int>((v - lo) / (extent + 1e-300) * n), 0, n - 1);
  };
  const int ci = cell(p.x(), bounds.xmin, bounds.width(), nx), cj = cell(p.y(), bounds.ymin, bounds.height(), ny);
  int best = -1;
  double bestScore = -std::numeric_limits<double>::infinity();
  for (int ring = 0; ring < std::max(nx, ny) && (best < 0 || bestScore < -1e-12); ++ring)
  {
    for (int j = cj - ring; j <= cj + ring; ++j)
      for (int i = ci - ring; i <= ci + ring; ++i)
      {
        if (i < 0 || j < 0 || i >= nx || j >= ny || (std::abs(i - ci) != ring && std::abs(j - cj) != ring))
          continue;
        const std::size_t c = static_cast<std::size_t>(j) * nx + i;
        for (int k = gridStart[c]; k < gridStart[c + 1]; ++k)
        {
          const auto& tri = mesh.triangles[grid[k]];
          const Point2 a = mesh.points[tri[0]], b = mesh.points[tri[1]], q = mesh.points[tri[2]];
          const double area = triangleArea(a, b, q);
          if (!(area > 0))
            continue;
          const std::array<double, 3> w{ triangleArea(p, b, q) / area, triangleArea(a, p, q) / area,
            triangleArea(a, b, p) / area };
          const double score = std::min({ w[0], w[1], w[2] });
          if (score > bestScore)
          {
            bestScore = score;
            best = grid[k];
            bestWeights = w;
          }
        }
      }
    if (best >= 0 && bestScore >= -1e-12)
      break;
    if (best >= 0 && ring >= 1)
      break; // outside the strip: the nearest triangles' map, extended
  }
  return best;
}

Point2 StripMap::at(const Point2& p) const
{
  auto interpolate = [&](const Point2& q, double* dvdy) -> Point2 {
    std::array<double, 3> w{};
    const int t = locate(q, w);
    if (t < 0)
      return q;
    const auto& tri = mesh.triangles[t];
    if (dvdy)
    {
      // v's rate along y in that triangle (its affine map's gradient).
      const Point2 a = mesh.points[tri[0]], b = mesh.points[tri[1]], c = mesh.points[tri[2]];
      const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      const double va = uv[tri[0]].y(), vb = uv[tri[1]].y(), vc = uv[tri[2]].y();
      *dvdy = area2 != 0 ? ((b.x() - a.x()) * (vc - va) - (c.x() - a.x()) * (vb - va)) / area2 : 1.0;
    }
    return w[0] * uv[tri[0]] + w[1] * uv[tri[1]] + w[2] * uv[tri[2]];
  };
  if (bottom.empty() || top.empty())
    return interpolate(p, nullptr);
  const double yb = heightAt(bottom, p.x()), yt = heightAt(top, p.x());
  if (p.y() >= yb && p.y() <= yt)
    return interpolate(p, nullptr);
  const bool below = p.y() < yb;
  const double edge = below ? yb : yt;
  double rate = 1.0;
  Point2 q = interpolate(Point2(p.x(), edge), &rate);
  q.y() += std::abs(rate) * (p.y() - edge);
  return q;
}
}
