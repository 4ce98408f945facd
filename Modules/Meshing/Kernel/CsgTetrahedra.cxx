#include "CsgTetrahedra.h"

#include "LargeBuffer.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace geosketch
{
namespace
{
// Voxel corners by bits: x = 1, y = 2, z = 4; the six tetrahedra go from
// corner 0 to corner 7 along the axes in every order (MarchingTetrahedra).
constexpr int Tetrahedra[6][4] = {
  { 0, 1, 3, 7 },
  { 0, 1, 5, 7 },
  { 0, 2, 3, 7 },
  { 0, 2, 6, 7 },
  { 0, 4, 5, 7 },
  { 0, 4, 6, 7 },
};
// The edges of the six tetrahedra, corner pairs i < j with i's bits within
// j's, numbered 0 to 18 by i * 8 + j (-1: not an edge).
constexpr std::array<int, 64> kuhnEdges()
{
  std::array<int, 64> e{};
  int next = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      e[static_cast<std::size_t>(i * 8 + j)] = i < j && (i & j) == i ? next++ : -1;
  return e;
}
constexpr std::array<int, 64> KuhnEdge = kuhnEdges();
// Their paths: corner i + 1 is corner i one step along axis Path[t][i].
constexpr int Path[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };

constexpr std::uint32_t None = CsgSurface::NoFunction;
/// A value within this fraction of its node's largest difference to an
/// axis neighbour is pushed out to it (keeping its side; 0 counts as
/// positive): the interpolant's zero set then keeps that far from the node,
/// and no two named points fall on one place.
constexpr double Keep = 1e-3;
constexpr std::uint64_t Pad = 0x1fffff; // an unused slot of a function code
constexpr std::uint64_t CentreBit = std::uint64_t(1) << 63;

using Int3 = std::array<int, 3>;

/// A grid node: its index and coordinates.
struct NodeRef
{
  std::size_t n = 0;
  Int3 c{};
};

/// A point's name: the simplex of the grid's tetrahedra it lies in (its
/// lowest node and which corners of the voxel there it spans) and the
/// functions that are zero at it.
struct Key
{
  std::uint64_t simplex = 0;
  std::uint64_t functions = 0;
  bool operator==(const Key& o) const { return simplex == o.simplex && functions == o.functions; }
  bool operator<(const Key& o) const { return simplex < o.simplex || (simplex == o.simplex && functions < o.functions); }
};

struct KeyHash
{
  std::size_t operator()(const Key& k) const
  {
    // (A finalizer's mixing: the tables use the low bits.)
    std::uint64_t x = k.simplex * 0x9E3779B97F4A7C15ull ^ (k.functions + 0x632BE59BD9B4E019ull);
    x ^= x >> 33;
    x *= 0xFF51AFD7ED558CCDull;
    x ^= x >> 33;
    x *= 0xC4CEB9FE1A85EC53ull;
    x ^= x >> 33;
    return static_cast<std::size_t>(x);
  }
};

std::uint64_t functionCode(std::uint32_t a, std::uint32_t b = None, std::uint32_t c = None)
{
  std::uint64_t f[3] = { a == None ? Pad : a, b == None ? Pad : b, c == None ? Pad : c };
  std::sort(f, f + 3);
  return (f[0] << 42) | (f[1] << 21) | f[2];
}

bool codeHas(std::uint64_t code, std::uint32_t f)
{
  if (code & CentreBit)
    return false;
  return ((code >> 42) & Pad) == f || ((code >> 21) & Pad) == f || (code & Pad) == f;
}

std::array<std::uint32_t, 3> functionsOf(std::uint64_t code)
{
  if (code & CentreBit)
  {
    const std::uint64_t f = (code >> 24) & Pad;
    return { f == Pad ? None : static_cast<std::uint32_t>(f), None, None };
  }
  std::array<std::uint32_t, 3> f{};
  const std::uint64_t s[3] = { (code >> 42) & Pad, (code >> 21) & Pad, code & Pad };
  for (int i = 0; i < 3; ++i)
    f[static_cast<std::size_t>(i)] = s[i] == Pad ? None : static_cast<std::uint32_t>(s[i]);
  return f;
}

/// A point of the surface as one tetrahedron sees it: its name, place, and
/// the nodes (ascending) with the weights that give any function there.
struct Vertex
{
  Key key;
  Point3 x = Point3::Zero();
  int count = 0;
  std::array<std::size_t, 4> node{};
  std::array<double, 4> w{};
};

/// A convex piece of one function's plane in a tetrahedron: its points in
/// order, what each edge (point i to i + 1) lies on (a face of the
/// tetrahedron: -(k + 1) for the face opposite corner k; or a function),
/// and its side of every other plane of the cutting set (bit r set: where
/// cutting function r is positive).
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
  /// Per clause, the negative literals at each corner (as relevance read them).
  std::vector<std::array<std::uint64_t, 4>> corners;
  const std::uint32_t* begin() const { return functions.data(); }
  const std::uint32_t* end() const { return functions.data() + count; }
  std::size_t size() const { return count; }
  std::uint32_t operator[](std::size_t i) const { return functions[i]; }
  bool has(std::uint32_t f) const { return std::binary_search(begin(), end(), f); }
};

class Extractor
{
public:
  Extractor(const GridGeometry& grid, const std::vector<CsgFunction>& values, const std::vector<CsgClause>& clauses,
    const CsgLayout& layout)
    : Grid(grid)
    , Values(values)
    , Clauses(clauses)
  {
    Origin = layout.origin;
    Step[0] = 1;
    Step[1] = layout.rowStride != 0 ? layout.rowStride : static_cast<std::size_t>(grid.nx);
    Step[2] = layout.layerStride != 0 ? layout.layerStride : Step[1] * static_cast<std::size_t>(grid.ny);
    Span = nodeIndex({ grid.nx - 1, grid.ny - 1, grid.nz - 1 }) + 1 - Origin;
    // Per kind of tetrahedron, the inverse of its edges from corner 0 (the
    // gradient of an interpolant from its corner differences).
    for (int t = 0; t < 6; ++t)
    {
      Eigen::Matrix3d edges;
      for (int i = 0; i < 3; ++i)
      {
        const int corner = Tetrahedra[t][i + 1];
        edges.row(i) = Eigen::Vector3d((corner & 1) * grid.spacing.x(), ((corner >> 1) & 1) * grid.spacing.y(),
          ((corner >> 2) & 1) * grid.spacing.z()).transpose();
      }
      Inverse[static_cast<std::size_t>(t)] = edges.inverse();
    }
  }

  /// A node's index in the functions' values (CsgLayout).
  std::size_t nodeIndex(const Int3& c) const
  {
    return Origin + static_cast<std::size_t>(c[0]) + Step[1] * static_cast<std::size_t>(c[1]) + Step[2] * static_cast<std::size_t>(c[2]);
  }
  Int3 coordsOf(std::size_t n) const
  {
    const std::size_t m = n - Origin, inLayer = m % Step[2];
    return { static_cast<int>(inLayer % Step[1]), static_cast<int>(inLayer / Step[1]), static_cast<int>(m / Step[2]) };
  }
  bool inGrid(const Int3& c) const
  {
    return c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < Grid.nx && c[1] < Grid.ny && c[2] < Grid.nz;
  }
  /// Function f at node n, as sampled.
  double sampled(std::uint32_t f, std::size_t n) const
  {
    const CsgFunction& function = Values[f];
    return function.scale * (function.values[n] - function.shift);
  }
  /// Function f at node n, kept off 0 (Keep).
  double value(std::uint32_t f, std::size_t n) const
  {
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
    const double keep = std::max(Keep * largest, std::numeric_limits<double>::min());
    return std::abs(v) >= keep ? v : v < 0 ? -keep : keep;
  }

  void computeMasks(const ParallelFor& parallel)
  {
    const std::size_t rows = static_cast<std::size_t>(Grid.ny) * static_cast<std::size_t>(Grid.nz);
    const std::size_t nx = static_cast<std::size_t>(Grid.nx);
    auto rowStart = [&](std::size_t row)
    { return nodeIndex({ 0, static_cast<int>(row % static_cast<std::size_t>(Grid.ny)), static_cast<int>(row / static_cast<std::size_t>(Grid.ny)) }); };
    // Per function, a bound on Keep times any node's largest difference to
    // an axis neighbour (Keep times its range): values above it are kept
    // as they are.
    Threshold.assign(Values.size(), 0.0);
    std::vector<char> used(Values.size(), 0);
    for (const CsgClause& clause : Clauses)
      for (const CsgLiteral& l : clause)
        used[l.function] = 1;
    parallel(Values.size(),
      [&](std::size_t begin, std::size_t end)
      {
        for (std::size_t f = begin; f < end; ++f)
        {
          if (!used[f])
            continue;
          if (Values[f].spread >= 0)
          {
            Threshold[f] = std::max(Keep * std::abs(Values[f].scale) * Values[f].spread, std::numeric_limits<double>::min());
            continue;
          }
          double low = std::numeric_limits<double>::infinity(), high = -low;
          bool finite = true;
          for (std::size_t row = 0; row < rows; ++row)
            for (std::size_t p = rowStart(row), end = p + nx; p < end; ++p)
            {
              const double v = sampled(static_cast<std::uint32_t>(f), p);
              low = std::min(low, v), high = std::max(high, v);
              finite = finite && std::isfinite(v);
            }
          Threshold[f] = std::max(Keep * (high - low), std::numeric_limits<double>::min());
          if (!finite)
            NotFinite = true;
        }
      });
    // The clauses' bits packed into words, a clause within one word (most
    // sets fit one word a node: Fig. 14's rocks have 4 clauses of 5).
    Word.resize(Clauses.size());
    Shift.resize(Clauses.size());
    Bits.resize(Clauses.size());
    Words = 0;
    for (std::size_t c = 0, used = 0; c < Clauses.size(); ++c)
    {
      const std::size_t size = Clauses[c].size();
      if (Words == 0 || used + size > 64)
        ++Words, used = 0;
      Word[c] = Words - 1;
      Shift[c] = static_cast<unsigned>(used);
      Bits[c] = size == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << size) - 1;
      used += size;
    }
    Masks.resize(Words * Span); // (every node's words written below)
    parallel(rows,
      [&](std::size_t firstRow, std::size_t lastRow)
      {
        for (std::size_t row = firstRow; row < lastRow; ++row)
        {
          const std::size_t begin = rowStart(row), end = begin + nx;
          for (std::size_t w = 0; w < Words; ++w)
            for (std::size_t p = begin; p < end; ++p)
              Masks[(p - Origin) * Words + w] = 0;
          // (A literal at a time along the row: each function read in order.)
          for (std::size_t c = 0; c < Clauses.size(); ++c)
          {
            std::uint64_t* out = Masks.data() + Word[c];
            const std::size_t stride = Words;
            for (std::size_t l = 0; l < Clauses[c].size(); ++l)
            {
              const CsgFunction& f = Values[Clauses[c][l].function];
              const double* v = f.values;
              const double scale = f.scale, shift = f.shift;
              const std::uint64_t bit = std::uint64_t(1) << (Shift[c] + l);
              if (Clauses[c][l].negated)
                for (std::size_t p = begin; p < end; ++p)
                  out[(p - Origin) * stride] |= scale * (v[p] - shift) >= 0 ? bit : 0;
              else
                for (std::size_t p = begin; p < end; ++p)
                  out[(p - Origin) * stride] |= scale * (v[p] - shift) >= 0 ? 0 : bit;
            }
          }
        }
      });
  }
  /// Clause c's negative literals at a node, as bits by literal.
  std::uint64_t mask(std::size_t c, std::size_t node) const { return (Masks[(node - Origin) * Words + Word[c]] >> Shift[c]) & Bits[c]; }

  /// The set in the tetrahedron with these nodes (into r, whose storage
  /// is reused).
  void relevance(const std::array<std::size_t, 4>& nodes, Relevance& r) const
  {
    r.status = -1;
    r.count = 0;
    r.clauses.clear();
    std::vector<std::pair<std::size_t, std::uint64_t>>& partial = r.partial; // clause, literals changing sign
    partial.clear();
    r.corners.resize(Clauses.size());
    for (std::size_t c = 0; c < Clauses.size(); ++c)
    {
      const std::uint64_t m0 = mask(c, nodes[0]), m1 = mask(c, nodes[1]), m2 = mask(c, nodes[2]), m3 = mask(c, nodes[3]);
      r.corners[c] = { m0, m1, m2, m3 };
      if ((m0 & m1 & m2 & m3) != 0)
        continue; // a literal negative at every corner
      const std::uint64_t any = m0 | m1 | m2 | m3;
      if (any == 0)
      {
        // (Filled: nothing cuts it, whatever the clauses before said.)
        r.status = 1;
        r.count = 0;
        return;
      }
      partial.emplace_back(c, any);
      for (std::uint64_t m = any; m; m &= m - 1)
      {
        const std::uint32_t f = Clauses[c][static_cast<std::size_t>(__builtin_ctzll(m))].function;
        std::uint32_t* at = std::lower_bound(r.functions.data(), r.functions.data() + r.count, f);
        if (at != r.functions.data() + r.count && *at == f)
          continue;
        if (r.count == r.functions.size())
          throw std::invalid_argument("csgTetrahedra: more than 64 functions change sign in one tetrahedron");
        std::move_backward(at, r.functions.data() + r.count, r.functions.data() + r.count + 1);
        *at = f;
        ++r.count;
      }
    }
    if (partial.empty())
      return;
    r.status = 0;
    for (const auto& [c, any] : partial)
    {
      std::array<std::uint64_t, 2> bits{ 0, 0 };
      for (std::uint64_t m = any; m; m &= m - 1)
      {
        const CsgLiteral& l = Clauses[c][static_cast<std::size_t>(__builtin_ctzll(m))];
        const std::uint64_t bit = std::uint64_t(1)
          << (std::lower_bound(r.functions.data(), r.functions.data() + r.count, l.function) - r.functions.data());
        bits[0] |= bit;
        if (l.negated)
          bits[1] |= bit;
      }
      r.clauses.push_back(bits);
    }
  }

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

  /// Which faces of the tetrahedron with corners c lie on the grid's
  /// boundary (face k: the one opposite corner k), with their outward
  /// normals; whether any does.
  bool caps(const std::array<Int3, 4>& c, std::array<bool, 4>& cap, std::array<Eigen::Vector3d, 4>& normal) const
  {
    bool any = false;
    for (int k = 0; k < 4; ++k)
      for (int axis = 0; axis < 3; ++axis)
      {
        const std::size_t a = static_cast<std::size_t>(axis);
        const int size = axis == 0 ? Grid.nx : axis == 1 ? Grid.ny : Grid.nz;
        bool low = true, high = true;
        for (int i = 0; i < 4; ++i)
          if (i != k)
          {
            low = low && c[static_cast<std::size_t>(i)][a] == 0;
            high = high && c[static_cast<std::size_t>(i)][a] == size - 1;
          }
        if (low || high)
        {
          cap[static_cast<std::size_t>(k)] = any = true;
          normal[static_cast<std::size_t>(k)] = Eigen::Vector3d::Unit(axis) * ((low ? -1.0 : 1.0) * (Grid.spacing[axis] < 0 ? -1 : 1));
        }
      }
    return any;
  }

  /// The point of grid edge (a, b) where f is zero.
  Vertex edgeVertex(NodeRef a, NodeRef b, std::uint32_t f) const
  {
    if (b.n < a.n)
      std::swap(a, b);
    Vertex v;
    v.count = 2;
    v.node = { a.n, b.n, 0, 0 };
    const double fa = value(f, a.n), fb = value(f, b.n);
    const double t = fa / (fa - fb);
    v.w = { 1 - t, t, 0, 0 };
    v.x = (1 - t) * position(a) + t * position(b);
    const NodeRef both[2] = { a, b };
    v.key = { simplexCode(both, 2), functionCode(f) };
    return v;
  }

  /// The point of a face (three nodes) where f and g are both zero.
  Vertex faceVertex(std::array<NodeRef, 3> nodes, std::uint32_t f, std::uint32_t g) const
  {
    std::sort(nodes.begin(), nodes.end(), [](const NodeRef& a, const NodeRef& b) { return a.n < b.n; });
    if (g < f)
      std::swap(f, g);
    Vertex v;
    v.count = 3;
    v.node = { nodes[0].n, nodes[1].n, nodes[2].n, 0 };
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
    {
      m(0, i) = 1;
      m(1, i) = value(f, nodes[static_cast<std::size_t>(i)].n);
      m(2, i) = value(g, nodes[static_cast<std::size_t>(i)].n);
    }
    Eigen::Vector3d w = m.partialPivLu().solve(Eigen::Vector3d(1, 0, 0));
    if (!w.allFinite())
      w.setConstant(1.0 / 3);
    v.w = { w[0], w[1], w[2], 0 };
    v.x = w[0] * position(nodes[0]) + w[1] * position(nodes[1]) + w[2] * position(nodes[2]);
    v.key = { simplexCode(nodes.data(), 3), functionCode(f, g) };
    return v;
  }

  /// The point of a tetrahedron where f, g and h are all zero.
  Vertex tetVertex(const std::array<NodeRef, 4>& nodes, std::uint32_t f, std::uint32_t g, std::uint32_t h) const
  {
    std::uint32_t fn[3] = { f, g, h };
    std::sort(fn, fn + 3);
    Vertex v;
    v.count = 4;
    for (std::size_t i = 0; i < 4; ++i)
      v.node[i] = nodes[i].n;
    Eigen::Matrix4d m;
    for (int i = 0; i < 4; ++i)
    {
      m(0, i) = 1;
      for (int k = 0; k < 3; ++k)
        m(k + 1, i) = value(fn[k], nodes[static_cast<std::size_t>(i)].n);
    }
    Eigen::Vector4d w = m.partialPivLu().solve(Eigen::Vector4d(1, 0, 0, 0));
    if (!w.allFinite())
      w.setConstant(0.25);
    v.x = Point3::Zero();
    for (int i = 0; i < 4; ++i)
    {
      v.w[static_cast<std::size_t>(i)] = w[i];
      v.x += w[i] * position(nodes[static_cast<std::size_t>(i)]);
    }
    v.key = { simplexCode(nodes.data(), 4), functionCode(fn[0], fn[1], fn[2]) };
    return v;
  }

  /// The side of f at a point: 0 on its zero set (named so), else +-1.
  int sideAt(const Vertex& v, std::uint32_t f) const
  {
    if (codeHas(v.key.functions, f))
      return 0;
    double s = 0;
    for (int i = 0; i < v.count; ++i)
      s += v.w[static_cast<std::size_t>(i)] * value(f, v.node[static_cast<std::size_t>(i)]);
    return s >= 0 ? 1 : -1;
  }

  /// One layer's points (named, each once) and triangles.
  struct Output
  {
    std::vector<Key> keys;
    std::vector<Point3> points;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<std::uint32_t> function;
    std::vector<std::uint32_t> suspects; // points where the set may pinch (touching wedges or corners)
    std::uint32_t add(const Vertex& v) { return add(v.key, v.x); }
    std::uint32_t add(const Key& key, const Point3& x)
    {
      if (2 * (keys.size() + 1) > Table.size())
        grow();
      std::size_t h = KeyHash()(key) & (Table.size() - 1);
      for (;; h = (h + 1) & (Table.size() - 1))
      {
        const std::uint32_t at = Table[h];
        if (at == Empty)
          break;
        if (keys[at] == key)
          return at;
      }
      Table[h] = static_cast<std::uint32_t>(keys.size());
      keys.push_back(key);
      points.push_back(x);
      return Table[h];
    }
    /// The point named so, or Empty.
    std::uint32_t find(const Key& key) const
    {
      if (Table.empty())
        return Empty;
      for (std::size_t h = KeyHash()(key) & (Table.size() - 1);; h = (h + 1) & (Table.size() - 1))
      {
        const std::uint32_t at = Table[h];
        if (at == Empty || keys[at] == key)
          return at;
      }
    }
    static constexpr std::uint32_t Empty = 0xffffffffu;

  private:
    void grow()
    {
      Table.assign(std::max<std::size_t>(64, 2 * Table.size()), Empty);
      for (std::uint32_t i = 0; i < keys.size(); ++i)
      {
        std::size_t h = KeyHash()(keys[i]) & (Table.size() - 1);
        while (Table[h] != Empty)
          h = (h + 1) & (Table.size() - 1);
        Table[h] = i;
      }
    }
    std::vector<std::uint32_t> Table;
  };

  /// The voxels of row (j, k) of voxels, along x. Most are filled or
  /// missed: that is read from the masks of their corners a column (four
  /// nodes across the row) at a time, each column once for both voxels it
  /// bounds.
  void row(int j, int k, Output& out, std::vector<std::uint64_t>& columns) const
  {
    const std::size_t clauses = Clauses.size();
    columns.resize(4 * Words);
    std::uint64_t* all[2] = { columns.data(), columns.data() + Words };
    std::uint64_t* some[2] = { columns.data() + 2 * Words, columns.data() + 3 * Words };
    auto column = [&](int i, int slot)
    {
      const std::size_t n0 = (nodeIndex({ i, j, k }) - Origin) * Words, n1 = n0 + Step[1] * Words, n2 = n0 + Step[2] * Words,
                        n3 = n2 + Step[1] * Words;
      for (std::size_t w = 0; w < Words; ++w)
      {
        const std::uint64_t* m = Masks.data() + w;
        all[slot][w] = m[n0] & m[n1] & m[n2] & m[n3];
        some[slot][w] = m[n0] | m[n1] | m[n2] | m[n3];
      }
    };
    const bool rowOnBoundary = j == 0 || k == 0 || j + 2 == Grid.ny || k + 2 == Grid.nz;
    Scratch& z = scratch();
    column(0, 0);
    for (int i = 0; i + 1 < Grid.nx; ++i)
    {
      const int here = i & 1, next = here ^ 1;
      column(i + 1, next);
      bool filled = false, missed = true;
      for (std::size_t c = 0; c < clauses && !filled; ++c)
      {
        const std::size_t w = Word[c];
        filled = (((some[here][w] | some[next][w]) >> Shift[c]) & Bits[c]) == 0;
        missed = missed && (((all[here][w] & all[next][w]) >> Shift[c]) & Bits[c]) != 0;
      }
      const bool onBoundary = rowOnBoundary || i == 0 || i + 2 == Grid.nx;
      if ((filled && !onBoundary) || (missed && !filled))
        continue;
      voxel({ i, j, k }, out, z);
    }
  }

private:
  struct Scratch;

public:
  void voxel(const Int3& base, Output& out, Scratch& z) const
  {
    std::array<std::size_t, 8> corners{};
    for (int c = 0; c < 8; ++c)
      corners[static_cast<std::size_t>(c)] = nodeIndex({ base[0] + (c & 1), base[1] + ((c >> 1) & 1), base[2] + ((c >> 2) & 1) });
    const bool onBoundary = base[0] == 0 || base[1] == 0 || base[2] == 0 || base[0] + 2 == Grid.nx ||
      base[1] + 2 == Grid.ny || base[2] + 2 == Grid.nz;
    bool any = false;
    // The one function changing sign here, if only one does (None: none
    // yet; `single` false: more than one, or a voxel on the grid's
    // boundary, where caps are made).
    std::uint32_t only = None;
    bool single = !GeneralOnly;
    // (On the boundary: whether a clause fills the voxel, and whether any
    // literal changes sign between its corners on the grid's faces.)
    bool filled = false, changingOnFaces = false;
    int onFaces = 0; // those corners, as bits
    if (onBoundary)
      for (int i = 0; i < 8; ++i)
        for (int a = 0; a < 3; ++a)
        {
          const int at = base[static_cast<std::size_t>(a)] + ((i >> a) & 1);
          if (at == 0 || at + 1 == (a == 0 ? Grid.nx : a == 1 ? Grid.ny : Grid.nz))
            onFaces |= 1 << i;
        }
    for (std::size_t c = 0; c < Clauses.size(); ++c)
    {
      std::uint64_t all = ~std::uint64_t(0), some = 0, allOnFaces = ~std::uint64_t(0), someOnFaces = 0;
      // (A clause that holds neither here nor in the voxels across this
      // one's faces cuts no tetrahedron here, nor puts points on their
      // faces or, on the boundary, on the caps' edges from across: the
      // boundary's triangles across a cap's edge lie in this voxel or one
      // across its faces.)
      int away = -1; // whether so (-1: not known yet)
      auto awayHere = [&]()
      {
        if (away < 0)
          away = all != 0 && deadAround(base, corners, c);
        return away == 1;
      };
      for (std::size_t i = 0; i < 8; ++i)
      {
        const std::uint64_t m = mask(c, corners[i]);
        all &= m;
        some |= m;
        if ((onFaces >> i) & 1)
        {
          allOnFaces &= m;
          someOnFaces |= m;
        }
      }
      if (some == 0 && !onBoundary)
        return; // filled
      filled = filled || some == 0;
      changingOnFaces = changingOnFaces || ((someOnFaces & ~allOnFaces) != 0 && !awayHere());
      any = any || all == 0;
      if (!single || (some & ~all) == 0 || awayHere())
        continue;
      for (std::uint64_t m = some & ~all; m && single; m &= m - 1)
      {
        const std::uint32_t f = Clauses[c][static_cast<std::size_t>(__builtin_ctzll(m))].function;
        single = only == None || f == only;
        only = f;
      }
    }
    if (!any)
      return; // missed
    if (single && only != None && singleFunctionVoxel(base, corners, only, onBoundary, out))
      return;
    if (filled && !changingOnFaces && !GeneralOnly)
    {
      filledVoxelCaps(base, corners, out);
      return;
    }
    for (int t = 0; t < 6; ++t)
      tetrahedron(base, t, onBoundary, out, z);
  }

  /// A voxel on the grid's boundary that the set fills, with no function
  /// changing sign between its corners on the grid's faces (so none on the
  /// caps' edges, and no point from across them): its faces on the
  /// boundary are caps, two triangles each. The same points and triangles
  /// as tetrahedron() gives.
  void filledVoxelCaps(const Int3& base, const std::array<std::size_t, 8>& corners, Output& out) const
  {
    for (int type = 0; type < 6; ++type)
    {
      std::array<NodeRef, 4> tn{};
      std::array<Int3, 4> c{};
      for (std::size_t i = 0; i < 4; ++i)
      {
        const int corner = Tetrahedra[type][i];
        c[i] = { base[0] + (corner & 1), base[1] + ((corner >> 1) & 1), base[2] + ((corner >> 2) & 1) };
        tn[i] = { corners[static_cast<std::size_t>(corner)], c[i] };
      }
      std::array<Eigen::Vector3d, 4> capNormal{};
      std::array<bool, 4> cap{};
      if (!caps(c, cap, capNormal))
        continue;
      for (int k = 0; k < 4; ++k)
      {
        if (!cap[static_cast<std::size_t>(k)])
          continue;
        std::array<const NodeRef*, 3> o{};
        for (int i = 0, j = 0; i < 4; ++i)
          if (i != k && j < 3)
            o[static_cast<std::size_t>(j++)] = &tn[static_cast<std::size_t>(i)];
        const Point3 x0 = position(tn[0]);
        const Point3 a = position(*o[0]), b = position(*o[1]), d = position(*o[2]);
        const Eigen::Vector3d normal = (a - x0).cross(b - x0) + (b - x0).cross(d - x0) + (d - x0).cross(a - x0);
        if (normal.dot(capNormal[static_cast<std::size_t>(k)]) < 0)
          std::swap(o[0], o[2]);
        std::array<std::uint32_t, 3> ids{};
        for (std::size_t i = 0; i < 3; ++i)
          ids[i] = out.add(nodeVertex(*o[i]));
        out.triangles.push_back(ids);
        out.function.push_back(None);
      }
    }
  }

  /// Whether clause c has a literal negative at all the corners of each of
  /// the voxels across the faces of the voxel at base with these corners
  /// (those in the grid).
  bool deadAround(const Int3& base, const std::array<std::size_t, 8>& corners, std::size_t c) const
  {
    const std::size_t* step = Step;
    const int size[3] = { Grid.nx, Grid.ny, Grid.nz };
    for (int axis = 0; axis < 3; ++axis)
      for (int high = 0; high < 2; ++high)
      {
        if (high ? base[static_cast<std::size_t>(axis)] + 2 >= size[axis] : base[static_cast<std::size_t>(axis)] == 0)
          continue; // (no voxel there)
        std::uint64_t all = ~std::uint64_t(0);
        for (std::size_t i = 0; i < 8; ++i)
          if (((i >> axis) & 1) == static_cast<std::size_t>(high))
          {
            const std::size_t n = corners[i];
            all &= mask(c, n) & mask(c, high ? n + step[axis] : n - step[axis]);
          }
        if (all == 0)
          return false;
      }
    return true;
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
  bool singleFunctionVoxel(const Int3& base, const std::array<std::size_t, 8>& corners, std::uint32_t f, bool onBoundary, Output& out) const
  {
    bool positive = false, negative = false; // the set's sides of f
    for (std::size_t c = 0; c < Clauses.size(); ++c)
    {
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
      fv[i] = value(f, corners[i]);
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
      Crossing& x = crossings[static_cast<std::size_t>(KuhnEdge[e])].c;
      if (!((made >> e) & 1))
      {
        made |= std::uint64_t(1) << e;
        const Vertex v = edgeVertex(node[static_cast<std::size_t>(i)], node[static_cast<std::size_t>(j)], f);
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
      const int* t = Tetrahedra[type];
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
      std::array<Int3, 4> c{};
      for (std::size_t i = 0; i < 4; ++i)
        c[i] = node[static_cast<std::size_t>(t[i])].c;
      std::array<Eigen::Vector3d, 4> capNormal{};
      std::array<bool, 4> cap{};
      if (!caps(c, cap, capNormal))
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

private:
  // What an edge of a cell lies on: a face of its tetrahedron (the one
  // opposite corner k), a grid edge (corners i < j), or a function.
  static std::int32_t onFace(int k) { return -(k + 1); }
  static std::int32_t onGridEdge(int i, int j) { return -(10 + 4 * i + j); }
  static bool isFace(std::int64_t s) { return s < 0 && s >= -4; }
  static bool isGridEdge(std::int64_t s) { return s <= -10; }

  /// The plane a cell lies on: function `function`, or (a cap) face
  /// `face` of the tetrahedron on the grid's boundary.
  struct Plane
  {
    std::uint32_t function = None;
    int face = -1;
  };

  struct Piece
  {
    Cell cell;
    Plane plane;
    Eigen::Vector3d outward;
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
  };
  static Scratch& scratch()
  {
    thread_local Scratch s;
    return s;
  }

  /// The nodes of the tetrahedron of the grid's boundary triangle (a, b, c).
  bool boundaryTetrahedron(std::array<std::size_t, 3> t, std::array<std::size_t, 4>& nodes) const
  {
    std::sort(t.begin(), t.end());
    const Int3 lo = coordsOf(t[0]), hi = coordsOf(t[2]);
    for (int axis = 0; axis < 3; ++axis)
    {
      const std::size_t a = static_cast<std::size_t>(axis);
      if (lo[a] != hi[a] || coordsOf(t[1])[a] != lo[a])
        continue;
      Int3 fourth;
      if (lo[a] == 0)
      {
        fourth = hi;
        ++fourth[a];
      }
      else if (lo[a] == (axis == 0 ? Grid.nx : axis == 1 ? Grid.ny : Grid.nz) - 1)
      {
        fourth = lo;
        --fourth[a];
      }
      else
        continue;
      nodes = { t[0], t[1], t[2], nodeIndex(fourth) };
      return true;
    }
    return false;
  }

  /// The grid's boundary triangles with edge (a, b), a < b, other than
  /// `self` (sorted nodes), as the nodes of their tetrahedra.
  std::vector<std::array<std::size_t, 4>> boundaryNeighbours(std::size_t a, std::size_t b, const std::array<std::size_t, 3>& self) const
  {
    std::vector<std::array<std::size_t, 4>> found;
    const Int3 ca = coordsOf(a), cb = coordsOf(b);
    const int n[3] = { Grid.nx, Grid.ny, Grid.nz };
    for (int axis = 0; axis < 3; ++axis)
    {
      const std::size_t x = static_cast<std::size_t>(axis);
      if (ca[x] != cb[x] || (ca[x] != 0 && ca[x] != n[axis] - 1))
        continue;
      const std::size_t u = (x + 1) % 3, v = (x + 2) % 3;
      const int du = cb[u] - ca[u], dv = cb[v] - ca[v];
      Int3 third[2] = { ca, ca };
      if (du == 1 && dv == 0)
      {
        ++third[0][u], ++third[0][v];
        --third[1][v];
      }
      else if (du == 0 && dv == 1)
      {
        ++third[0][u], ++third[0][v];
        --third[1][u];
      }
      else
      {
        ++third[0][u];
        ++third[1][v];
      }
      for (const Int3& c : third)
      {
        if (!inGrid(c))
          continue;
        std::array<std::size_t, 3> t = { a, b, nodeIndex(c) };
        std::sort(t.begin(), t.end());
        if (t == self)
          continue;
        std::array<std::size_t, 4> nodes{};
        if (boundaryTetrahedron(t, nodes))
          found.push_back(nodes);
      }
    }
    return found;
  }

  void tetrahedron(const Int3& base, int type, bool onBoundary, Output& out, Scratch& z) const
  {
    std::array<Int3, 4> c{};
    std::array<std::size_t, 4> n{};
    for (std::size_t i = 0; i < 4; ++i)
    {
      const int corner = Tetrahedra[type][i];
      c[i] = { base[0] + (corner & 1), base[1] + ((corner >> 1) & 1), base[2] + ((corner >> 2) & 1) };
      n[i] = nodeIndex(c[i]);
    }
    std::array<Eigen::Vector3d, 4> capNormal{};
    std::array<bool, 4> cap{};
    const bool anyCap = onBoundary && caps(c, cap, capNormal);
    Relevance& r = z.r;
    Relevance& other = z.other;
    relevance(n, r);
    if (r.status < 0 || (r.status > 0 && !anyCap))
      return;
    const Relevance& R = r;
    std::array<NodeRef, 4> tn{};
    for (std::size_t i = 0; i < 4; ++i)
      tn[i] = { n[i], c[i] };

    std::vector<Vertex>& pool = z.pool;
    pool.clear();
    auto addVertex = [&](const Vertex& v)
    {
      for (std::size_t i = 0; i < pool.size(); ++i)
        if (pool[i].key == v.key)
          return static_cast<int>(i);
      pool.push_back(v);
      return static_cast<int>(pool.size() - 1);
    };
    auto faceNodes = [&](int opposite)
    {
      std::array<NodeRef, 3> f{};
      int j = 0;
      for (int i = 0; i < 4; ++i)
        if (i != opposite && j < 3)
          f[static_cast<std::size_t>(j++)] = tn[static_cast<std::size_t>(i)];
      return f;
    };
    // The point where function p crosses an edge of a cell.
    auto crossing = [&](std::int64_t support, const Plane& plane, std::uint32_t p)
    {
      if (plane.function != None)
      {
        if (isFace(support))
          return faceVertex(faceNodes(static_cast<int>(-support - 1)), plane.function, p);
        return tetVertex(tn, plane.function, static_cast<std::uint32_t>(support), p);
      }
      if (isGridEdge(support))
      {
        const int code = static_cast<int>(-support - 10);
        return edgeVertex(tn[static_cast<std::size_t>(code / 4)], tn[static_cast<std::size_t>(code % 4)], p);
      }
      return faceVertex(faceNodes(plane.face), static_cast<std::uint32_t>(support), p);
    };
    // (The cells in reused buffers: the result is valid until the next call.)
    std::vector<Cell>& cells = z.cells;
    std::vector<Cell>& next = z.next;
    auto cutByAll = [&](const Cell& first, const Plane& plane, std::size_t skip) -> std::vector<Cell>&
    {
      cells.clear();
      cells.push_back(first);
      for (std::size_t rq = 0; rq < R.size(); ++rq)
      {
        if (rq == skip)
          continue;
        next.clear();
        for (Cell& cell : cells)
          split(cell, R[rq], rq, plane, pool, addVertex, crossing, next);
        cells.swap(next);
      }
      return cells;
    };
    // Whether the set holds in a cell (on the given side of cutting
    // function `own`, if any).
    auto holds = [&](const Cell& cell, std::size_t own, bool positiveSide)
    {
      if (r.status > 0)
        return true;
      std::uint64_t sides = cell.plus;
      if (own < 64)
      {
        const std::uint64_t bit = std::uint64_t(1) << own;
        sides = positiveSide ? sides | bit : sides & ~bit;
      }
      for (const auto& [literals, negated] : r.clauses)
        if (((sides ^ negated) & literals) == literals)
          return true;
      return false;
    };

    // The gradient of each function's interpolant in the tetrahedron.
    const Point3 x0 = position(tn[0]);
    const Eigen::Matrix3d& inverse = Inverse[static_cast<std::size_t>(type)];
    auto gradient = [&](std::uint32_t f)
    {
      Eigen::Vector3d dv;
      for (int i = 0; i < 3; ++i)
        dv[i] = value(f, n[static_cast<std::size_t>(i + 1)]) - value(f, n[0]);
      return Eigen::Vector3d(inverse * dv);
    };

    std::vector<Piece>& pieces = z.pieces;
    pieces.clear();
    for (std::size_t rp = 0; rp < R.size(); ++rp)
    {
      const std::uint32_t pi = R[rp];
      // The plane's polygon in the tetrahedron.
      int positive[4], negative[4], np = 0, nn = 0;
      for (int i = 0; i < 4; ++i)
      {
        if (value(pi, n[static_cast<std::size_t>(i)]) >= 0)
          positive[np++] = i;
        else
          negative[nn++] = i;
      }
      Cell first;
      auto edgeAt = [&](int i, int j) { return static_cast<std::int16_t>(addVertex(edgeVertex(tn[static_cast<std::size_t>(i)], tn[static_cast<std::size_t>(j)], pi))); };
      if (np == 1 || nn == 1)
      {
        const int a = np == 1 ? positive[0] : negative[0];
        int o[3], k = 0;
        for (int i = 0; i < 4; ++i)
          if (i != a)
            o[k++] = i;
        first.v = { edgeAt(a, o[0]), edgeAt(a, o[1]), edgeAt(a, o[2]) };
        first.support = { onFace(o[2]), onFace(o[0]), onFace(o[1]) };
      }
      else
      {
        const int a = positive[0], b = positive[1], c0 = negative[0], d = negative[1];
        first.v = { edgeAt(a, c0), edgeAt(a, d), edgeAt(b, d), edgeAt(b, c0) };
        first.support = { onFace(b), onFace(c0), onFace(a), onFace(d) };
      }
      const Plane plane{ pi, -1 };
      const Eigen::Vector3d g = gradient(pi);
      for (Cell& cell : cutByAll(first, plane, rp))
      {
        const bool below = holds(cell, rp, false), above = holds(cell, rp, true);
        if (below != above)
          pieces.push_back({ cell, plane, above ? Eigen::Vector3d(-g) : g });
      }
    }
    // Caps: the set on the tetrahedron's faces on the grid's boundary.
    for (int k = 0; k < 4; ++k)
    {
      if (!cap[static_cast<std::size_t>(k)])
        continue;
      int o[3], j = 0;
      for (int i = 0; i < 4; ++i)
        if (i != k)
          o[j++] = i;
      Cell first;
      for (int i = 0; i < 3; ++i)
      {
        first.v.push_back(static_cast<std::int16_t>(addVertex(nodeVertex(tn[static_cast<std::size_t>(o[i])]))));
        first.support.push_back(onGridEdge(std::min(o[i], o[(i + 1) % 3]), std::max(o[i], o[(i + 1) % 3])));
      }
      const Plane plane{ None, k };
      for (Cell& cell : cutByAll(first, plane, R.size()))
        if (holds(cell, R.size(), false))
          pieces.push_back({ cell, plane, capNormal[static_cast<std::size_t>(k)] });
    }
    if (pieces.empty())
      return;
    // An edge of more than two pieces: the set is two wedges touching
    // along a crease there (four pieces around it).
    if (R.size() >= 2)
    {
      std::vector<std::array<int, 2>>& creases = z.creases;
      creases.clear();
      for (const Piece& piece : pieces)
        for (std::size_t i = 0; i < piece.cell.v.size(); ++i)
          if (piece.cell.support[i] >= 0)
          {
            const int a = piece.cell.v[i], b = piece.cell.v[(i + 1) % piece.cell.v.size()];
            creases.push_back({ std::min(a, b), std::max(a, b) });
          }
      std::sort(creases.begin(), creases.end());
      for (std::size_t i = 0; i + 2 < creases.size(); ++i)
        if (creases[i] == creases[i + 2])
          for (const int v : creases[i])
            out.suspects.push_back(out.add(pool[static_cast<std::size_t>(v)]));
      // Or two corners of the set touching at a point where three planes
      // cross (all their edges shared by two pieces): such points are
      // looked at too.
      if (R.size() >= 3)
        for (const Piece& piece : pieces)
          for (const std::int16_t v : piece.cell.v)
            if ((pool[static_cast<std::size_t>(v)].key.functions & Pad) != Pad && pool[static_cast<std::size_t>(v)].count == 4)
              out.suspects.push_back(out.add(pool[static_cast<std::size_t>(v)]));
    }

    // The cutting sets of the tetrahedra across each face (and, for caps,
    // of the boundary triangles across each grid edge): their planes cross
    // the pieces' edges there too.
    auto others = [&](const std::array<std::size_t, 4>& m, std::vector<std::uint32_t>& more)
    {
      relevance(m, other);
      if (other.status == 0)
        for (std::uint32_t f : other)
          if (!R.has(f) && std::find(more.begin(), more.end(), f) == more.end())
            more.push_back(f);
    };
    std::array<std::vector<std::uint32_t>, 4>& acrossFace = z.acrossFace;
    std::array<bool, 4> acrossFaceKnown{};
    auto extraOnFace = [&](int k) -> const std::vector<std::uint32_t>&
    {
      const std::size_t kk = static_cast<std::size_t>(k);
      if (!acrossFaceKnown[kk])
      {
        acrossFaceKnown[kk] = true;
        acrossFace[kk].clear();
        // Only a function that changes sign on the face can cross it: none
        // but the cutting set's, and the tetrahedron across has nothing more.
        bool more = false;
        for (std::size_t q = 0; q < Clauses.size() && !more && r.status >= 0; ++q)
        {
          if (q >= r.corners.size())
            break;
          std::uint64_t all = ~std::uint64_t(0), any = 0;
          for (std::size_t i = 0; i < 4; ++i)
            if (i != kk)
              all &= r.corners[q][i], any |= r.corners[q][i];
          for (std::uint64_t m = any & ~all; m && !more; m &= m - 1)
            more = !R.has(Clauses[q][static_cast<std::size_t>(__builtin_ctzll(m))].function);
        }
        if (!more)
          return acrossFace[kk];
        const int* path = Path[type];
        Int3 fourth{};
        switch (k)
        {
          case 0: fourth = c[3]; ++fourth[static_cast<std::size_t>(path[0])]; break;
          case 1: fourth = c[0]; ++fourth[static_cast<std::size_t>(path[1])]; break;
          case 2: fourth = c[1]; ++fourth[static_cast<std::size_t>(path[2])]; break;
          default: fourth = c[0]; --fourth[static_cast<std::size_t>(path[2])]; break;
        }
        if (inGrid(fourth))
        {
          std::array<std::size_t, 4> m = n;
          m[kk] = nodeIndex(fourth);
          others(m, acrossFace[kk]);
        }
      }
      return acrossFace[kk];
    };
    auto extraOnGridEdge = [&](int face, int i, int j, std::vector<std::uint32_t>& more)
    {
      more.clear();
      std::array<std::size_t, 3> self{};
      for (std::size_t q = 0; q < 3; ++q)
        self[q] = faceNodes(face)[q].n;
      std::sort(self.begin(), self.end());
      for (const auto& m : boundaryNeighbours(n[static_cast<std::size_t>(i)], n[static_cast<std::size_t>(j)], self))
        others(m, more);
    };

    for (std::size_t pieceIndex = 0; pieceIndex < pieces.size(); ++pieceIndex)
    {
      Piece& piece = pieces[pieceIndex];
      std::vector<int>& polygon = z.polygon;
      polygon.clear();
      bool inserted = false;
      const std::size_t m = piece.cell.v.size();
      for (std::size_t i = 0; i < m; ++i)
      {
        const int a = piece.cell.v[i], b = piece.cell.v[(i + 1) % m];
        polygon.push_back(a);
        const std::int64_t support = piece.cell.support[i];
        static const std::vector<std::uint32_t> none;
        std::vector<std::uint32_t>& onGrid = z.onGrid;
        const std::vector<std::uint32_t>* more = &none;
        if (piece.plane.function != None && isFace(support))
          more = &extraOnFace(static_cast<int>(-support - 1));
        else if (piece.plane.function == None && isGridEdge(support))
        {
          const int code = static_cast<int>(-support - 10);
          extraOnGridEdge(piece.plane.face, code / 4, code % 4, onGrid);
          more = &onGrid;
        }
        std::vector<std::pair<double, int>>& along = z.along;
        along.clear();
        for (std::uint32_t p : *more)
        {
          const int sa = sideAt(pool[static_cast<std::size_t>(a)], p), sb = sideAt(pool[static_cast<std::size_t>(b)], p);
          if (sa * sb < 0)
          {
            const int x = addVertex(crossing(support, piece.plane, p));
            const Point3& pa = pool[static_cast<std::size_t>(a)].x;
            along.emplace_back((pool[static_cast<std::size_t>(x)].x - pa).dot(pool[static_cast<std::size_t>(b)].x - pa), x);
          }
        }
        std::sort(along.begin(), along.end());
        for (const auto& [t, x] : along)
        {
          polygon.push_back(x);
          inserted = true;
        }
      }
      Eigen::Vector3d normal = Eigen::Vector3d::Zero();
      for (std::size_t i = 0; i < polygon.size(); ++i)
      {
        const Point3& p = pool[static_cast<std::size_t>(polygon[i])].x;
        const Point3& q = pool[static_cast<std::size_t>(polygon[(i + 1) % polygon.size()])].x;
        normal += (p - x0).cross(q - x0);
      }
      if (normal.dot(piece.outward) < 0)
        std::reverse(polygon.begin(), polygon.end());
      const std::uint32_t function = piece.plane.function;
      std::vector<std::uint32_t>& ids = z.ids;
      ids.clear();
      ids.reserve(polygon.size());
      for (int v : polygon)
        ids.push_back(out.add(pool[static_cast<std::size_t>(v)]));
      if (!inserted)
      {
        for (std::size_t i = 1; i + 1 < ids.size(); ++i)
        {
          out.triangles.push_back({ ids[0], ids[i], ids[i + 1] });
          out.function.push_back(function);
        }
        continue;
      }
      // Fanned from its centre (its edges hold points in line).
      Vertex centre;
      std::uint64_t simplex = simplexCode(tn.data(), 4);
      if (function == None)
        simplex = simplexCode(faceNodes(piece.plane.face).data(), 3);
      centre.key = { simplex,
        CentreBit | (static_cast<std::uint64_t>(function == None ? Pad : function) << 24) | static_cast<std::uint64_t>(pieceIndex) };
      for (int v : polygon)
        centre.x += pool[static_cast<std::size_t>(v)].x;
      centre.x /= static_cast<double>(polygon.size());
      const std::uint32_t middle = out.add(centre);
      for (std::size_t i = 0; i < ids.size(); ++i)
      {
        out.triangles.push_back({ middle, ids[i], ids[(i + 1) % ids.size()] });
        out.function.push_back(function);
      }
    }
  }

  /// Cuts a cell by function p (cutting function rq) into the parts on
  /// either side (one, when p does not cross it), appended to next.
  template <class Add, class Crossing>
  void split(Cell& cell, std::uint32_t p, std::size_t rq, const Plane& plane, std::vector<Vertex>& pool, Add& addVertex,
    Crossing& crossing, std::vector<Cell>& next) const
  {
    const std::size_t m = cell.v.size();
    std::array<int, 16> sides{}; // (a cell has at most 16 points)
    bool anyPositive = false, anyNegative = false;
    double sum = 0;
    for (std::size_t i = 0; i < m; ++i)
    {
      const Vertex& v = pool[static_cast<std::size_t>(cell.v[i])];
      sides[i] = sideAt(v, p);
      anyPositive = anyPositive || sides[i] > 0;
      anyNegative = anyNegative || sides[i] < 0;
      if (!codeHas(v.key.functions, p))
        for (int k = 0; k < v.count; ++k)
          sum += v.w[static_cast<std::size_t>(k)] * value(p, v.node[static_cast<std::size_t>(k)]);
    }
    const std::uint64_t bit = std::uint64_t(1) << rq;
    if (!anyNegative || !anyPositive)
    {
      if (anyPositive || (!anyNegative && sum >= 0))
        cell.plus |= bit;
      next.push_back(std::move(cell));
      return;
    }
    // The places on the line (crossings and points on it): a convex piece
    // has two; more means the signs are not those of a line (rounding), and
    // the piece is kept whole on the side of most of it.
    int onLine = 0;
    for (std::size_t i = 0; i < m; ++i)
    {
      const int s = sides[i], t = sides[(i + 1) % m];
      if (s == 0 || s * t < 0)
        ++onLine;
    }
    if (onLine != 2)
    {
      if (sum >= 0)
        cell.plus |= bit;
      next.push_back(std::move(cell));
      return;
    }
    Cell parts[2]; // negative, positive
    parts[1].plus = cell.plus | bit;
    parts[0].plus = cell.plus;
    for (int which = 0; which < 2; ++which)
    {
      const int want = which == 1 ? 1 : -1;
      Cell& part = parts[which];
      for (std::size_t i = 0; i < m; ++i)
      {
        const std::size_t j = (i + 1) % m;
        const int s = sides[i] * want, t = sides[j] * want;
        if (s >= 0)
        {
          part.v.push_back(cell.v[i]);
          part.support.push_back(s > 0 || t >= 0 ? cell.support[i] : static_cast<std::int32_t>(p));
        }
        if (s * t < 0)
        {
          part.v.push_back(static_cast<std::int16_t>(addVertex(crossing(cell.support[i], plane, p))));
          // Leaving the side: along p; entering it: along the edge.
          part.support.push_back(s > 0 ? static_cast<std::int32_t>(p) : cell.support[i]);
        }
      }
      if (part.v.size() >= 3)
        next.push_back(std::move(part));
    }
  }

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

public:
  std::atomic<bool> NotFinite{ false }; // a value NaN or infinite
  bool GeneralOnly = false; // every voxel through tetrahedron() (for tests)

private:
  std::array<Eigen::Matrix3d, 6> Inverse;
  std::vector<double> Threshold;
};
}

namespace
{
/// Where the set is two wedges touching along a crease, four triangles
/// share each of its edges; where two corners touch at a point, its
/// triangles make two fans. At each suspect point its triangles are joined
/// into fans through the edges they share (of four around an edge, each
/// wedge's pair: the two with the wedge between them, around the edge),
/// and every fan but the first gets a copy of the point: each wedge or
/// corner has its own points there. (Each end of a crease decides alike,
/// so the crease's points part consistently.)
void separateTouchingSheets(CsgSurface& surface, std::vector<std::int64_t> suspects)
{
  auto& mesh = surface.mesh;
  std::sort(suspects.begin(), suspects.end());
  suspects.erase(std::unique(suspects.begin(), suspects.end()), suspects.end());
  // The triangles around each suspect.
  std::vector<std::vector<std::size_t>> around(suspects.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::int64_t v : mesh.triangles[t])
    {
      const auto at = std::lower_bound(suspects.begin(), suspects.end(), v);
      if (at != suspects.end() && *at == v)
        around[static_cast<std::size_t>(at - suspects.begin())].push_back(t);
    }
  auto third = [&](std::size_t t, std::int64_t a, std::int64_t b)
  {
    for (std::int64_t v : mesh.triangles[t])
      if (v != a && v != b)
        return mesh.points[static_cast<std::size_t>(v)];
    return mesh.points[static_cast<std::size_t>(a)];
  };
  for (std::size_t s = 0; s < suspects.size(); ++s)
  {
    const std::int64_t p = suspects[s];
    const std::vector<std::size_t>& ts = around[s];
    std::vector<std::size_t> parent(ts.size());
    for (std::size_t i = 0; i < parent.size(); ++i)
      parent[i] = i;
    auto find = [&](std::size_t x)
    {
      while (parent[x] != x)
        x = parent[x] = parent[parent[x]];
      return x;
    };
    auto join = [&](std::size_t a, std::size_t b) { parent[find(a)] = find(b); };
    // The triangles by the other end of each of their edges at p (now: a
    // copy made at another suspect already shows).
    std::vector<std::pair<std::int64_t, std::size_t>> ends;
    for (std::size_t i = 0; i < ts.size(); ++i)
      for (std::int64_t v : mesh.triangles[ts[i]])
        if (v != p)
          ends.emplace_back(v, i);
    std::sort(ends.begin(), ends.end());
    for (std::size_t i = 0; i < ends.size();)
    {
      std::size_t j = i;
      while (j < ends.size() && ends[j].first == ends[i].first)
        ++j;
      const std::int64_t q = ends[i].first;
      if (j - i == 2)
        join(ends[i].second, ends[i + 1].second);
      else if (j - i == 4)
      {
        // Around the edge in angle; each triangle's outward normal points
        // away from its wedge, so the turn from the first into the set
        // tells which neighbours are paired.
        const std::int64_t a = std::min(p, q), b = std::max(p, q);
        const Point3 pa = mesh.points[static_cast<std::size_t>(a)];
        const Eigen::Vector3d axis = (mesh.points[static_cast<std::size_t>(b)] - pa).normalized();
        const Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
        std::array<std::pair<double, std::size_t>, 4> order;
        for (std::size_t k = 0; k < 4; ++k)
        {
          const Eigen::Vector3d w = third(ts[ends[i + k].second], a, b) - pa;
          order[k] = { std::atan2(w.dot(e2), w.dot(e1)), ends[i + k].second };
        }
        std::sort(order.begin(), order.end());
        const auto& t0 = mesh.triangles[ts[order[0].second]];
        const Eigen::Vector3d normal = (mesh.points[static_cast<std::size_t>(t0[1])] - mesh.points[static_cast<std::size_t>(t0[0])])
                                         .cross(mesh.points[static_cast<std::size_t>(t0[2])] - mesh.points[static_cast<std::size_t>(t0[0])]);
        const Eigen::Vector3d w = third(ts[order[0].second], a, b) - pa;
        const Eigen::Vector3d forward = axis.cross(w - axis * axis.dot(w));
        const std::size_t first = forward.dot(normal) < 0 ? 0 : 1;
        join(order[first].second, order[first + 1].second);
        join(order[(first + 2) % 4].second, order[(first + 3) % 4].second);
      }
      i = j;
    }
    // A copy of p for every fan but the first.
    std::vector<std::int64_t> copyOf(ts.size(), -1);
    const std::size_t firstFan = ts.empty() ? 0 : find(0);
    for (std::size_t i = 0; i < ts.size(); ++i)
    {
      const std::size_t fan = find(i);
      if (fan == firstFan)
        continue;
      if (copyOf[fan] < 0)
      {
        copyOf[fan] = static_cast<std::int64_t>(mesh.points.size());
        const Point3 x = mesh.points[static_cast<std::size_t>(p)];
        mesh.points.push_back(x);
        const auto f = surface.pointFunctions[static_cast<std::size_t>(p)];
        surface.pointFunctions.push_back(f);
      }
      for (std::int64_t& v : mesh.triangles[ts[i]])
        if (v == p)
          v = copyOf[fan];
    }
  }
}

}

CsgSurface csgTetrahedra(const GridGeometry& grid, const std::vector<const double*>& values,
  const std::vector<CsgClause>& clauses, const ParallelFor& parallel, CsgPath path)
{
  std::vector<CsgFunction> functions;
  for (const double* v : values)
    functions.push_back({ v, 1.0, 0.0 });
  return csgTetrahedra(grid, functions, clauses, parallel, path);
}

CsgSurface csgTetrahedra(const GridGeometry& grid, const std::vector<CsgFunction>& values,
  const std::vector<CsgClause>& clauses, const ParallelFor& parallel, CsgPath path, const CsgLayout& layout)
{
  if (grid.nx >= 1 && grid.ny >= 1 && ((layout.rowStride != 0 && layout.rowStride < static_cast<std::size_t>(grid.nx)) ||
        (layout.layerStride != 0 &&
          layout.layerStride < (layout.rowStride != 0 ? layout.rowStride : static_cast<std::size_t>(grid.nx)) * static_cast<std::size_t>(grid.ny))))
    throw std::invalid_argument("csgTetrahedra: a layout whose rows or layers overlap");
  for (const CsgClause& clause : clauses)
  {
    if (clause.size() > 64)
      throw std::invalid_argument("csgTetrahedra: a clause of more than 64 literals");
    for (const CsgLiteral& l : clause)
      if (l.function >= values.size() || values[l.function].values == nullptr)
        throw std::invalid_argument("csgTetrahedra: function " + std::to_string(l.function) + " has no values");
  }
  if (values.size() >= Pad)
    throw std::invalid_argument("csgTetrahedra: too many functions");
  CsgSurface surface;
  if (grid.nx < 2 || grid.ny < 2 || grid.nz < 2 || clauses.empty())
    return surface;

  // A clause with a function and its negation holds only on its zero set
  // (no volume): left out.
  std::vector<CsgClause> kept;
  for (const CsgClause& clause : clauses)
  {
    bool contradicts = false;
    for (const CsgLiteral& a : clause)
      for (const CsgLiteral& b : clause)
        contradicts = contradicts || (a.function == b.function && a.negated != b.negated);
    if (!contradicts)
      kept.push_back(clause);
  }
  if (kept.empty())
    return surface;
  Extractor extractor(grid, values, kept, layout);
  extractor.GeneralOnly = path == CsgPath::GeneralOnly;
  extractor.computeMasks(parallel);
  if (extractor.NotFinite)
    throw std::invalid_argument("csgTetrahedra: a function has a value that is not finite");

  // One layer of voxels per item: the order of the output does not depend
  // on the threads.
  const std::size_t layers = static_cast<std::size_t>(grid.nz - 1);
  std::vector<Extractor::Output> outputs(layers);
  parallel(layers,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::uint64_t> columns;
      for (std::size_t k = begin; k < end; ++k)
        for (int j = 0; j + 1 < grid.ny; ++j)
          extractor.row(j, static_cast<int>(k), outputs[k], columns);
    });

  // Points named alike are one. A layer shares only the points on the
  // plane of nodes below it with the layer below (every other point's
  // simplex reaches into the layer), and its own points are numbered after
  // the layers before it, in the order it made them.
  std::vector<std::vector<std::int64_t>> id(layers);
  std::vector<std::size_t> fresh(layers + 1, 0);
  parallel(layers,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
      {
        const Extractor::Output& out = outputs[k];
        id[k].assign(out.keys.size(), -1);
        for (std::size_t i = 0; i < out.keys.size(); ++i)
        {
          const Key& key = out.keys[i];
          const std::uint64_t corners = key.simplex & 0xff;
          const bool onLowerPlane = (corners & 0xf0) == 0 && (key.functions & CentreBit) == 0 &&
            static_cast<std::size_t>(extractor.coordsOf(key.simplex >> 8)[2]) == k;
          if (k > 0 && onLowerPlane)
          {
            const std::uint32_t below = outputs[k - 1].find(key);
            if (below != Extractor::Output::Empty)
            {
              id[k][i] = -2 - static_cast<std::int64_t>(below); // the layer below's point
              continue;
            }
          }
          id[k][i] = static_cast<std::int64_t>(fresh[k + 1]++);
        }
      }
    });
  for (std::size_t k = 0; k < layers; ++k)
    fresh[k + 1] += fresh[k];
  surface.mesh.points.resize(fresh[layers]);
  surface.pointFunctions.resize(fresh[layers]);
  parallel(layers,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
        for (std::size_t i = 0; i < outputs[k].keys.size(); ++i)
          if (id[k][i] >= 0)
          {
            const std::size_t at = fresh[k] + static_cast<std::size_t>(id[k][i]);
            surface.mesh.points[at] = outputs[k].points[i];
            surface.pointFunctions[at] = functionsOf(outputs[k].keys[i].functions);
          }
    });
  // (A point shared with the layer below is that layer's own: not on its
  // own lower plane.)
  auto globalId = [&](std::size_t k, std::uint32_t i)
  {
    const std::int64_t v = id[k][i];
    if (v >= 0)
      return static_cast<std::int64_t>(fresh[k]) + v;
    return static_cast<std::int64_t>(fresh[k - 1]) + id[k - 1][static_cast<std::size_t>(-2 - v)];
  };
  std::vector<std::size_t> firstTriangle(layers + 1, 0);
  for (std::size_t k = 0; k < layers; ++k)
    firstTriangle[k + 1] = firstTriangle[k] + outputs[k].triangles.size();
  surface.mesh.triangles.resize(firstTriangle[layers]);
  surface.function.resize(firstTriangle[layers]);
  parallel(layers,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
        for (std::size_t t = 0; t < outputs[k].triangles.size(); ++t)
        {
          const auto& tri = outputs[k].triangles[t];
          surface.mesh.triangles[firstTriangle[k] + t] = { globalId(k, tri[0]), globalId(k, tri[1]), globalId(k, tri[2]) };
          surface.function[firstTriangle[k] + t] = outputs[k].function[t];
        }
    });
  std::vector<std::int64_t> suspects;
  for (std::size_t k = 0; k < layers; ++k)
    for (std::uint32_t i : outputs[k].suspects)
      suspects.push_back(globalId(k, i));
  if (!suspects.empty())
    separateTouchingSheets(surface, suspects);
  return surface;
}
}
