#include "SectionMesh.h"

#include "ConstrainedTriangulation.h"
#include "SectionCurves.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <numeric>

namespace geosketch
{
namespace
{
/// The parts of a polyline inside the box, points on its sides snapped onto them.
std::vector<Polyline2> clipToBox(const Polyline2& line, const Box2& box, double tolerance)
{
  auto snap = [&](Point2 p) {
    if (std::abs(p.x() - box.xmin) <= tolerance)
      p.x() = box.xmin;
    if (std::abs(p.x() - box.xmax) <= tolerance)
      p.x() = box.xmax;
    if (std::abs(p.y() - box.ymin) <= tolerance)
      p.y() = box.ymin;
    if (std::abs(p.y() - box.ymax) <= tolerance)
      p.y() = box.ymax;
    return p;
  };
  std::vector<Polyline2> parts;
  bool open = false;
  for (std::size_t i = 1; i < line.size(); ++i)
  {
    double t0 = 0, t1 = 1;
    const Point2 a = line[i - 1], b = line[i];
    if (!clipSegment(box, a, b, t0, t1) || t1 <= t0)
    {
      open = false;
      continue;
    }
    const Point2 p = t0 == 0 ? a : snap(a + t0 * (b - a));
    const Point2 q = t1 == 1 ? b : snap(a + t1 * (b - a));
    if (!open || parts.back().back() != p)
      parts.push_back({ p });
    if (q != parts.back().back())
      parts.back().push_back(q);
    open = t1 == 1;
  }
  parts.erase(std::remove_if(parts.begin(), parts.end(), [](const Polyline2& p) { return p.size() < 2; }),
    parts.end());
  return parts;
}

struct UnionFind
{
  std::vector<int> parent;
  explicit UnionFind(std::size_t n)
    : parent(n)
  {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int i)
  {
    while (parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

std::uint64_t edgeKey(int from, int to)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) | static_cast<std::uint32_t>(to);
}

std::vector<std::array<int, 3>> neighborsOf(const std::vector<std::array<int, 3>>& triangles)
{
  std::unordered_map<std::uint64_t, int> edges; // directed edge -> its triangle
  edges.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int i = 0; i < 3; ++i)
      edges.emplace(edgeKey(triangles[t][(i + 1) % 3], triangles[t][(i + 2) % 3]), static_cast<int>(t));
  std::vector<std::array<int, 3>> neighbors(triangles.size(), { -1, -1, -1 });
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int i = 0; i < 3; ++i)
    {
      const auto it = edges.find(edgeKey(triangles[t][(i + 2) % 3], triangles[t][(i + 1) % 3]));
      if (it != edges.end())
        neighbors[t][i] = it->second;
    }
  return neighbors;
}

/// Blocks and pieces from the regions: triangles joined across constrained
/// edges between triangles of one layer (pieces: not across faults).
void labelBlocks(SectionMesh& mesh, const std::vector<int>& region, int regions, int layers)
{
  UnionFind blocks(regions), pieces(regions);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i)
    {
      const int n = mesh.neighbors[t][i];
      if (n < 0 || mesh.layer[n] != mesh.layer[t])
        continue;
      blocks.join(region[t], region[n]);
      if (!(mesh.faultEdges[t] & (1u << i)))
        pieces.join(region[t], region[n]);
    }
  // Blocks numbered per layer from left to right (by their leftmost centroid).
  std::vector<double> left(regions, std::numeric_limits<double>::infinity());
  std::vector<int> layerOf(regions, 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    const auto& tri = mesh.triangles[t];
    const double cx = (mesh.points[tri[0]].x() + mesh.points[tri[1]].x() + mesh.points[tri[2]].x()) / 3;
    const int root = blocks.find(region[t]);
    left[root] = std::min(left[root], cx);
    layerOf[root] = mesh.layer[t];
  }
  std::vector<int> roots;
  for (int r = 0; r < regions; ++r)
    if (blocks.find(r) == r && std::isfinite(left[r]))
      roots.push_back(r);
  std::sort(roots.begin(), roots.end(), [&](int a, int b) {
    return layerOf[a] != layerOf[b] ? layerOf[a] < layerOf[b] : left[a] < left[b];
  });
  std::vector<int> blockOfRoot(regions, -1);
  mesh.blocksPerLayer.assign(layers, 0);
  for (int r : roots)
  {
    blockOfRoot[r] = static_cast<int>(mesh.blocks.size());
    mesh.blocks.push_back({ layerOf[r], mesh.blocksPerLayer[layerOf[r]]++ });
  }
  std::vector<int> pieceOfRoot(regions, -1);
  mesh.block.resize(mesh.triangles.size());
  mesh.piece.resize(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    mesh.block[t] = blockOfRoot[blocks.find(region[t])];
    int& p = pieceOfRoot[pieces.find(region[t])];
    if (p < 0)
    {
      p = static_cast<int>(mesh.pieceBlock.size());
      mesh.pieceBlock.push_back(mesh.block[t]);
    }
    mesh.piece[t] = p;
  }
}
}

SectionMesh meshSection(const LayerCakeModel& model, const SectionMeshOptions& options)
{
  const double w = model.frame.width, h = model.frame.height;
  const double diagonal = std::hypot(w, h);
  const double snap = 1e-9 * diagonal;
  const Box2 box{ 0, 0, w, h };
  std::vector<Polyline2> constraints{ { Point2(0, 0), Point2(w, 0), Point2(w, h), Point2(0, h), Point2(0, 0) } };
  for (const Polyline2& curve : model.boundaries)
    for (Polyline2& part : clipToBox(curve, box, snap))
      constraints.push_back(std::move(part));
  const std::size_t firstFault = constraints.size();
  for (const LayerCakeFault& f : model.faults)
    for (const Polyline2& piece : f.pieces)
      for (Polyline2& part : clipToBox(piece, box, snap))
        constraints.push_back(std::move(part));
  snapConstraints(constraints, snap, joinDistance(model.frame));
  // The fault traces as meshed (snapping may have moved them by the join distance).
  const std::vector<Polyline2> faults(constraints.begin() + static_cast<std::ptrdiff_t>(firstFault), constraints.end());
  const double edge = options.edgeLength > 0 ? options.edgeLength : diagonal / 40.0;
  PlanarMesh planar = triangulateDomain(constraints, edge, options.shapeBound);

  SectionMesh mesh;
  mesh.points = std::move(planar.points);
  mesh.triangles = std::move(planar.triangles);
  mesh.neighbors = std::move(planar.neighbors);
  const std::size_t n = mesh.triangles.size();

  // Regions: triangles reached from one another without crossing a constraint.
  // Each region's layer is the one at its largest triangle's centroid (where
  // joined curves moved, a small triangle by them may lie across the drawn
  // curve).
  std::vector<int> region(n, -1);
  std::vector<int> largest; // per region
  double largestArea = 0.0; // of the region being filled
  int regions = 0;
  std::vector<int> stack;
  auto area = [&](int t) {
    const auto& tri = mesh.triangles[t];
    return triangleArea(mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]);
  };
  for (std::size_t seed = 0; seed < n; ++seed)
  {
    if (region[seed] >= 0)
      continue;
    region[seed] = regions;
    largest.push_back(static_cast<int>(seed));
    largestArea = area(static_cast<int>(seed));
    stack.assign(1, static_cast<int>(seed));
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      if (const double a = area(t); a > largestArea)
      {
        largest.back() = t;
        largestArea = a;
      }
      for (int i = 0; i < 3; ++i)
      {
        const int nb = mesh.neighbors[t][i];
        if (nb >= 0 && region[nb] < 0 && !(planar.constrained[t] & (1u << i)))
        {
          region[nb] = regions;
          stack.push_back(nb);
        }
      }
    }
    ++regions;
  }
  std::vector<int> regionLayer(regions);
  for (int r = 0; r < regions; ++r)
  {
    const auto& tri = mesh.triangles[largest[r]];
    regionLayer[r] = std::max(0, layerAt(model, (mesh.points[tri[0]] + mesh.points[tri[1]] + mesh.points[tri[2]]) / 3.0));
  }
  mesh.layer.resize(n);
  for (std::size_t t = 0; t < n; ++t)
    mesh.layer[t] = regionLayer[region[t]];

  // Fault edges: constrained edges lying on a fault piece.
  const double onFault = 1e-7 * diagonal;
  mesh.faultEdges.assign(n, 0);
  for (std::size_t t = 0; t < n; ++t)
    for (int i = 0; i < 3; ++i)
    {
      if (!(planar.constrained[t] & (1u << i)))
        continue;
      const Point2 a = mesh.points[mesh.triangles[t][(i + 1) % 3]];
      const Point2 b = mesh.points[mesh.triangles[t][(i + 2) % 3]];
      for (const Polyline2& f : faults)
        if (distanceToPolyline(f, a) <= onFault && distanceToPolyline(f, b) <= onFault &&
          distanceToPolyline(f, 0.5 * (a + b)) <= onFault)
        {
          mesh.faultEdges[t] |= static_cast<std::uint8_t>(1u << i);
          break;
        }
    }
  labelBlocks(mesh, region, regions, model.layerCount());
  return mesh;
}

SectionMesh refineOneToFour(const SectionMesh& mesh)
{
  SectionMesh out;
  out.points = mesh.points;
  out.blocks = mesh.blocks;
  out.pieceBlock = mesh.pieceBlock;
  out.blocksPerLayer = mesh.blocksPerLayer;
  std::unordered_map<std::uint64_t, int> midpoints;
  midpoints.reserve(2 * mesh.triangles.size());
  auto midpoint = [&](int a, int b) {
    const auto key = edgeKey(std::min(a, b), std::max(a, b));
    auto [it, added] = midpoints.emplace(key, static_cast<int>(out.points.size()));
    if (added)
      out.points.push_back(0.5 * (mesh.points[a] + mesh.points[b]));
    return it->second;
  };
  const std::size_t n = mesh.triangles.size();
  out.triangles.reserve(4 * n);
  for (std::size_t t = 0; t < n; ++t)
  {
    const auto [a, b, c] = mesh.triangles[t];
    const int m0 = midpoint(b, c), m1 = midpoint(c, a), m2 = midpoint(a, b);
    const std::uint8_t f = mesh.faultEdges[t];
    const std::array<std::array<int, 3>, 4> children{ { { a, m2, m1 }, { m2, b, m0 }, { m1, m0, c }, { m0, m1, m2 } } };
    const std::array<std::uint8_t, 4> bits{ static_cast<std::uint8_t>(f & 6u), static_cast<std::uint8_t>(f & 5u),
      static_cast<std::uint8_t>(f & 3u), 0 };
    for (int k = 0; k < 4; ++k)
    {
      out.triangles.push_back(children[k]);
      out.faultEdges.push_back(bits[k]);
      out.layer.push_back(mesh.layer[t]);
      out.block.push_back(mesh.block[t]);
      out.piece.push_back(mesh.piece[t]);
    }
  }
  out.neighbors = neighborsOf(out.triangles);
  return out;
}

std::vector<double> layerAreas(const SectionMesh& mesh, int layers)
{
  std::vector<double> area(layers, 0.0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    const auto& tri = mesh.triangles[t];
    area[mesh.layer[t]] += triangleArea(mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]);
  }
  return area;
}
}
