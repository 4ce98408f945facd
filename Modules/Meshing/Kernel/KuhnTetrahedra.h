// The Kuhn / Freudenthal split of a voxel into six tetrahedra around its
// main diagonal, as marching tetrahedra (MarchingTetrahedra.h) and its CSG
// form (CsgTetrahedra.h) use it.
//
// - Voxel corners are numbered by bits: x = 1, y = 2, z = 4 (corner c lies
//   at offset (c & 1, (c >> 1) & 1, (c >> 2) & 1) from the voxel's lowest
//   corner 0; corner 7 is the highest).
// - The six tetrahedra are the paths from corner 0 to corner 7 one axis at a
//   time, in every order of the axes: 0 -> 0+a -> 0+a+b -> 7. A point of the
//   voxel lies in the tetrahedron whose path takes its axes in decreasing
//   order of the point's offsets.
// - Every face of the grid is then cut along its diagonal from its lowest
//   corner to its highest, from both sides: neighbouring voxels agree.
// - Their edges are the corner pairs a -> b with a's bits a proper subset of
//   b's: 19 in a voxel. Each is the grid edge of one of the seven directions
//   of a node (+x, +y, +z, +x+y, +x+z, +y+z, +x+y+z) at corner a.
//
// Plain constant tables (constexpr): no allocation, nothing to set up, free
// to read in hot loops.
#pragma once

namespace geosketch
{
namespace kuhn
{
/// Corner c's offset (0 or 1) along axis a (0: x, 1: y, 2: z).
constexpr int cornerOffset(int c, int a)
{
  return (c >> a) & 1;
}

/// The six tetrahedra, corners from 0 to 7, one per order of the axes
/// (Path).
constexpr int Tetrahedra[6][4] = {
  { 0, 1, 3, 7 }, // x, y, z
  { 0, 1, 5, 7 }, // x, z, y
  { 0, 2, 3, 7 }, // y, x, z
  { 0, 2, 6, 7 }, // y, z, x
  { 0, 4, 5, 7 }, // z, x, y
  { 0, 4, 6, 7 }, // z, y, x
};

/// The plane of the voxel that face k of tetrahedron t (the face opposite
/// its corner k) lies in: axis 0, 1 or 2 and side 0 (the voxel's low side
/// along it) or 1 (its high side); axis -1 for a face inside the voxel.
struct FacePlane
{
  int axis = -1;
  int side = 0;
};
constexpr FacePlane facePlane(int t, int k)
{
  for (int a = 0; a < 3; ++a)
  {
    int bits[3] = { 0, 0, 0 }, n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != k)
        bits[n++] = (Tetrahedra[t][i] >> a) & 1;
    if (bits[0] == bits[1] && bits[1] == bits[2])
      return { a, bits[0] };
  }
  return { -1, 0 };
}
struct FacePlaneTable
{
  FacePlane at[6][4];
};
constexpr FacePlaneTable makeFacePlanes()
{
  FacePlaneTable table{};
  for (int t = 0; t < 6; ++t)
    for (int k = 0; k < 4; ++k)
      table.at[t][k] = facePlane(t, k);
  return table;
}
inline constexpr FacePlaneTable FacePlanes = makeFacePlanes();

/// Their paths: corner i + 1 of tetrahedron t is its corner i one step along
/// axis Path[t][i].
constexpr int Path[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };

/// The seven grid edges from a node, as the corner bits of their far end:
/// +x, +y, +z, +x+y, +x+z, +y+z, +x+y+z.
constexpr int DirectionCount = 7;
constexpr int DirectionBits[DirectionCount] = { 1, 2, 4, 3, 5, 6, 7 };

/// The direction (0..6, DirectionBits) of the step from corner a to corner
/// b, b's bits a proper superset of a's.
constexpr int direction(int a, int b)
{
  switch (b & ~a)
  {
    case 1: return 0;
    case 2: return 1;
    case 4: return 2;
    case 3: return 3;
    case 5: return 4;
    case 6: return 5;
    default: return 6; // 7
  }
}

/// The edges of the six tetrahedra, numbered by their lower corner a (0 to
/// 7), then by direction (DirectionBits order).
constexpr int EdgeCount = 19;
struct EdgeTable
{
  int from[EdgeCount] = {};      // the lower corner
  int to[EdgeCount] = {};        // the higher: from | DirectionBits[direction]
  int direction[EdgeCount] = {}; // from `from` (DirectionBits)
  int index[8][8] = {};          // of the edge between two corners, either way; -1: none
};

constexpr EdgeTable makeEdgeTable()
{
  EdgeTable t;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b)
      t.index[a][b] = -1;
  int count = 0;
  for (int a = 0; a < 8; ++a)
    for (int d = 0; d < DirectionCount; ++d)
      if ((a & DirectionBits[d]) == 0)
      {
        const int b = a | DirectionBits[d];
        t.from[count] = a, t.to[count] = b, t.direction[count] = d;
        t.index[a][b] = t.index[b][a] = count++;
      }
  return t;
}

inline constexpr EdgeTable Edges = makeEdgeTable();
static_assert(Edges.index[6][7] == EdgeCount - 1, "19 edges, the last from corner 6 to corner 7");
}
}
