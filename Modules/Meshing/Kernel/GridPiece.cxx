#include "GridPiece.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace geosketch
{
Box3 GridPiece::box(const Box3& model) const
{
  Box3 b = model;
  for (int a = 0; a < 3; ++a)
  {
    const double spacing = (model.max(a) - model.min(a)) / (whole[static_cast<std::size_t>(a)] - 1);
    const int lo = nodes[static_cast<std::size_t>(2 * a)], hi = nodes[static_cast<std::size_t>(2 * a + 1)];
    b.min(a) = lo == 0 ? model.min(a) : model.min(a) + lo * spacing;
    b.max(a) = hi == whole[static_cast<std::size_t>(a)] - 1 ? model.max(a) : model.min(a) + hi * spacing;
  }
  return b;
}

GridPiece gridPiece(int nx, int ny, int nz, int coarseStep, int piece, int pieces)
{
  if (nx < 2 || ny < 2 || nz < 2)
    throw std::invalid_argument("grid piece: the grid needs at least 2 nodes along each axis");
  if (pieces < 1 || piece < 0 || piece >= pieces)
    throw std::invalid_argument(
      "grid piece: piece " + std::to_string(piece) + " of " + std::to_string(pieces) + " does not exist");
  GridPiece p;
  p.whole = { nx, ny, nz };
  p.nodes = { 0, nx - 1, 0, ny - 1, 0, nz - 1 };
  if (pieces == 1)
    return p;
  const int axis = ny > nx ? 1 : 0;
  const int n = p.whole[static_cast<std::size_t>(axis)];
  const int step = std::max(coarseStep, 1);
  const int cells = (n - 1 + step - 1) / step; // coarse cells along the axis (the last may be short)
  // Piece k takes coarse cells [k * cells / pieces, (k + 1) * cells / pieces).
  const long long first = static_cast<long long>(piece) * cells / pieces;
  const long long last = static_cast<long long>(piece + 1) * cells / pieces;
  int& lo = p.nodes[static_cast<std::size_t>(2 * axis)];
  int& hi = p.nodes[static_cast<std::size_t>(2 * axis + 1)];
  if (last <= first)
  {
    lo = 0, hi = -1; // no cell left for this piece
    return p;
  }
  lo = static_cast<int>(first) * step;
  hi = std::min(static_cast<int>(last) * step, n - 1);
  return p;
}

void dropInnerCaps(TriangleMesh& mesh, const GridPiece& piece, const Box3& model)
{
  if (piece.isWhole() || piece.empty())
    return;
  const Box3 b = piece.box(model);
  struct Face
  {
    int axis;
    double at, tolerance;
  };
  std::vector<Face> faces;
  for (int a = 0; a < 3; ++a)
  {
    const double spacing = (model.max(a) - model.min(a)) / (piece.whole[static_cast<std::size_t>(a)] - 1);
    if (piece.nodes[static_cast<std::size_t>(2 * a)] > 0)
      faces.push_back({ a, b.min(a), 1e-6 * spacing });
    if (piece.nodes[static_cast<std::size_t>(2 * a + 1)] < piece.whole[static_cast<std::size_t>(a)] - 1)
      faces.push_back({ a, b.max(a), 1e-6 * spacing });
  }
  std::size_t kept = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    const auto& tri = mesh.triangles[t];
    bool onFace = false;
    for (const Face& f : faces)
    {
      bool all = true;
      for (int c = 0; c < 3 && all; ++c)
        all = std::abs(mesh.points[static_cast<std::size_t>(tri[static_cast<std::size_t>(c)])](f.axis) - f.at) <= f.tolerance;
      onFace = onFace || all;
    }
    if (!onFace)
      mesh.triangles[kept++] = tri;
  }
  mesh.triangles.resize(kept);
}
}
