// The general path of csgTetrahedra (CsgExtractor.h): a voxel tetrahedron
// by tetrahedron, where several functions change sign or the set reaches
// the grid's boundary with some function changing sign on its faces.
#include "CsgExtractor.h"
#include "CsgTouchingSheets.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <stdexcept>

namespace geosketch
{
namespace csg
{
/// The set in the tetrahedron with these nodes (into r, whose storage
/// is reused).
void Extractor::relevance(const std::array<std::size_t, 4>& nodes, Relevance& r, const BrickClauses* only) const
{
  r.status = -1;
  r.count = 0;
  r.clauses.clear();
  std::vector<std::pair<std::size_t, std::uint64_t>>& partial = r.partial; // clause, literals changing sign
  partial.clear();
  const BrickClauses all{ AllClauses.data(), AllClauses.data() + AllClauses.size() };
  const BrickClauses& read = only ? *only : all;
  for (const std::uint32_t* at = read.begin; at != read.end; ++at)
  {
    const std::size_t c = *at;
    const std::uint64_t m0 = mask(c, nodes[0]), m1 = mask(c, nodes[1]), m2 = mask(c, nodes[2]), m3 = mask(c, nodes[3]);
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

/// The point of a face (three nodes) where f and g are both zero.
template <class ValueAt>
Vertex Extractor::faceVertex(std::array<NodeRef, 3> nodes, std::uint32_t f, std::uint32_t g, ValueAt& valueAt) const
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
    m(1, i) = valueAt(f, nodes[static_cast<std::size_t>(i)].n);
    m(2, i) = valueAt(g, nodes[static_cast<std::size_t>(i)].n);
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
template <class ValueAt>
Vertex Extractor::tetVertex(const std::array<NodeRef, 4>& nodes, std::uint32_t f, std::uint32_t g, std::uint32_t h, ValueAt& valueAt) const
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
      m(k + 1, i) = valueAt(fn[k], nodes[static_cast<std::size_t>(i)].n);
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

/// The nodes of the tetrahedron of the grid's boundary triangle (a, b, c).
bool Extractor::boundaryTetrahedron(std::array<std::size_t, 3> t, std::array<std::size_t, 4>& nodes) const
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
std::vector<std::array<std::size_t, 4>> Extractor::boundaryNeighbours(std::size_t a, std::size_t b, const std::array<std::size_t, 3>& self) const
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

/// Cuts a cell by function p (cutting function rq) into the parts on
/// either side (one, when p does not cross it), appended to next.
template <class Add, class Crossing, class ValueAt>
void Extractor::split(Cell& cell, std::uint32_t p, std::size_t rq, const Plane& plane, std::vector<Vertex>& pool, Add& addVertex,
  Crossing& crossing, ValueAt& valueAt, std::vector<Cell>& next) const
{
  const std::size_t m = cell.v.size();
  std::array<int, 16> sides{}; // (a cell has at most 16 points)
  bool anyPositive = false, anyNegative = false;
  double sum = 0;
  for (std::size_t i = 0; i < m; ++i)
  {
    // (Its side of p, as sideOf in tetrahedron() finds it, with the value
    // kept for the sum.)
    const Vertex& v = pool[static_cast<std::size_t>(cell.v[i])];
    if (codeHas(v.key.functions, p))
      sides[i] = 0;
    else
    {
      double s = 0;
      for (int k = 0; k < v.count; ++k)
      {
        const double term = v.w[static_cast<std::size_t>(k)] * valueAt(p, v.node[static_cast<std::size_t>(k)]);
        s += term;
        sum += term; // (the cell's sum, term by term)
      }
      sides[i] = s >= 0 ? 1 : -1;
    }
    anyPositive = anyPositive || sides[i] > 0;
    anyNegative = anyNegative || sides[i] < 0;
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

void Extractor::tetrahedron(const Int3& base, int type, bool onBoundary, LayerOutput& out, Scratch& z) const
{
  std::array<Int3, 4> c{};
  std::array<std::size_t, 4> n{};
  for (std::size_t i = 0; i < 4; ++i)
  {
    const int corner = kuhn::Tetrahedra[type][i];
    c[i] = { base[0] + (corner & 1), base[1] + ((corner >> 1) & 1), base[2] + ((corner >> 2) & 1) };
    n[i] = nodeIndex(c[i]);
  }
  std::array<Eigen::Vector3d, 4> capNormal{};
  std::array<bool, 4> cap{};
  const bool anyCap = onBoundary && voxelCaps(base, type, cap, capNormal);
  Relevance& r = z.r;
  Relevance& other = z.other;
  // (The clauses live in the voxel's brick: any other has a literal
  // negative at the corners.)
  const BrickClauses live = liveClauses(base);
  relevance(n, r, &live);
  if (r.status < 0 || (r.status > 0 && !anyCap))
    return;
  const Relevance& R = r;
  std::array<NodeRef, 4> tn{};
  for (std::size_t i = 0; i < 4; ++i)
    tn[i] = { n[i], c[i] };

  // The functions' values at the corners, each read once: every point of
  // the tetrahedron's pool lies on its corners' simplices.
  auto& cornerValues = z.cornerValues;
  cornerValues.clear();
  auto valueAt = [&](std::uint32_t f, std::size_t node) -> double
  {
    std::size_t at = 0;
    while (at < cornerValues.size() && cornerValues[at].first != f)
      ++at;
    if (at == cornerValues.size())
    {
      std::array<double, 4> v{};
      for (std::size_t i = 0; i < 4; ++i)
        v[i] = value(f, tn[i]);
      cornerValues.emplace_back(f, v);
    }
    const std::array<double, 4>& v = cornerValues[at].second;
    for (std::size_t i = 0; i < 4; ++i)
      if (n[i] == node)
        return v[i];
    return value(f, node); // (not a corner: never, but exact still)
  };
  auto sideOf = [&](const Vertex& v, std::uint32_t f) -> int
  {
    // (The side of f at a point: 0 on its zero set, named so, else +-1.)
    if (codeHas(v.key.functions, f))
      return 0;
    double s = 0;
    for (int i = 0; i < v.count; ++i)
      s += v.w[static_cast<std::size_t>(i)] * valueAt(f, v.node[static_cast<std::size_t>(i)]);
    return s >= 0 ? 1 : -1;
  };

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
        return faceVertex(faceNodes(static_cast<int>(-support - 1)), plane.function, p, valueAt);
      return tetVertex(tn, plane.function, static_cast<std::uint32_t>(support), p, valueAt);
    }
    if (isGridEdge(support))
    {
      const int code = static_cast<int>(-support - 10);
      const NodeRef &a = tn[static_cast<std::size_t>(code / 4)], &b = tn[static_cast<std::size_t>(code % 4)];
      return edgeVertex(a, b, p, valueAt(p, a.n), valueAt(p, b.n));
    }
    return faceVertex(faceNodes(plane.face), static_cast<std::uint32_t>(support), p, valueAt);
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
        split(cell, R[rq], rq, plane, pool, addVertex, crossing, valueAt, next);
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
  // The area vector of a cell's polygon: the way its points turn.
  auto turn = [&](const Cell& cell)
  {
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    const std::size_t m = cell.v.size();
    for (std::size_t i = 0; i < m; ++i)
    {
      const Point3& p = pool[static_cast<std::size_t>(cell.v[i])].x;
      const Point3& q = pool[static_cast<std::size_t>(cell.v[(i + 1) % m])].x;
      normal += (p - x0).cross(q - x0);
    }
    return normal;
  };
  // (Each cutting function's values at the corners read once, in the
  // order valueAt keeps them: the cutting set's first.)
  for (std::uint32_t f : R)
    valueAt(f, n[0]);
  auto cornerValuesOf = [&](std::size_t rp) -> const std::array<double, 4>& { return cornerValues[rp].second; };
  auto gradient = [&](std::size_t rp)
  {
    const std::array<double, 4>& v = cornerValuesOf(rp);
    Eigen::Vector3d dv;
    for (int i = 0; i < 3; ++i)
      dv[i] = v[static_cast<std::size_t>(i + 1)] - v[0];
    return Eigen::Vector3d(inverse * dv);
  };

  std::vector<Piece>& pieces = z.pieces;
  pieces.clear();
  for (std::size_t rp = 0; rp < R.size(); ++rp)
  {
    const std::uint32_t pi = R[rp];
    const std::array<double, 4> piAt = cornerValuesOf(rp); // (a copy: the cache grows below)
    // The plane's polygon in the tetrahedron.
    int positive[4], negative[4], np = 0, nn = 0;
    for (int i = 0; i < 4; ++i)
    {
      if (piAt[static_cast<std::size_t>(i)] >= 0)
        positive[np++] = i;
      else
        negative[nn++] = i;
    }
    Cell first;
    auto edgeAt = [&](int i, int j)
    {
      const std::size_t a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
      return static_cast<std::int16_t>(addVertex(edgeVertex(tn[a], tn[b], pi, piAt[a], piAt[b])));
    };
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
    // The way the first polygon turns about the gradient; a piece where the
    // set lies above the plane faces down it.
    const bool againstGradient = turn(first).dot(gradient(rp)) < 0;
    for (Cell& cell : cutByAll(first, plane, rp))
    {
      const bool below = holds(cell, rp, false), above = holds(cell, rp, true);
      if (below != above)
        pieces.push_back({ cell, plane, againstGradient != above });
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
    const bool reversed = turn(first).dot(capNormal[static_cast<std::size_t>(k)]) < 0;
    for (Cell& cell : cutByAll(first, plane, R.size()))
      if (holds(cell, R.size(), false))
        pieces.push_back({ cell, plane, reversed });
  }
  if (pieces.empty())
    return;
  // Where the set may be two wedges touching along a crease, or two
  // corners touching at a point (CsgTouchingSheets.h).
  if (R.size() >= 2)
    markTouchingSuspects(pieces, pool, R.size(), z.creases, out);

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
        std::uint64_t all = ~std::uint64_t(0), any = 0;
        for (std::size_t i = 0; i < 4; ++i)
          if (i != kk)
          {
            const std::uint64_t m = mask(q, n[i]);
            all &= m, any |= m;
          }
        for (std::uint64_t m = any & ~all; m && !more; m &= m - 1)
          more = !R.has(Clauses[q][static_cast<std::size_t>(__builtin_ctzll(m))].function);
      }
      if (!more)
        return acrossFace[kk];
      const int* path = kuhn::Path[type];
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
        const int sa = sideOf(pool[static_cast<std::size_t>(a)], p), sb = sideOf(pool[static_cast<std::size_t>(b)], p);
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
    if (piece.reversed)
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
}
}
