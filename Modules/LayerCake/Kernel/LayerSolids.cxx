#include "LayerSolids.h"

#include <Eigen/Geometry>

#include <cmath>
#include <unordered_map>

namespace geosketch
{
std::vector<LayerBlockSolid> extrudeBlocks(
  const SectionMesh& mesh, const SectionTexture& texture, double depth, double height)
{
  const std::size_t blocks = mesh.blocks.size();
  std::vector<LayerBlockSolid> solids(blocks);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    solids[b].layer = mesh.blocks[b].layer;
    solids[b].index = mesh.blocks[b].index;
    solids[b].blocks = mesh.blocksPerLayer[mesh.blocks[b].layer];
  }
  const double tolerance = 1e-9 * std::hypot(height, depth);
  // Face points: one per (mesh point, piece), twice (z = 0 and z = depth).
  std::vector<std::unordered_map<long long, int>> facePoint(blocks);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    LayerBlockSolid& s = solids[mesh.block[t]];
    std::array<int, 3> front{}, back{};
    for (int i = 0; i < 3; ++i)
    {
      const int v = mesh.triangles[t][i];
      const long long key = static_cast<long long>(v) * static_cast<long long>(mesh.pieceBlock.size()) + mesh.piece[t];
      auto [it, added] = facePoint[mesh.block[t]].emplace(key, static_cast<int>(s.points.size()));
      if (added)
      {
        const Point2 p = mesh.points[v];
        s.points.emplace_back(p.x(), p.y(), 0.0);
        s.uv.push_back(texture.uv[t][i]);
        s.points.emplace_back(p.x(), p.y(), depth);
        s.uv.push_back(texture.uv[t][i]);
      }
      back[i] = it->second;
      front[i] = it->second + 1;
    }
    s.triangles.push_back({ back[0], back[2], back[1] });
    s.faces.push_back(SolidFace::Section);
    s.triangles.push_back(front);
    s.faces.push_back(SolidFace::Copy);
  }
  // Walls: the outline of each block, edge by edge, u along the outline.
  for (std::size_t b = 0; b < blocks; ++b)
  {
    // Directed outline edges (the block on their left) and the next edge at each vertex.
    std::unordered_map<int, std::pair<int, int>> next; // from -> (to, triangle)
    std::vector<std::pair<int, int>> outline;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    {
      if (mesh.block[t] != static_cast<int>(b))
        continue;
      for (int i = 0; i < 3; ++i)
      {
        const int n = mesh.neighbors[t][i];
        if (n >= 0 && mesh.block[n] == static_cast<int>(b))
          continue;
        const int from = mesh.triangles[t][(i + 1) % 3], to = mesh.triangles[t][(i + 2) % 3];
        outline.emplace_back(from, to);
        next.emplace(from, std::make_pair(to, static_cast<int>(t)));
      }
    }
    // Arc length along each loop of the outline (a pinched outline, where a
    // vertex starts two edges, is measured edge by edge from 0).
    std::unordered_map<int, double> arc;
    std::unordered_map<int, char> seen;
    for (const auto& [start, unused] : outline)
    {
      if (seen.count(start))
        continue;
      double s = 0.0;
      int v = start;
      while (!seen.count(v))
      {
        seen[v] = 1;
        arc[v] = s;
        const auto it = next.find(v);
        if (it == next.end())
          break;
        s += (mesh.points[it->second.first] - mesh.points[v]).norm();
        v = it->second.first;
      }
    }
    LayerBlockSolid& s = solids[b];
    for (const auto& [from, to] : outline)
    {
      const Point2 a = mesh.points[from], c = mesh.points[to];
      const double ua = arc.count(from) ? arc[from] : 0.0;
      double uc = ua + (c - a).norm();
      const bool top = std::abs(a.y() - height) <= tolerance && std::abs(c.y() - height) <= tolerance;
      const int base = static_cast<int>(s.points.size());
      s.points.emplace_back(a.x(), a.y(), 0.0);
      s.points.emplace_back(c.x(), c.y(), 0.0);
      s.points.emplace_back(c.x(), c.y(), depth);
      s.points.emplace_back(a.x(), a.y(), depth);
      s.uv.emplace_back(ua, 0.0);
      s.uv.emplace_back(uc, 0.0);
      s.uv.emplace_back(uc, depth);
      s.uv.emplace_back(ua, depth);
      const SolidFace face = top ? SolidFace::Top : SolidFace::Wall;
      s.triangles.push_back({ base, base + 1, base + 2 });
      s.triangles.push_back({ base, base + 2, base + 3 });
      s.faces.push_back(face);
      s.faces.push_back(face);
    }
  }
  return solids;
}

double enclosedVolume(const LayerBlockSolid& solid)
{
  double v = 0.0;
  for (const auto& t : solid.triangles)
    v += solid.points[t[0]].dot(solid.points[t[1]].cross(solid.points[t[2]]));
  return v / 6.0;
}
}
