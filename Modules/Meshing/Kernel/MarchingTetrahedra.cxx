#include "MarchingTetrahedra.h"

#include "KuhnTetrahedra.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace geosketch
{
SlabSurface extractSlab(const GridGeometry& g, const double* f, double iso, int k0, int k1)
{
  SlabSurface out;
  const std::int64_t nx = g.nx, ny = g.ny;
  auto index = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return i + nx * (j + ny * k); };
  // Local point of each edge starting in layers k0..k1 (dense: no hashing).
  const std::int64_t first = index(0, 0, k0);
  std::vector<std::int32_t> seen(static_cast<std::size_t>(nx * ny * (k1 - k0 + 1) * 7), -1);
  auto local = [&](std::int64_t id) -> std::int32_t& { return seen[static_cast<std::size_t>(id - first * 7)]; };
  auto crossing = [&](std::int64_t base, const int ci[3], int a, int b, const double fa, const double fb)
  {
    // a is the corner with the lower bits (the edge starts there).
    const std::int64_t ia = base + (a & 1) + nx * (((a >> 1) & 1) + ny * ((a >> 2) & 1));
    const std::int64_t id = ia * 7 + kuhn::direction(a, b);
    if (local(id) < 0)
    {
      double t = (iso - fa) / (fb - fa);
      t = std::clamp(t, MarchingTetrahedraSnap, 1.0 - MarchingTetrahedraSnap);
      const Point3 pa = g.point(ci[0] + (a & 1), ci[1] + ((a >> 1) & 1), ci[2] + ((a >> 2) & 1));
      const Point3 pb = g.point(ci[0] + (b & 1), ci[1] + ((b >> 1) & 1), ci[2] + ((b >> 2) & 1));
      local(id) = static_cast<std::int32_t>(out.points.size());
      out.edges.push_back(id);
      out.points.push_back(pa + t * (pb - pa));
    }
    return id;
  };
  for (int k = k0; k < k1; ++k)
    for (int j = 0; j + 1 < g.ny; ++j)
      for (int i = 0; i + 1 < g.nx; ++i)
      {
        double v[8];
        int high = 0;
        for (int c = 0; c < 8; ++c)
        {
          v[c] = f[index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))];
          high |= (v[c] >= iso) << c;
        }
        if (high == 0 || high == 255)
          continue;
        const std::int64_t base = index(i, j, k);
        const int ci[3] = { i, j, k };
        for (const auto& tet : kuhn::Tetrahedra)
        {
          int up[4], down[4], nu = 0, nd = 0;
          for (int c : tet)
            ((high >> c) & 1 ? up[nu++] : down[nd++]) = c;
          if (nu == 0 || nd == 0)
            continue;
          // Crossed edges, each from the lower-bit corner to the higher one.
          auto edge = [&](int p, int q)
          {
            const int a = std::min(p, q), b = std::max(p, q);
            return crossing(base, ci, a, b, v[a], v[b]);
          };
          Point3 highCentre = Point3::Zero(), lowCentre = Point3::Zero();
          for (int u = 0; u < nu; ++u)
            highCentre += g.point(i + (up[u] & 1), j + ((up[u] >> 1) & 1), k + ((up[u] >> 2) & 1));
          for (int d = 0; d < nd; ++d)
            lowCentre += g.point(i + (down[d] & 1), j + ((down[d] >> 1) & 1), k + ((down[d] >> 2) & 1));
          const Point3 towardHigh = highCentre / nu - lowCentre / nd;
          auto emit = [&](std::int64_t a, std::int64_t b, std::int64_t c)
          {
            const Point3& pa = out.points[static_cast<std::size_t>(local(a))];
            const Point3& pb = out.points[static_cast<std::size_t>(local(b))];
            const Point3& pc = out.points[static_cast<std::size_t>(local(c))];
            std::int64_t la = local(a), lb = local(b), lc = local(c);
            if ((pb - pa).cross(pc - pa).dot(towardHigh) < 0)
              std::swap(lb, lc);
            out.triangles.push_back({ la, lb, lc });
          };
          if (nu == 1 || nd == 1)
          {
            // One corner apart: a triangle on its three edges.
            const int lone = nu == 1 ? up[0] : down[0];
            const int* others = nu == 1 ? down : up;
            emit(edge(lone, others[0]), edge(lone, others[1]), edge(lone, others[2]));
          }
          else
          {
            // Two and two: a quadrilateral u0d0, u0d1, u1d1, u1d0 in cyclic
            // order, split along its shorter diagonal.
            const std::int64_t e00 = edge(up[0], down[0]), e01 = edge(up[0], down[1]);
            const std::int64_t e11 = edge(up[1], down[1]), e10 = edge(up[1], down[0]);
            const Point3& p00 = out.points[static_cast<std::size_t>(local(e00))];
            const Point3& p01 = out.points[static_cast<std::size_t>(local(e01))];
            const Point3& p11 = out.points[static_cast<std::size_t>(local(e11))];
            const Point3& p10 = out.points[static_cast<std::size_t>(local(e10))];
            if ((p00 - p11).squaredNorm() <= (p01 - p10).squaredNorm())
            {
              emit(e00, e01, e11);
              emit(e00, e11, e10);
            }
            else
            {
              emit(e01, e11, e10);
              emit(e01, e10, e00);
            }
          }
        }
      }
  return out;
}

TriangleMesh mergeSlabs(const std::vector<SlabSurface>& slabs)
{
  // One point per edge id: sort (edge, slab, point) and keep the first of
  // each edge; slabs share only the edges of their common layer.
  struct Entry
  {
    std::int64_t edge;
    std::uint32_t slab, point;
  };
  std::vector<Entry> entries;
  std::size_t total = 0;
  for (const auto& s : slabs)
    total += s.points.size();
  entries.reserve(total);
  for (std::size_t s = 0; s < slabs.size(); ++s)
    for (std::size_t p = 0; p < slabs[s].points.size(); ++p)
      entries.push_back({ slabs[s].edges[p], static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(p) });
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b)
    { return a.edge < b.edge || (a.edge == b.edge && a.slab < b.slab); });
  TriangleMesh mesh;
  mesh.points.reserve(total);
  std::vector<std::vector<std::int64_t>> id(slabs.size());
  for (std::size_t s = 0; s < slabs.size(); ++s)
    id[s].assign(slabs[s].points.size(), -1);
  for (std::size_t k = 0; k < entries.size(); ++k)
  {
    const Entry& e = entries[k];
    if (k == 0 || entries[k - 1].edge != e.edge)
      mesh.points.push_back(slabs[e.slab].points[e.point]);
    id[e.slab][e.point] = static_cast<std::int64_t>(mesh.points.size()) - 1;
  }
  // Triangles refer to their slab's points.
  for (std::size_t s = 0; s < slabs.size(); ++s)
    for (const auto& t : slabs[s].triangles)
      mesh.triangles.push_back({ id[s][static_cast<std::size_t>(t[0])], id[s][static_cast<std::size_t>(t[1])],
        id[s][static_cast<std::size_t>(t[2])] });
  return mesh;
}

// ---------------------------------------------------------------------------
// The fast path.
namespace
{
/// The 19 edges of a voxel's tetrahedra (kuhn::Edges: every pair of corners
/// a -> b with a's bits a proper subset of b's). Each is the edge of
/// direction d of the node at corner a, in the node row a >> 1 (0: (j, k),
/// 1: (j+1, k), 2: (j, k+1), 3: (j+1, k+1)) at x offset a & 1; its slot (node
/// row * 7 + direction) names the counter of that row and direction.
struct LocalEdges
{
  int count = 0;
  int from[19] = {}, to[19] = {}, slot[19] = {};
  int index[8][8] = {};
  LocalEdges()
  {
    const kuhn::EdgeTable& edges = kuhn::Edges;
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b)
        index[a][b] = edges.index[a][b];
    for (count = 0; count < kuhn::EdgeCount; ++count)
    {
      const int a = edges.from[count];
      from[count] = a, to[count] = edges.to[count], slot[count] = (a >> 1) * 7 + edges.direction[count];
    }
  }
  /// The edges whose points a voxel writes: those of its corner 0, those of
  /// corners 2, 4, 6 in the last node rows along y and z (no voxel row
  /// starts there), and in the last voxel of a row those of corners 1, 3, 5.
  std::uint32_t owned(bool lastY, bool lastZ, bool lastVoxel) const
  {
    std::uint32_t mask = 0;
    for (int e = 0; e < count; ++e)
    {
      const int a = from[e];
      const bool y = (a & 2) == 0 || lastY, z = (a & 4) == 0 || lastZ, x = (a & 1) == 0 || lastVoxel;
      if (x && y && z)
        mask |= 1u << e;
    }
    return mask;
  }
};

const LocalEdges& localEdges()
{
  static const LocalEdges edges;
  return edges;
}

/// Everything a voxel case (bit c set when corner c is high) needs, with the
/// triangle orientations for one sign of the spacings' product (+1, -1, or 0
/// for a flat grid, where extractSlab's test never swaps).
struct CaseTable
{
  struct Quad
  {
    std::uint8_t edge[4];   // u0d0, u0d1, u1d1, u1d0 (local edges)
    std::uint8_t tri[4][3]; // its triangles: diagonal 00-11 (0, 1), else (2, 3)
  };
  struct Case
  {
    std::uint32_t crossed = 0; // local edges crossed, by bit
    std::uint8_t edgeCount = 0, incrementCount = 0, singleCount = 0, quadCount = 0, triangleCount = 0;
    std::uint8_t edge[19];      // crossed local edges
    std::uint8_t slot[19];      // their counters
    std::uint8_t plus[19];      // 1 for an edge of the node at x + 1 whose twin at x is crossed
    std::uint8_t increment[14]; // counters advanced past this voxel
    std::uint8_t single[6][3];  // the tetrahedra with one corner apart: a triangle each
    Quad quad[6];               // those with two and two: a quadrilateral each
  };
  Case cases[256];

  explicit CaseTable(int orientation)
  {
    const LocalEdges& edges = localEdges();
    auto corner = [](int c) { return Point3(c & 1, (c >> 1) & 1, (c >> 2) & 1); };
    auto middle = [&](int e) { return Point3(0.5 * (corner(edges.from[e]) + corner(edges.to[e]))); };
    for (int code = 0; code < 256; ++code)
    {
      Case& c = cases[code];
      auto high = [&](int corner) { return (code >> corner) & 1; };
      for (int e = 0; e < edges.count; ++e)
      {
        const int a = edges.from[e], b = edges.to[e];
        if (high(a) == high(b))
          continue;
        c.crossed |= 1u << e;
        c.edge[c.edgeCount] = static_cast<std::uint8_t>(e);
        c.slot[c.edgeCount] = static_cast<std::uint8_t>(edges.slot[e]);
        const int twin = (a & 1) ? edges.index[a & ~1][b & ~1] : -1;
        c.plus[c.edgeCount] = twin >= 0 && high(a & ~1) != high(b & ~1);
        ++c.edgeCount;
        if ((a & 1) == 0)
          c.increment[c.incrementCount++] = static_cast<std::uint8_t>(edges.slot[e]);
      }
      for (const auto& tet : kuhn::Tetrahedra)
      {
        int up[4], down[4], nu = 0, nd = 0;
        for (int v : tet)
          (high(v) ? up[nu++] : down[nd++]) = v;
        if (nu == 0 || nd == 0)
          continue;
        Point3 highCentre = Point3::Zero(), lowCentre = Point3::Zero();
        for (int u = 0; u < nu; ++u)
          highCentre += corner(up[u]);
        for (int d = 0; d < nd; ++d)
          lowCentre += corner(down[d]);
        const Point3 towardHigh = highCentre / nu - lowCentre / nd;
        // extractSlab's emit: b and c swap when the normal points to the low
        // side. The plane of the triangle separates the high corners from
        // the low ones wherever its points lie inside their edges, so the
        // sign is that of the unit voxel with middle points (never 0) times
        // the sign of the spacings' product.
        auto oriented = [&](int a, int b, int cc, std::uint8_t out[3])
        {
          const double s = (middle(b) - middle(a)).cross(middle(cc) - middle(a)).dot(towardHigh);
          if (orientation * s < 0)
            std::swap(b, cc);
          out[0] = static_cast<std::uint8_t>(a), out[1] = static_cast<std::uint8_t>(b),
          out[2] = static_cast<std::uint8_t>(cc);
        };
        auto edge = [&](int p, int q) { return edges.index[p][q]; };
        if (nu == 1 || nd == 1)
        {
          const int lone = nu == 1 ? up[0] : down[0];
          const int* others = nu == 1 ? down : up;
          oriented(edge(lone, others[0]), edge(lone, others[1]), edge(lone, others[2]), c.single[c.singleCount++]);
          c.triangleCount += 1;
        }
        else
        {
          const int e00 = edge(up[0], down[0]), e01 = edge(up[0], down[1]);
          const int e11 = edge(up[1], down[1]), e10 = edge(up[1], down[0]);
          Quad& quad = c.quad[c.quadCount++];
          const int q[4] = { e00, e01, e11, e10 };
          for (int k = 0; k < 4; ++k)
            quad.edge[k] = static_cast<std::uint8_t>(q[k]);
          oriented(e00, e01, e11, quad.tri[0]);
          oriented(e00, e11, e10, quad.tri[1]);
          oriented(e01, e11, e10, quad.tri[2]);
          oriented(e01, e10, e00, quad.tri[3]);
          c.triangleCount += 2;
        }
      }
    }
  }
};

const CaseTable& caseTable(int orientation)
{
  static const CaseTable positive(1), negative(-1), flat(0);
  return orientation > 0 ? positive : orientation < 0 ? negative : flat;
}

int sign(double v)
{
  return (v > 0) - (v < 0);
}

/// The case of voxel i of a row: rows[c >> 1] are the node rows' sides.
inline int voxelCase(const std::uint8_t* const rows[4], int i)
{
  return rows[0][i] | rows[0][i + 1] << 1 | rows[1][i] << 2 | rows[1][i + 1] << 3 | rows[2][i] << 4 |
    rows[2][i + 1] << 5 | rows[3][i] << 6 | rows[3][i + 1] << 7;
}

inline std::uint64_t load8(const std::uint8_t* p)
{
  std::uint64_t w;
  std::memcpy(&w, p, sizeof w);
  return w;
}

/// A row of voxels: its indices, its four node rows (as in LocalEdges) and
/// their sides.
struct VoxelRow
{
  int j, k;
  std::size_t r[4];
  const std::uint8_t* s[4];
  VoxelRow(const std::uint8_t* side, int nx, int ny, std::size_t v)
    : j(static_cast<int>(v % (ny - 1)))
    , k(static_cast<int>(v / (ny - 1)))
  {
    r[0] = j + static_cast<std::size_t>(ny) * k, r[1] = r[0] + 1, r[2] = r[0] + ny, r[3] = r[0] + ny + 1;
    for (int n = 0; n < 4; ++n)
      s[n] = side + r[n] * nx;
  }
};

inline void prefetch(const void* p)
{
  __builtin_prefetch(p);
}

/// Byte n is 1 when voxel i + n has corners on both sides (needs i + 9 <= nx).
inline std::uint64_t crossedBlock(const std::uint8_t* const s[4], int i)
{
  const std::uint64_t a0 = load8(s[0] + i), a1 = load8(s[1] + i), a2 = load8(s[2] + i), a3 = load8(s[3] + i);
  const std::uint64_t b0 = load8(s[0] + i + 1), b1 = load8(s[1] + i + 1), b2 = load8(s[2] + i + 1),
                      b3 = load8(s[3] + i + 1);
  return (a0 | a1 | a2 | a3 | b0 | b1 | b2 | b3) & ~(a0 & a1 & a2 & a3 & b0 & b1 & b2 & b3);
}

/// f(i, case) for the voxels of [begin, end) that have corners on both
/// sides, in increasing i. Sides are bytes 0 or 1, so eight voxels at a time
/// are tested with 64-bit words: a byte of (or of the corners) & ~(and of
/// the corners) is 1 exactly for a crossed voxel (little-endian byte order).
template <typename F>
inline void forCrossedVoxels(const std::uint8_t* const s[4], int begin, int end, int nx, F&& f)
{
  static_assert(sizeof(std::uint64_t) == 8, "eight voxels a word");
  int i = begin;
  for (; i < end && i + 9 <= nx; i += 8)
  {
    std::uint64_t mixed = crossedBlock(s, i);
    if (end - i < 8)
      mixed &= (std::uint64_t(1) << (8 * (end - i))) - 1;
    while (mixed)
    {
      const int v = i + (__builtin_ctzll(mixed) >> 3);
      f(v, voxelCase(s, v));
      mixed &= mixed - 1;
    }
  }
  for (; i < end; ++i)
  {
    const int code = voxelCase(s, i);
    if (code != 0 && code != 255)
      f(i, code);
  }
}
}

MarchingTetrahedraExtraction::MarchingTetrahedraExtraction(const ParallelFor& parallel)
  : Parallel(parallel)
{
}

MarchingTetrahedraExtraction::MarchingTetrahedraExtraction(
  const GridGeometry& grid, const double* values, double iso, const ParallelFor& parallel)
  : Parallel(parallel)
{
  extract(grid, values, iso);
}

void MarchingTetrahedraExtraction::extract(const GridGeometry& grid, const double* values, double iso)
{
  if (grid.nx < 2 || grid.ny < 2 || grid.nz < 2)
    throw std::invalid_argument("marching tetrahedra: the grid needs at least 2 points along each axis");
  Grid = grid;
  Values = values;
  Iso = iso;
  Orientation = sign(grid.spacing.x()) * sign(grid.spacing.y()) * sign(grid.spacing.z());
  const int nx = grid.nx, ny = grid.ny, nz = grid.nz;
  const std::size_t nodeRows = static_cast<std::size_t>(ny) * nz;
  const std::size_t voxelRows = static_cast<std::size_t>(ny - 1) * (nz - 1);
  Side.resize(grid.size()); // every byte is written below
  const int n[3] = { nx, ny, nz };
  for (int a = 0; a < 3; ++a)
  {
    Coordinates[a].resize(static_cast<std::size_t>(n[a]));
    for (int i = 0; i < n[a]; ++i)
      Coordinates[a][static_cast<std::size_t>(i)] = grid.origin(a) + i * grid.spacing(a);
  }
  XFirst.resize(nodeRows);
  XLast.resize(nodeRows);
  Rows.resize(voxelRows);
  FirstPoint.assign(nodeRows * 7 + 1, 0);
  FirstTriangle.assign(voxelRows + 1, 0);

  // Pass 1: the side of every node, and per node row its first and last
  // crossed x-edge (nx and -1 when none).
  Parallel(nodeRows,
    [this, nx, iso](std::size_t b, std::size_t e)
    {
      std::uint8_t* const side = Side.data();
      const double* const values = Values;
      int* const xFirst = XFirst.data();
      int* const xLast = XLast.data();
      for (std::size_t r = b; r < e; ++r)
      {
        const double* f = values + r * nx;
        std::uint8_t* s = side + r * nx;
        for (int i = 0; i < nx; ++i)
          s[i] = f[i] >= iso;
        // Crossed x-edge i: s[i] != s[i + 1]; eight at a time.
        int first = 0;
        for (; first + 9 <= nx; first += 8)
          if (const std::uint64_t w = load8(s + first) ^ load8(s + first + 1))
          {
            first += __builtin_ctzll(w) >> 3;
            break;
          }
        if (first + 9 > nx)
          while (first + 1 < nx && s[first] == s[first + 1])
            ++first;
        if (first + 1 >= nx)
        {
          xFirst[r] = nx, xLast[r] = -1;
          continue;
        }
        int last = nx - 2; // there is a crossed edge in [first, last]
        for (; last - 7 >= first; last -= 8)
          if (const std::uint64_t w = load8(s + last - 7) ^ load8(s + last - 6))
          {
            last = last - 7 + ((63 - __builtin_clzll(w)) >> 3);
            break;
          }
        if (last - 7 < first)
          while (s[last] == s[last + 1])
            --last;
        xFirst[r] = first, xLast[r] = last;
      }
    });

  // Pass 2: per row of voxels, its trimmed range, its triangles, and the
  // crossed edges of the node rows it owns.
  const CaseTable& table = caseTable(Orientation);
  const LocalEdges& edges = localEdges();
  Parallel(voxelRows,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t v = b; v < e; ++v)
      {
        const VoxelRow vr(Side.data(), nx, ny, v);
        const int j = vr.j, k = vr.k;
        const std::size_t* const r = vr.r;
        const std::uint8_t* const* const s = vr.s;
        auto same = [&](int i) { return s[0][i] == s[1][i] && s[1][i] == s[2][i] && s[2][i] == s[3][i]; };
        const int first = std::min(std::min(XFirst[r[0]], XFirst[r[1]]), std::min(XFirst[r[2]], XFirst[r[3]]));
        const int last = std::max(std::max(XLast[r[0]], XLast[r[1]]), std::max(XLast[r[2]], XLast[r[3]]));
        Row row;
        if (first > last)
        {
          // No crossed x-edge: each node row is all on one side.
          if (!same(0))
            row.begin = 0, row.end = nx - 1;
        }
        else
        {
          // Beyond the crossed x-edges each node row keeps one side; the
          // voxels there are crossed if the four rows disagree.
          row.begin = first, row.end = last + 1;
          if (row.begin > 0 && !same(row.begin))
            row.begin = 0;
          if (row.end < nx - 1 && !same(row.end))
            row.end = nx - 1;
        }
        Rows[v] = row;
        if (row.begin >= row.end)
          continue;
        const bool lastY = j + 2 == ny, lastZ = k + 2 == nz;
        const std::uint32_t owned = edges.owned(lastY, lastZ, false), ownedLast = edges.owned(lastY, lastZ, true);
        std::int64_t triangles = 0;
        int count[28] = {};
        forCrossedVoxels(s, row.begin, row.end, nx,
          [&](int i, int code)
          {
            const CaseTable::Case& c = table.cases[code];
            triangles += c.triangleCount;
            for (std::uint32_t m = c.crossed & (i + 2 == nx ? ownedLast : owned); m; m &= m - 1)
              ++count[edges.slot[__builtin_ctz(m)]];
          });
        FirstTriangle[v] = triangles;
        // Only the rows and directions this row of voxels owns can count.
        for (int slot = 0; slot < 28; ++slot)
          if (count[slot])
            FirstPoint[r[slot / 7] * 7 + slot % 7] = count[slot];
      }
    });

  // Prefix sums: the first point of every node row and direction, the first
  // triangle of every row of voxels.
  std::int64_t total = 0;
  for (auto& n : FirstPoint)
  {
    const std::int64_t c = n;
    n = total;
    total += c;
  }
  PointCount = total;
  total = 0;
  for (auto& n : FirstTriangle)
  {
    const std::int64_t c = n;
    n = total;
    total += c;
  }
  TriangleCount = total;
}

MarchingTetrahedraExtraction::~MarchingTetrahedraExtraction() = default;

template <typename Real, typename Index>
void MarchingTetrahedraExtraction::fill(Real* points, Index* triangles) const
{
  const GridGeometry& g = Grid;
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const std::size_t voxelRows = Rows.size();
  const double iso = Iso;
  const double* const values = Values;
  const LocalEdges& edges = localEdges();
  const CaseTable& table = caseTable(Orientation);
  // Node index offsets of the corners.
  std::size_t offset[8];
  for (int c = 0; c < 8; ++c)
    offset[c] = (c & 1) + static_cast<std::size_t>(nx) * (((c >> 1) & 1) + static_cast<std::size_t>(ny) * (c >> 2));

  // The grid coordinates along each axis, as GridGeometry::point sums them.
  const double* const x = Coordinates[0].data();
  const double* const y = Coordinates[1].data();
  const double* const z = Coordinates[2].data();

  // Pass 3: the points of the edges each row of voxels owns, each at the
  // next id of its node row and direction.
  Parallel(voxelRows,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t v = b; v < e; ++v)
      {
        const Row row = Rows[v];
        if (row.begin >= row.end)
          continue;
        const VoxelRow vr(Side.data(), nx, ny, v);
        const int j = vr.j, k = vr.k;
        const std::size_t* const r = vr.r;
        const std::uint8_t* const* const s = vr.s;
        const bool lastY = j + 2 == ny, lastZ = k + 2 == nz;
        const std::uint32_t owned = edges.owned(lastY, lastZ, false), ownedLast = edges.owned(lastY, lastZ, true);
        std::int64_t next[28];
        for (int slot = 0; slot < 28; ++slot)
          next[slot] = FirstPoint[r[slot / 7] * 7 + slot % 7];
        const std::size_t rowBase = r[0] * nx;
        // The next row of voxels reads two new node rows of values, most
        // likely near this row's crossings: ask for them while this row
        // works (without it the pass waits on memory).
        const bool ahead = j + 2 < ny;
        const double* const aheadLow = values + (r[1] + 1) * nx;
        const double* const aheadHigh = values + (r[3] + 1) * nx;
        forCrossedVoxels(s, row.begin, row.end, nx,
          [&](int i, int code)
          {
            if (ahead)
            {
              prefetch(aheadLow + i);
              prefetch(aheadHigh + i);
            }
            const std::uint32_t crossed = table.cases[code].crossed;
            for (std::uint32_t m = crossed & (i + 2 == nx ? ownedLast : owned); m; m &= m - 1)
            {
              const int le = __builtin_ctz(m);
              const int a = edges.from[le], bb = edges.to[le];
              // As extractSlab's crossing, from the node at the lower corner.
              const double fa = values[rowBase + i + offset[a]], fb = values[rowBase + i + offset[bb]];
              // std::clamp for a t that is never NaN (fa and fb differ).
              const double t =
                std::max(MarchingTetrahedraSnap, std::min((iso - fa) / (fb - fa), 1.0 - MarchingTetrahedraSnap));
              // GridGeometry::point from the coordinate tables: the same sums.
              const Point3 pa(x[i + (a & 1)], y[j + ((a >> 1) & 1)], z[k + ((a >> 2) & 1)]);
              const Point3 pb(x[i + (bb & 1)], y[j + ((bb >> 1) & 1)], z[k + ((bb >> 2) & 1)]);
              const Point3 p = pa + t * (pb - pa);
              Real* out = points + 3 * next[edges.slot[le]]++;
              out[0] = static_cast<Real>(p.x()), out[1] = static_cast<Real>(p.y()), out[2] = static_cast<Real>(p.z());
            }
          });
      }
    });

  // Pass 4: the triangles, each row of voxels from its first triangle; the
  // point ids of its edges follow per node row and direction from the first
  // point, counting the crossed edges passed.
  auto point = [points](std::int64_t id)
  { return Point3(double(points[3 * id]), double(points[3 * id + 1]), double(points[3 * id + 2])); };
  Parallel(voxelRows,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t v = b; v < e; ++v)
      {
        const Row row = Rows[v];
        if (row.begin >= row.end)
          continue;
        const VoxelRow vr(Side.data(), nx, ny, v);
        const int j = vr.j, k = vr.k;
        const std::size_t* const r = vr.r;
        const std::uint8_t* const* const s = vr.s;
        std::int64_t counter[28];
        for (int slot = 0; slot < 28; ++slot)
          counter[slot] = FirstPoint[r[slot / 7] * 7 + slot % 7];
        Index* out = triangles + 3 * FirstTriangle[v];
        // The points of the next row's new node rows come from memory while
        // this one works.
        if (v + 1 < e)
          for (int n : { 1, 3 })
          {
            const std::size_t rn = VoxelRow(Side.data(), nx, ny, v + 1).r[n];
            const char* from = reinterpret_cast<const char*>(points + 3 * FirstPoint[rn * 7]);
            const char* to = reinterpret_cast<const char*>(points + 3 * FirstPoint[rn * 7 + 7]);
            for (; from < to; from += 64)
              prefetch(from);
          }
        forCrossedVoxels(s, row.begin, row.end, nx,
          [&](int, int code)
          {
            const CaseTable::Case& c = table.cases[code];
            std::int64_t id[19];
            for (int n = 0; n < c.edgeCount; ++n)
              id[c.edge[n]] = counter[c.slot[n]] + c.plus[n];
            for (int n = 0; n < c.singleCount; ++n, out += 3)
            {
              const std::uint8_t* t = c.single[n];
              out[0] = static_cast<Index>(id[t[0]]), out[1] = static_cast<Index>(id[t[1]]),
              out[2] = static_cast<Index>(id[t[2]]);
            }
            for (int n = 0; n < c.quadCount; ++n, out += 6)
            {
              const CaseTable::Quad& quad = c.quad[n];
              const Point3 p00 = point(id[quad.edge[0]]), p01 = point(id[quad.edge[1]]);
              const Point3 p11 = point(id[quad.edge[2]]), p10 = point(id[quad.edge[3]]);
              const std::uint8_t* t = (p00 - p11).squaredNorm() <= (p01 - p10).squaredNorm() ? quad.tri[0] : quad.tri[2];
              out[0] = static_cast<Index>(id[t[0]]), out[1] = static_cast<Index>(id[t[1]]),
              out[2] = static_cast<Index>(id[t[2]]), out[3] = static_cast<Index>(id[t[3]]),
              out[4] = static_cast<Index>(id[t[4]]), out[5] = static_cast<Index>(id[t[5]]);
            }
            for (int n = 0; n < c.incrementCount; ++n)
              ++counter[c.increment[n]];
          });
      }
    });
}

// long long where std::int64_t is long (LP64), long otherwise.
using OtherInt64 = std::conditional_t<std::is_same_v<std::int64_t, long long>, long, long long>;
template void MarchingTetrahedraExtraction::fill(double*, std::int64_t*) const;
template void MarchingTetrahedraExtraction::fill(float*, std::int64_t*) const;
template void MarchingTetrahedraExtraction::fill(double*, OtherInt64*) const;
template void MarchingTetrahedraExtraction::fill(float*, OtherInt64*) const;
template void MarchingTetrahedraExtraction::fill(double*, std::int32_t*) const;
template void MarchingTetrahedraExtraction::fill(float*, std::int32_t*) const;

TriangleMesh marchingTetrahedra(const GridGeometry& grid, const double* values, double iso, const ParallelFor& parallel)
{
  static_assert(sizeof(Point3) == 3 * sizeof(double), "points are stored as x, y, z");
  const MarchingTetrahedraExtraction extraction(grid, values, iso, parallel);
  TriangleMesh mesh;
  mesh.points.resize(static_cast<std::size_t>(extraction.numberOfPoints()));
  mesh.triangles.resize(static_cast<std::size_t>(extraction.numberOfTriangles()));
  extraction.fill(mesh.points.empty() ? nullptr : mesh.points.front().data(),
    mesh.triangles.empty() ? nullptr : mesh.triangles.front().data());
  return mesh;
}

TriangleMesh marchingTetrahedra(const GridGeometry& grid, const double* values, double iso)
{
  return marchingTetrahedra(grid, values, iso, sequentialFor);
}
}
