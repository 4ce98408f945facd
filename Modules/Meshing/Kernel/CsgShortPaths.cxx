// The short paths of csgTetrahedra (CsgExtractor.h): voxels that need no
// cutting of planes by planes. Each gives the same points and triangles, in
// the same order, as the general path would (CsgPath::GeneralOnly, tested).
#include "CsgExtractor.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace geosketch
{
namespace csg
{
/// A voxel on the grid's boundary that the set fills, with no function
/// changing sign between its corners on the grid's faces (so none on the
/// caps' edges, and no point from across them): its faces on the
/// boundary are caps, two triangles each. The same points and triangles
/// as tetrahedron() gives.
void Extractor::filledVoxelCaps(const Int3& base, const std::array<std::size_t, 8>& corners, LayerOutput& out) const
{
  // (Each corner's position and number found once for the voxel.)
  std::array<NodeRef, 8> node{};
  std::array<Point3, 8> at{};
  for (std::size_t i = 0; i < 8; ++i)
  {
    node[i] = { corners[i], { base[0] + static_cast<int>(i & 1), base[1] + static_cast<int>((i >> 1) & 1), base[2] + static_cast<int>((i >> 2) & 1) } };
    at[i] = position(node[i]);
  }
  std::uint8_t numbered = 0;
  std::array<std::uint32_t, 8> ids{};
  auto number = [&](int corner)
  {
    const std::size_t i = static_cast<std::size_t>(corner);
    if (!((numbered >> i) & 1))
    {
      numbered = static_cast<std::uint8_t>(numbered | (1u << i));
      ids[i] = out.add(nodeVertex(node[i]));
    }
    return ids[i];
  };
  for (int type = 0; type < 6; ++type)
  {
    std::array<Eigen::Vector3d, 4> capNormal{};
    std::array<bool, 4> cap{};
    if (!voxelCaps(base, type, cap, capNormal))
      continue;
    const int* t = kuhn::Tetrahedra[type];
    for (int k = 0; k < 4; ++k)
    {
      if (!cap[static_cast<std::size_t>(k)])
        continue;
      std::array<int, 3> o{};
      for (int i = 0, j = 0; i < 4; ++i)
        if (i != k && j < 3)
          o[static_cast<std::size_t>(j++)] = t[i];
      const Point3& x0 = at[static_cast<std::size_t>(t[0])];
      const Point3 &a = at[static_cast<std::size_t>(o[0])], &b = at[static_cast<std::size_t>(o[1])], &d = at[static_cast<std::size_t>(o[2])];
      const Eigen::Vector3d normal = (a - x0).cross(b - x0) + (b - x0).cross(d - x0) + (d - x0).cross(a - x0);
      if (normal.dot(capNormal[static_cast<std::size_t>(k)]) < 0)
        std::swap(o[0], o[2]);
      out.triangles.push_back({ number(o[0]), number(o[1]), number(o[2]) });
      out.function.push_back(None);
    }
  }
}

/// A voxel where one function changes sign and no other (the most
/// common): every other literal keeps its sign over the voxel, so the set
/// there is one side of f or not, and the pieces are f's polygons in the
/// six tetrahedra, with no other plane to cut them and no point of
/// another function on their edges, and on the grid's boundary the caps
/// cut by f alone. The same points and triangles, in the same order, as
/// tetrahedron() gives (GeneralOnly tests this); each crossing of the
/// voxel's edges is computed once. Returns false, doing nothing, for a
/// voxel on the boundary that the set fills (its caps may take points
/// from across their edges): the general path's.
bool Extractor::singleFunctionVoxel(
  const Int3& base, const std::array<std::size_t, 8>& corners, std::uint32_t f, bool onBoundary, LayerOutput& out) const
{
  bool positive = false, negative = false; // the set's sides of f
  // (A clause dead in the voxel's brick has a literal negative over the
  // voxel, of a function other than f, which changes sign here.)
  const BrickClauses live = liveClauses(base);
  for (const std::uint32_t* at = live.begin; at != live.end; ++at)
  {
    const std::size_t c = *at;
    std::uint64_t all = ~std::uint64_t(0);
    for (std::size_t n : corners)
      all &= mask(c, n);
    bool dead = false, wantsPositive = false, wantsNegative = false;
    for (std::size_t l = 0; l < Clauses[c].size(); ++l)
    {
      const CsgLiteral& literal = Clauses[c][l];
      if (literal.function == f)
        (literal.negated ? wantsNegative : wantsPositive) = true;
      else
        dead = dead || ((all >> l) & 1) != 0; // negative over the voxel
    }
    if (dead)
      continue;
    if (!wantsPositive && !wantsNegative)
      return !onBoundary; // the clause fills the voxel
    positive = positive || wantsPositive;
    negative = negative || wantsNegative;
  }
  if (positive == negative)
    return !onBoundary; // the set fills the voxel, or misses it
  std::array<NodeRef, 8> node{};
  std::array<double, 8> fv{};
  for (std::size_t i = 0; i < 8; ++i)
  {
    node[i] = { corners[i], { base[0] + static_cast<int>(i & 1), base[1] + static_cast<int>((i >> 1) & 1), base[2] + static_cast<int>((i >> 2) & 1) } };
    fv[i] = value(f, node[i]);
  }
  // The crossings of the voxel's edges (corner pairs i < j, bit i * 8 + j
  // of `made`), each computed and numbered once. (Left uninitialized: only
  // those made are read.)
  struct Crossing
  {
    Key key;
    Point3 x;
    std::uint32_t id;
  };
  union Slot
  {
    Slot() {}
    Crossing c;
  };
  std::array<Slot, 19> crossings;
  std::uint64_t made = 0, numbered = 0;
  auto crossingOf = [&](int i, int j) -> Crossing&
  {
    if (j < i)
      std::swap(i, j);
    const int e = i * 8 + j;
    Crossing& x = crossings[static_cast<std::size_t>(kuhn::Edges.index[i][j])].c;
    if (!((made >> e) & 1))
    {
      made |= std::uint64_t(1) << e;
      const Vertex v = edgeVertex(node[static_cast<std::size_t>(i)], node[static_cast<std::size_t>(j)], f, fv[static_cast<std::size_t>(i)],
        fv[static_cast<std::size_t>(j)]);
      x.key = v.key;
      x.x = v.x;
    }
    return x;
  };
  // A polygon's points: {i, j} the crossing of edge (i, j), {i, i} node i.
  using Polygon = std::array<std::array<int, 2>, 4>;
  std::uint8_t nodeNumbered = 0;
  std::array<std::uint32_t, 8> nodeIds{};
  auto place = [&](const std::array<int, 2>& e) -> Point3
  { return e[0] == e[1] ? position(node[static_cast<std::size_t>(e[0])]) : crossingOf(e[0], e[1]).x; };
  auto number = [&](std::array<int, 2> e) -> std::uint32_t
  {
    if (e[0] == e[1])
    {
      const std::size_t i = static_cast<std::size_t>(e[0]);
      if (!((nodeNumbered >> i) & 1))
      {
        nodeNumbered = static_cast<std::uint8_t>(nodeNumbered | (1u << i));
        nodeIds[i] = out.add(nodeVertex(node[i]));
      }
      return nodeIds[i];
    }
    if (e[1] < e[0])
      std::swap(e[0], e[1]);
    Crossing& x = crossingOf(e[0], e[1]);
    const int bit = e[0] * 8 + e[1];
    if (!((numbered >> bit) & 1))
    {
      numbered |= std::uint64_t(1) << bit;
      x.id = out.add(x.key, x.x);
    }
    return x.id;
  };
  // Turned to face `outward` (as seen from the tetrahedron's corner x0),
  // numbered, and fanned from its first point, as tetrahedron() does.
  auto emit = [&](Polygon& polygon, int size, const Eigen::Vector3d& outward, const Point3& x0, std::uint32_t function)
  {
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (int i = 0; i < size; ++i)
      normal += (place(polygon[static_cast<std::size_t>(i)]) - x0).cross(place(polygon[static_cast<std::size_t>((i + 1) % size)]) - x0);
    if (normal.dot(outward) < 0)
      std::reverse(polygon.begin(), polygon.begin() + size);
    std::array<std::uint32_t, 4> ids{};
    for (int i = 0; i < size; ++i)
      ids[static_cast<std::size_t>(i)] = number(polygon[static_cast<std::size_t>(i)]);
    for (int i = 1; i + 1 < size; ++i)
    {
      out.triangles.push_back({ ids[0], ids[static_cast<std::size_t>(i)], ids[static_cast<std::size_t>(i + 1)] });
      out.function.push_back(function);
    }
  };
  for (int type = 0; type < 6; ++type)
  {
    const int* t = kuhn::Tetrahedra[type];
    const Point3 x0 = position(node[static_cast<std::size_t>(t[0])]);
    int positiveCorners[4], negativeCorners[4], np = 0, nn = 0;
    for (int i = 0; i < 4; ++i)
    {
      if (fv[static_cast<std::size_t>(t[i])] >= 0)
        positiveCorners[np++] = i;
      else
        negativeCorners[nn++] = i;
    }
    if (np > 0 && nn > 0)
    {
      // The polygon's corners as tetrahedron() orders them.
      Polygon polygon{};
      int size = 0;
      if (np == 1 || nn == 1)
      {
        const int a = np == 1 ? positiveCorners[0] : negativeCorners[0];
        for (int i = 0; i < 4; ++i)
          if (i != a)
            polygon[static_cast<std::size_t>(size++)] = { t[a], t[i] };
      }
      else
      {
        const int a = t[positiveCorners[0]], b = t[positiveCorners[1]], c0 = t[negativeCorners[0]], d = t[negativeCorners[1]];
        polygon = { { { a, c0 }, { a, d }, { b, d }, { b, c0 } } };
        size = 4;
      }
      // Facing out of the set: against f's gradient where the set is f's
      // positive side.
      Eigen::Vector3d dv;
      for (int i = 0; i < 3; ++i)
        dv[i] = fv[static_cast<std::size_t>(t[i + 1])] - fv[static_cast<std::size_t>(t[0])];
      const Eigen::Vector3d g = Inverse[static_cast<std::size_t>(type)] * dv;
      emit(polygon, size, positive ? Eigen::Vector3d(-g) : g, x0, f);
    }
    if (!onBoundary)
      continue;
    // Caps: the tetrahedron's faces on the grid's boundary, their part on
    // the set's side of f (split as split() does: from the face's first
    // corner, a crossing after each corner whose edge changes side).
    std::array<Eigen::Vector3d, 4> capNormal{};
    std::array<bool, 4> cap{};
    if (!voxelCaps(base, type, cap, capNormal))
      continue;
    const int want = positive ? 1 : -1;
    for (int k = 0; k < 4; ++k)
    {
      if (!cap[static_cast<std::size_t>(k)])
        continue;
      int o[3], side[3];
      for (int i = 0, j = 0; i < 4; ++i)
        if (i != k && j < 3)
          o[j++] = t[i];
      for (int i = 0; i < 3; ++i)
        side[i] = (fv[static_cast<std::size_t>(o[i])] >= 0 ? 1 : -1) * want;
      Polygon polygon{};
      int size = 0;
      for (int i = 0; i < 3; ++i)
      {
        const int j = (i + 1) % 3;
        if (side[i] > 0)
          polygon[static_cast<std::size_t>(size++)] = { o[i], o[i] };
        if (side[i] * side[j] < 0)
          polygon[static_cast<std::size_t>(size++)] = { o[i], o[j] };
      }
      if (size >= 3)
        emit(polygon, size, capNormal[static_cast<std::size_t>(k)], x0, None);
    }
  }
  return true;
}
}
}
