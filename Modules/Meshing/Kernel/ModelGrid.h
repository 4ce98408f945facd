// The grid a geologic model is sampled and meshed on: `resolution` nodes
// across the model box along each axis (nodes on its faces, exactly), and
// one more node outside the box on each side. The outer layer's nodes take
// the values of the box node they are nearest to, so a function is sampled
// on the box's nodes only, where it is smooth, and copied outward (the rock
// solids are then capped on the box's faces, which are the grid's own).
#pragma once

#include "GeologicModel.h"
#include "MarchingTetrahedra.h"

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace geosketch
{
struct ModelGrid
{
  Box3 box;
  std::array<int, 3> resolution{ { 0, 0, 0 } }; // nodes across the box
  Point3 origin = Point3::Zero();  // the first node, one spacing outside the box
  Point3 spacing = Point3::Ones();
  int n[3] = { 0, 0, 0 };          // nodes along each axis, the outer layer included
  std::size_t nodes = 0;
  std::size_t sx = 1, sy = 0, sz = 0; // strides of the node numbering (x fastest)
  /// The nodes of the whole grid, and of the box alone (numbered within
  /// the whole grid as NarrowBandOptions::numbering says: boxNumbering).
  GridGeometry full, boxNodes;
  std::array<std::size_t, 4> boxNumbering{ { 0, 0, 0, 0 } };
  /// The outer layer's nodes, each with the node of the box it copies.
  std::vector<std::pair<std::size_t, std::size_t>> outerLayer;

  std::size_t index(int i, int j, int k) const
  {
    return static_cast<std::size_t>(i) * sx + static_cast<std::size_t>(j) * sy + static_cast<std::size_t>(k) * sz;
  }
  void coordinates(std::size_t p, int c[3]) const
  {
    c[0] = static_cast<int>(p % sy);
    c[1] = static_cast<int>((p / sy) % static_cast<std::size_t>(n[1]));
    c[2] = static_cast<int>(p / sz);
  }
  /// Node (i, j, k): on the box's faces exactly, free of rounding.
  Point3 node(int i, int j, int k) const
  {
    const int c[3] = { i, j, k };
    Point3 x;
    for (int a = 0; a < 3; ++a)
      x(a) = c[a] == 1 ? box.min(a) : c[a] == n[a] - 2 ? box.max(a) : origin(a) + c[a] * spacing(a);
    return x;
  }
  Point3 point(std::size_t p) const
  {
    int c[3];
    coordinates(p, c);
    return node(c[0], c[1], c[2]);
  }
  /// The nearest point of the box (where a node outside it is sampled).
  Point3 clampToBox(const Point3& x) const { return x.cwiseMax(box.min).cwiseMin(box.max); }
  /// Same box and resolution.
  bool sameAs(const ModelGrid& other) const
  {
    return resolution == other.resolution && box.min == other.box.min && box.max == other.box.max;
  }
};

/// The grid of `box` with nx x ny x nz nodes across it. Throws
/// std::invalid_argument for fewer than 2 along an axis.
ModelGrid makeModelGrid(const Box3& box, int nx, int ny, int nz);
}
