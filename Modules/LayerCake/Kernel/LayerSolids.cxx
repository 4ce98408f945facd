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
  // Walls: the outline of each block, edge by edge. A wall takes the face's
  // texture coordinates at its edge and carries them on around the corner:
  // an end wall (facing left or right) continues u, a wall facing up or down
  // continues v, by the distance from the copy (z = depth), which is the face
  // a viewer sees. So the pattern turns the block's corners unbroken.
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    const int b = mesh.block[t];
    for (int i = 0; i < 3; ++i)
    {
      const int n = mesh.neighbors[t][i];
      if (n >= 0 && mesh.block[n] == b)
        continue;
      const int from = mesh.triangles[t][(i + 1) % 3], to = mesh.triangles[t][(i + 2) % 3];
      const Point2 a = mesh.points[from], c = mesh.points[to];
      const Point2 ua = texture.uv[t][(i + 1) % 3], uc = texture.uv[t][(i + 2) % 3];
      // The outward normal (the block lies left of from -> to).
      const Point2 d = c - a;
      const Point2 outward(d.y(), -d.x());
      Point2 around(0, 0);
      if (std::abs(outward.x()) >= std::abs(outward.y()))
        around.x() = outward.x() > 0 ? 1 : -1;
      else
        around.y() = outward.y() > 0 ? 1 : -1;
      const bool top = std::abs(a.y() - height) <= tolerance && std::abs(c.y() - height) <= tolerance;
      LayerBlockSolid& s = solids[b];
      const int base = static_cast<int>(s.points.size());
      s.points.emplace_back(a.x(), a.y(), 0.0);
      s.points.emplace_back(c.x(), c.y(), 0.0);
      s.points.emplace_back(c.x(), c.y(), depth);
      s.points.emplace_back(a.x(), a.y(), depth);
      s.uv.push_back(ua + depth * around);
      s.uv.push_back(uc + depth * around);
      s.uv.push_back(uc);
      s.uv.push_back(ua);
      const SolidFace face = top ? SolidFace::Top : (outward.y() > 0 ? SolidFace::Upper : SolidFace::Wall);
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
