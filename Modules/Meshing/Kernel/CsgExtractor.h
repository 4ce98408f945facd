// The extractor of csgTetrahedra (CsgTetrahedra.h): what it knows of the
// grid, the functions and the clauses, and how it walks the voxels.
//
// - CsgExtractor.cxx: the functions' values kept off 0 and the clauses'
//   signs packed per node (computeMasks); the voxels of a row, those the
//   set fills or misses skipped, and per voxel the path it takes (voxel).
// - CsgShortPaths.cxx: a voxel where one function alone changes sign
//   (singleFunctionVoxel), a voxel on the grid's boundary that the set fills
//   (filledVoxelCaps).
// - CsgGeneralPath.cxx: any other voxel, tetrahedron by tetrahedron: the
//   cutting set (relevance), the pieces of its planes and of the caps cut
//   by each other, the points from across the faces, the polygons fanned.
// - CsgTouchingSheets.cxx: where the set is two wedges touching along a
//   line or two corners touching at a point.
//
// The small functions every path calls (a node's value, a clause's signs,
// the points on grid edges) are defined here, in the class, so that each
// path inlines them; nothing here is virtual, and the per-tetrahedron
// buffers are kept per thread (Scratch).
//
// (Internal to the meshing kernel: not installed.)
#pragma once

#include "CsgPointNames.h"
#include "CsgTetrahedra.h"
#include "KuhnTetrahedra.h"

#include "LargeBuffer.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <utility>
#include <vector>

namespace geosketch
{
namespace csg
{
/// A value within this fraction of its node's largest difference to an
/// axis neighbour is pushed out to between half of it and it (keeping its
/// side and the order of values; 0 counts as positive): the interpolant's
/// zero set then keeps at least half that far from the node, and no two
/// named points fall on one place.
constexpr double Keep = 1e-3;

using Int3 = std::array<int, 3>;

/// A grid node: its index and coordinates.
struct NodeRef
{
  std::size_t n = 0;
  Int3 c{};
};

/// A short list in place (no allocation): a cell's points. A convex piece
/// gains at most one point per cut, and a tetrahedron has few cutting
/// functions; past the capacity, further points are dropped (never seen).
template <class T, std::size_t N>
class Small
{
public:
  void push_back(const T& x)
  {
    if (Size < N)
      Items[Size++] = x;
  }
  std::size_t size() const { return Size; }
  bool empty() const { return Size == 0; }
  void clear() { Size = 0; }
  T& operator[](std::size_t i) { return Items[i]; }
  const T& operator[](std::size_t i) const { return Items[i]; }
  const T* begin() const { return Items.data(); }
  const T* end() const { return Items.data() + Size; }
  Small& operator=(std::initializer_list<T> list)
  {
    Size = 0;
    for (const T& x : list)
      push_back(x);
    return *this;
  }

private:
  std::array<T, N> Items; // (left uninitialized: only [0, Size) is read)
  std::size_t Size = 0;
};

/// A convex piece of one function's plane in a tetrahedron: its points in
/// order, what each edge (point i to i + 1) lies on (a face of the
/// tetrahedron: -(k + 1) for the face opposite corner k; or a function),
/// and its side of every other plane of the cutting set (bit r set: where
/// cutting function r is positive).
struct Cell
{
  Small<std::int16_t, 16> v;
  Small<std::int32_t, 16> support;
  std::uint64_t plus = 0;
};

/// What the set does in a tetrahedron: misses it (-1), fills it (+1), or
/// passes through (0) with these functions mattering (ascending), and per
/// clause that can hold there its literals that change sign (as indices
/// into functions, with the literal's negation).
struct Relevance
{
  int status = -1;
  std::size_t count = 0;
  std::array<std::uint32_t, 64> functions{};
  /// Per clause that can hold: its literals that change sign, as bits over
  /// functions, and which of them are negated.
  std::vector<std::array<std::uint64_t, 2>> clauses;
  std::vector<std::pair<std::size_t, std::uint64_t>> partial; // (work space)
  const std::uint32_t* begin() const { return functions.data(); }
  const std::uint32_t* end() const { return functions.data() + count; }
  std::size_t size() const { return count; }
  std::uint32_t operator[](std::size_t i) const { return functions[i]; }
  bool has(std::uint32_t f) const { return std::binary_search(begin(), end(), f); }
};

/// The plane a cell lies on: function `function`, or (a cap) face
/// `face` of the tetrahedron on the grid's boundary.
struct Plane
{
  std::uint32_t function = None;
  int face = -1;
};

/// A piece of the boundary: a cell of a plane where the set lies on one
/// side of it, and whether its points run clockwise seen from outside the
/// set (and are to be reversed). Cutting a cell keeps the order of its
/// points, so every piece of a plane turns as the plane's first polygon in
/// the tetrahedron does: that polygon's turn (it spans the tetrahedron's
/// section, never smaller than the values kept off 0 allow) decides for all
/// of them, not the turn of a piece, which may be a sliver too thin to
/// have one.
struct Piece
{
  Cell cell;
  Plane plane;
  bool reversed = false;
};

/// What one tetrahedron works in, kept per thread (the buffers keep their
/// memory from one tetrahedron to the next).
struct Scratch
{
  Relevance r, other;
  std::vector<Vertex> pool;
  std::vector<Cell> cells, next;
  std::vector<Piece> pieces;
  std::array<std::vector<std::uint32_t>, 4> acrossFace;
  std::vector<std::uint32_t> onGrid, ids;
  std::vector<int> polygon;
  std::vector<std::pair<double, int>> along;
  std::vector<std::array<int, 2>> creases;
  /// The functions read in the tetrahedron, with their values (value())
  /// at its four corners.
  std::vector<std::pair<std::uint32_t, std::array<double, 4>>> cornerValues;
};

class Extractor
{
public:
  Extractor(const GridGeometry& grid, const std::vector<CsgFunction>& values, const std::vector<CsgClause>& clauses,
    const CsgLayout& layout);

  /// A node's index in the functions' values (CsgLayout).
  std::size_t nodeIndex(const Int3& c) const
  {
    return Origin + static_cast<std::size_t>(c[0]) + Step[1] * static_cast<std::size_t>(c[1]) + Step[2] * static_cast<std::size_t>(c[2]);
  }
  Int3 coordsOf(std::size_t n) const
  {
    // (Divisions by the strides through their reciprocals, corrected:
    // exact for indices below 2^52, and a tenth of the time.)
    const std::size_t m = n - Origin;
    const std::size_t k = quotient(m, Step[2], InverseStep[2]), inLayer = m - k * Step[2];
    const std::size_t j = quotient(inLayer, Step[1], InverseStep[1]);
    return { static_cast<int>(inLayer - j * Step[1]), static_cast<int>(j), static_cast<int>(k) };
  }
  static std::size_t quotient(std::size_t a, std::size_t d, double inverse)
  {
    std::size_t q = static_cast<std::size_t>(static_cast<double>(a) * inverse);
    if (q * d > a)
      --q;
    else if ((q + 1) * d <= a)
      ++q;
    return q;
  }
  bool inGrid(const Int3& c) const
  {
    return c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < Grid.nx && c[1] < Grid.ny && c[2] < Grid.nz;
  }
  /// Function f at node n, as sampled.
  double sampled(std::uint32_t f, std::size_t n) const
  {
    const CsgFunction& function = Values[f];
    if (!function.boxed)
      return function.scale * (function.values[n] - function.shift);
    return function.scale * (boxedValue(function, coordsOf(n)) - function.shift);
  }
  /// A boxed function's value at node c of the grid (CsgFunction::boxed).
  double boxedValue(const CsgFunction& function, const Int3& c) const
  {
    int g[3], q[3];
    for (std::size_t a = 0; a < 3; ++a)
    {
      g[a] = c[a] + NodeOrigin[a];
      q[a] = std::min(std::max(g[a], function.lo[a]), function.hi[a]);
    }
    const std::size_t row = static_cast<std::size_t>(function.hi[0] - function.lo[0] + 1);
    const std::size_t layer = row * static_cast<std::size_t>(function.hi[1] - function.lo[1] + 1);
    double v = function.values[static_cast<std::size_t>(q[0] - function.lo[0]) + row * static_cast<std::size_t>(q[1] - function.lo[1]) +
      layer * static_cast<std::size_t>(q[2] - function.lo[2])];
    if (function.tilt[0] != 0 || function.tilt[1] != 0 || function.tilt[2] != 0)
      v += function.tilt[1] * (g[1] * function.step[1] - 1.0) + function.tilt[2] * (g[2] * function.step[2] - 1.0) +
        function.tilt[0] * (g[0] * function.step[0] - 1.0);
    return v;
  }
  /// A value v within `keep` of 0 moved into [keep/2, keep) on its side
  /// (0 counts as positive), in order: two functions that differ at a node
  /// (one series' function shifted to two of its surfaces) stay apart
  /// there. Pushed to keep itself, both became equal wherever both lay
  /// within keep of 0, and their zero sets crossed the grid's edges at
  /// one place.
  static double keptOff(double v, double keep)
  {
    return std::abs(v) >= keep ? v : (v < 0 ? -0.5 : 0.5) * (keep + std::abs(v));
  }
  /// Function f at node n, kept off 0 (Keep).
  double value(std::uint32_t f, std::size_t n) const
  {
    const CsgFunction& function = Values[f];
    if (function.boxed)
      return boxedKept(f, function, coordsOf(n));
    const double v = sampled(f, n);
    if (std::abs(v) >= Threshold[f])
      return v;
    const Int3 c = coordsOf(n);
    const std::size_t* step = Step;
    const int size[3] = { Grid.nx, Grid.ny, Grid.nz };
    double largest = 0;
    for (std::size_t axis = 0; axis < 3; ++axis)
    {
      if (c[axis] > 0)
        largest = std::max(largest, std::abs(sampled(f, n - step[axis]) - v));
      if (c[axis] + 1 < size[axis])
        largest = std::max(largest, std::abs(sampled(f, n + step[axis]) - v));
    }
    return keptOff(v, std::max(Keep * largest, std::numeric_limits<double>::min()));
  }
  /// The same at a node whose coordinates are known (no division to find
  /// them for a boxed function).
  double value(std::uint32_t f, const NodeRef& r) const
  {
    const CsgFunction& function = Values[f];
    return function.boxed ? boxedKept(f, function, r.c) : value(f, r.n);
  }
  /// The same for a boxed function at node c (its neighbours read by
  /// their coordinates).
  double boxedKept(std::uint32_t f, const CsgFunction& function, const Int3& c) const
  {
    const double v = function.scale * (boxedValue(function, c) - function.shift);
    if (std::abs(v) >= Threshold[f])
      return v;
    const int size[3] = { Grid.nx, Grid.ny, Grid.nz };
    double largest = 0;
    for (std::size_t axis = 0; axis < 3; ++axis)
      for (int d : { -1, 1 })
      {
        Int3 b = c;
        b[axis] += d;
        if (b[axis] < 0 || b[axis] >= size[axis])
          continue;
        largest = std::max(largest, std::abs(function.scale * (boxedValue(function, b) - function.shift) - v));
      }
    return keptOff(v, std::max(Keep * largest, std::numeric_limits<double>::min()));
  }

  /// Per function, the threshold below which a value is pushed off 0, and
  /// the clauses' signs per node (Masks); NotFinite set for a value that is
  /// not finite.
  void computeMasks(const ParallelFor& parallel);
  /// Clause c's negative literals at a node, as bits by literal.
  std::uint64_t mask(std::size_t c, std::size_t node) const { return (Masks[(node - Origin) * Words + Word[c]] >> Shift[c]) & Bits[c]; }

  /// The simplex code of nodes of one voxel's closure.
  std::uint64_t simplexCode(const NodeRef* nodes, int count) const
  {
    Int3 lo = nodes[0].c;
    for (int i = 1; i < count; ++i)
      for (std::size_t a = 0; a < 3; ++a)
        lo[a] = std::min(lo[a], nodes[i].c[a]);
    std::uint64_t bits = 0;
    for (int i = 0; i < count; ++i)
      bits |= std::uint64_t(1) << ((nodes[i].c[0] - lo[0]) + 2 * (nodes[i].c[1] - lo[1]) + 4 * (nodes[i].c[2] - lo[2]));
    return (static_cast<std::uint64_t>(nodeIndex(lo)) << 8) | bits;
  }
  Point3 position(const NodeRef& r) const { return Grid.point(r.c[0], r.c[1], r.c[2]); }

  /// A grid node as a point of a cap.
  Vertex nodeVertex(const NodeRef& node) const
  {
    Vertex v;
    v.count = 1;
    v.node = { node.n, 0, 0, 0 };
    v.w = { 1, 0, 0, 0 };
    v.x = position(node);
    v.key = { simplexCode(&node, 1), functionCode(None) };
    return v;
  }

  /// Which faces of tetrahedron `type` of the voxel at `base` lie on the
  /// grid's boundary (face k: the one opposite corner k), with their
  /// outward normals; whether any does. Read from the plane of the voxel
  /// each face lies in (kuhn::FacePlanes): a face is a cap where that plane
  /// is the grid's boundary.
  bool voxelCaps(const Int3& base, int type, std::array<bool, 4>& cap, std::array<Eigen::Vector3d, 4>& normal) const
  {
    bool any = false;
    const int size[3] = { Grid.nx, Grid.ny, Grid.nz };
    for (int k = 0; k < 4; ++k)
    {
      const kuhn::FacePlane& plane = kuhn::FacePlanes.at[type][k];
      if (plane.axis < 0)
        continue;
      const std::size_t a = static_cast<std::size_t>(plane.axis);
      const int at = base[a] + plane.side;
      const bool low = at == 0, high = at == size[a] - 1;
      if (low || high)
      {
        cap[static_cast<std::size_t>(k)] = any = true;
        normal[static_cast<std::size_t>(k)] = Eigen::Vector3d::Unit(plane.axis) * ((low ? -1.0 : 1.0) * (Grid.spacing[a] < 0 ? -1 : 1));
      }
    }
    return any;
  }

  /// The point of grid edge (a, b) where f is zero.
  Vertex edgeVertex(NodeRef a, NodeRef b, std::uint32_t f) const
  {
    return edgeVertex(a, b, f, value(f, a), value(f, b));
  }
  /// The same with f's values at a and b (as value() gives them) known.
  Vertex edgeVertex(NodeRef a, NodeRef b, std::uint32_t f, double fa, double fb) const
  {
    if (b.n < a.n)
    {
      std::swap(a, b);
      std::swap(fa, fb);
    }
    Vertex v;
    v.count = 2;
    v.node = { a.n, b.n, 0, 0 };
    const double t = fa / (fa - fb);
    v.w = { 1 - t, t, 0, 0 };
    v.x = (1 - t) * position(a) + t * position(b);
    const NodeRef both[2] = { a, b };
    v.key = { simplexCode(both, 2), functionCode(f) };
    return v;
  }

  /// The voxels of row (j, k) of voxels, along x. Most are filled or
  /// missed: that is read from the masks of their corners a column (four
  /// nodes across the row) at a time, each column once for both voxels it
  /// bounds.
  void row(int j, int k, LayerOutput& out, std::vector<std::uint64_t>& columns) const;

  std::atomic<bool> NotFinite{ false }; // a value NaN or infinite
  bool GeneralOnly = false; // every voxel through tetrahedron() (for tests)

private:
  static Scratch& scratch();

  // Which path a voxel takes (CsgExtractor.cxx).
  void voxel(const Int3& base, LayerOutput& out, Scratch& z) const;
  /// Whether clause c has a literal negative at all the corners of each of
  /// the voxels across the faces of the voxel at base with these corners
  /// (those in the grid).
  bool deadAround(const Int3& base, const std::array<std::size_t, 8>& corners, std::size_t c) const;

  // The short paths (CsgShortPaths.cxx).
  void filledVoxelCaps(const Int3& base, const std::array<std::size_t, 8>& corners, LayerOutput& out) const;
  bool singleFunctionVoxel(
    const Int3& base, const std::array<std::size_t, 8>& corners, std::uint32_t f, bool onBoundary, LayerOutput& out) const;

  // The general path (CsgGeneralPath.cxx).
  /// The set in the tetrahedron with these nodes (into r, whose storage
  /// is reused).
  /// (Of the clauses `only` lists, when given: the others must have a
  /// literal negative at the four nodes.)
  struct BrickClauses;
  void relevance(const std::array<std::size_t, 4>& nodes, Relevance& r, const BrickClauses* only = nullptr) const;
  /// The point of a face (three nodes) where f and g are both zero.
  /// (valueAt(f, node): f at a node of the tetrahedron, as value() gives it.)
  template <class ValueAt>
  Vertex faceVertex(std::array<NodeRef, 3> nodes, std::uint32_t f, std::uint32_t g, ValueAt& valueAt) const;
  /// The point of a tetrahedron where f, g and h are all zero.
  template <class ValueAt>
  Vertex tetVertex(const std::array<NodeRef, 4>& nodes, std::uint32_t f, std::uint32_t g, std::uint32_t h, ValueAt& valueAt) const;
  // What an edge of a cell lies on: a face of its tetrahedron (the one
  // opposite corner k), a grid edge (corners i < j), or a function.
  static std::int32_t onFace(int k) { return -(k + 1); }
  static std::int32_t onGridEdge(int i, int j) { return -(10 + 4 * i + j); }
  static bool isFace(std::int64_t s) { return s < 0 && s >= -4; }
  static bool isGridEdge(std::int64_t s) { return s <= -10; }

  /// The nodes of the tetrahedron of the grid's boundary triangle (a, b, c).
  bool boundaryTetrahedron(std::array<std::size_t, 3> t, std::array<std::size_t, 4>& nodes) const;
  /// The grid's boundary triangles with edge (a, b), a < b, other than
  /// `self` (sorted nodes), as the nodes of their tetrahedra.
  std::vector<std::array<std::size_t, 4>> boundaryNeighbours(std::size_t a, std::size_t b, const std::array<std::size_t, 3>& self) const;
  void tetrahedron(const Int3& base, int type, bool onBoundary, LayerOutput& out, Scratch& z) const;
  /// Cuts a cell by function p (cutting function rq) into the parts on
  /// either side (one, when p does not cross it), appended to next.
  /// (valueAt(f, node): f at a node of the tetrahedron, as value() gives it.)
  template <class Add, class Crossing, class ValueAt>
  void split(Cell& cell, std::uint32_t p, std::size_t rq, const Plane& plane, std::vector<Vertex>& pool, Add& addVertex,
    Crossing& crossing, ValueAt& valueAt, std::vector<Cell>& next) const;

  const GridGeometry& Grid;
  const std::vector<CsgFunction>& Values;
  const std::vector<CsgClause>& Clauses;
  /// Per node from Origin (Span of them), Words words: clause c's negative
  /// literals at bits Shift[c] on of word Word[c], Bits[c] its literals.
  UninitializedLargeVector<std::uint64_t> Masks;
  std::size_t Words = 0;
  std::vector<std::size_t> Word;
  std::vector<unsigned> Shift;
  std::vector<std::uint64_t> Bits;
  std::size_t Origin = 0, Span = 0;
  std::size_t Step[3] = { 1, 0, 0 }; // from a node to the next along x, y, z
  double InverseStep[3] = { 1, 0, 0 };
  /// The grid's first node in the values' grid, and that grid's size (CsgLayout).
  int NodeOrigin[3] = { 0, 0, 0 };
  int ValuesSize[3] = { 0, 0, 0 };

  std::array<Eigen::Matrix3d, 6> Inverse;
  std::vector<double> Threshold;

  /// The clauses that can matter in a voxel, by its brick (computeMasks).
  /// A clause is dead in a brick when one of its literals is false at every
  /// node of the brick; in a voxel of that brick it then has a literal
  /// negative at all eight corners, which neither fills the voxel nor keeps
  /// it from being missed: row() reads only the clauses live in the
  /// voxel's brick (none: the voxel is missed). voxel() also passes over a
  /// clause that is dead in the voxels across its faces (deadAround): it
  /// reads the clauses live in the brick or in one next to it (the 26
  /// around it). Without bricks every clause is read everywhere.
  struct BrickClauses
  {
    const std::uint32_t* begin = nullptr;
    const std::uint32_t* end = nullptr;
  };
  BrickClauses liveClauses(const Int3& voxel) const { return clausesIn(LiveStart, LiveClauses, voxel); }
  BrickClauses nearClauses(const Int3& voxel) const { return clausesIn(NearStart, NearClauses, voxel); }
  BrickClauses clausesIn(const std::vector<std::uint32_t>& start, const std::vector<std::uint32_t>& list, const Int3& voxel) const
  {
    if (!Bricked)
      return { AllClauses.data(), AllClauses.data() + AllClauses.size() };
    const std::size_t b = brickOf(voxel);
    return { list.data() + start[b], list.data() + start[b + 1] };
  }
  /// The local index of the brick of a voxel of the grid.
  std::size_t brickOf(const Int3& voxel) const
  {
    std::size_t at[3];
    for (std::size_t a = 0; a < 3; ++a)
      at[a] = static_cast<std::size_t>((NodeOrigin[a] + voxel[a]) / CsgBrickSize - BrickLo[a]);
    return at[0] + static_cast<std::size_t>(BrickCount[0]) * (at[1] + static_cast<std::size_t>(BrickCount[1]) * at[2]);
  }
  bool Bricked = false;
  int BrickLo[3] = { 0, 0, 0 }, BrickCount[3] = { 0, 0, 0 };
  std::vector<std::uint32_t> AllClauses;
  /// Per brick b, its clauses at [Start[b], Start[b + 1]) of the list.
  std::vector<std::uint32_t> LiveStart, LiveClauses, NearStart, NearClauses;
};
}
}
