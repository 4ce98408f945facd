#include "MarchingTetrahedra.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <stdexcept>
#include <type_traits>

namespace geosketch
{
namespace
{
// Voxel corners by bits: x = 1, y = 2, z = 4.
// The six tetrahedra: 0 -> 0+a -> 0+a+b -> 7 for every order (a, b, c) of the axes.
constexpr int Tetrahedra[6][4] = {
  { 0, 1, 3, 7 }, // x, y, z
  { 0, 1, 5, 7 }, // x, z, y
  { 0, 2, 3, 7 }, // y, x, z
  { 0, 2, 6, 7 }, // y, z, x
  { 0, 4, 5, 7 }, // z, x, y
  { 0, 4, 6, 7 }, // z, y, x
};

/// The edge direction index (0..6) of the step from corner a to corner b
/// (b's bits a superset of a's): +x, +y, +z, +x+y, +x+z, +y+z, +x+y+z.
int direction(int a, int b)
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
}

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
    const std::int64_t id = ia * 7 + direction(a, b);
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
        for (const auto& tet : Tetrahedra)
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
// Edge directions 0..6 as corner bits (x = 1, y = 2, z = 4).
constexpr int DirectionBits[7] = { 1, 2, 4, 3, 5, 6, 7 };

/// The 19 edges of a voxel's tetrahedra: every pair of corners a -> b with
/// a's bits a proper subset of b's. Each is the edge of direction d of the
/// node at corner a, in the node row a >> 1 (0: (j, k), 1: (j+1, k),
/// 2: (j, k+1), 3: (j+1, k+1)) at x offset a & 1.
struct LocalEdges
{
  int count = 0;
  int from[19] = {}, to[19] = {};
  int index[8][8] = {};
  LocalEdges()
  {
    for (auto& row : index)
      for (int& e : row)
        e = -1;
    for (int a = 0; a < 8; ++a)
      for (int d = 0; d < 7; ++d)
        if ((a & DirectionBits[d]) == 0)
        {
          const int b = a | DirectionBits[d];
          from[count] = a, to[count] = b;
          index[a][b] = index[b][a] = count++;
        }
  }
};

/// Everything a voxel case (bit c set when corner c is high) needs, with the
/// triangle orientations for one sign of the spacings' product (+1, -1, or 0
/// for a flat grid, where extractSlab's test never swaps).
struct CaseTable
{
  struct Item
  {
    std::uint8_t quad;     // 0: one triangle tri[0]; 1: a quadrilateral
    std::uint8_t edge[4];  // quadrilateral u0d0, u0d1, u1d1, u1d0 (local edges)
    std::uint8_t tri[4][3]; // triangles: single, or diagonal 00-11 (0, 1), else (2, 3)
  };
  struct Case
  {
    std::uint8_t edgeCount = 0, incrementCount = 0, itemCount = 0, triangleCount = 0;
    std::uint8_t edge[19];      // crossed local edges
    std::uint8_t slot[19];      // their counter: node row * 7 + direction
    std::uint8_t plus[19];      // 1 for an edge of the node at x + 1 whose twin at x is crossed
    std::uint8_t increment[14]; // counters advanced past this voxel
    Item item[6];
  };
  Case cases[256];

  explicit CaseTable(int orientation)
  {
    const LocalEdges edges;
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
        c.edge[c.edgeCount] = static_cast<std::uint8_t>(e);
        c.slot[c.edgeCount] = static_cast<std::uint8_t>((a >> 1) * 7 + direction(a, b));
        const int twin = (a & 1) ? edges.index[a & ~1][b & ~1] : -1;
        c.plus[c.edgeCount] = twin >= 0 && high(a & ~1) != high(b & ~1);
        ++c.edgeCount;
        if ((a & 1) == 0)
          c.increment[c.incrementCount++] = static_cast<std::uint8_t>((a >> 1) * 7 + direction(a, b));
      }
      for (const auto& tet : Tetrahedra)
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
        // side. On the unit voxel with middle points the sign is never 0,
        // and a grid's spacings scale it by their product's sign.
        auto oriented = [&](int a, int b, int cc, std::uint8_t out[3])
        {
          const double s = (middle(b) - middle(a)).cross(middle(cc) - middle(a)).dot(towardHigh);
          if (orientation * s < 0)
            std::swap(b, cc);
          out[0] = static_cast<std::uint8_t>(a), out[1] = static_cast<std::uint8_t>(b),
          out[2] = static_cast<std::uint8_t>(cc);
        };
        auto edge = [&](int p, int q) { return edges.index[p][q]; };
        Item& item = c.item[c.itemCount++];
        if (nu == 1 || nd == 1)
        {
          const int lone = nu == 1 ? up[0] : down[0];
          const int* others = nu == 1 ? down : up;
          item.quad = 0;
          oriented(edge(lone, others[0]), edge(lone, others[1]), edge(lone, others[2]), item.tri[0]);
          c.triangleCount += 1;
        }
        else
        {
          const int e00 = edge(up[0], down[0]), e01 = edge(up[0], down[1]);
          const int e11 = edge(up[1], down[1]), e10 = edge(up[1], down[0]);
          item.quad = 1;
          const int q[4] = { e00, e01, e11, e10 };
          for (int k = 0; k < 4; ++k)
            item.edge[k] = static_cast<std::uint8_t>(q[k]);
          oriented(e00, e01, e11, item.tri[0]);
          oriented(e00, e11, e10, item.tri[1]);
          oriented(e01, e11, e10, item.tri[2]);
          oriented(e01, e10, e00, item.tri[3]);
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

/// The edges (node row offset 0..3 as in LocalEdges, direction) whose points
/// the voxel row (j, k) writes: all seven of its own node row, and those of
/// the last node rows in y and z, which no voxel row starts from.
template <typename F>
void forOwnedEdges(const GridGeometry& g, int j, int k, F&& f)
{
  for (int d = 0; d < 7; ++d)
    f(0, d);
  const bool lastY = j + 2 == g.ny, lastZ = k + 2 == g.nz;
  if (lastY)
    for (int d : { 0, 2, 4 }) // x, z, x+z
      f(1, d);
  if (lastZ)
    for (int d : { 0, 1, 3 }) // x, y, x+y
      f(2, d);
  if (lastY && lastZ)
    f(3, 0);
}
}

MarchingTetrahedraExtraction::MarchingTetrahedraExtraction(
  const GridGeometry& grid, const double* values, double iso, const ParallelFor& parallel)
  : Grid(grid)
  , Values(values)
  , Iso(iso)
  , Parallel(parallel)
{
  if (grid.nx < 2 || grid.ny < 2 || grid.nz < 2)
    throw std::invalid_argument("marching tetrahedra: the grid needs at least 2 points along each axis");
  Orientation = sign(grid.spacing.x()) * sign(grid.spacing.y()) * sign(grid.spacing.z());
  const int nx = grid.nx, ny = grid.ny, nz = grid.nz;
  const std::size_t nodeRows = static_cast<std::size_t>(ny) * nz;
  const std::size_t voxelRows = static_cast<std::size_t>(ny - 1) * (nz - 1);
  Side.resize(grid.size());
  XFirst.resize(nodeRows);
  XLast.resize(nodeRows);
  Rows.resize(voxelRows);
  FirstPoint.assign(nodeRows * 7 + 1, 0);
  FirstTriangle.assign(voxelRows + 1, 0);

  // Pass 1: the side of every node, and per node row its first and last
  // crossed x-edge (nx and -1 when none).
  Parallel(nodeRows,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t r = b; r < e; ++r)
      {
        const double* f = Values + r * nx;
        std::uint8_t* s = Side.data() + r * nx;
        for (int i = 0; i < nx; ++i)
          s[i] = f[i] >= Iso;
        int first = 0;
        while (first + 1 < nx && s[first] == s[first + 1])
          ++first;
        if (first + 1 >= nx)
        {
          XFirst[r] = nx, XLast[r] = -1;
          continue;
        }
        int last = nx - 2;
        while (s[last] == s[last + 1])
          --last;
        XFirst[r] = first, XLast[r] = last;
      }
    });

  // Pass 2: per row of voxels, its trimmed range, its triangles, and the
  // crossed edges of the node rows it owns.
  const CaseTable& table = caseTable(Orientation);
  Parallel(voxelRows,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t v = b; v < e; ++v)
      {
        const int j = static_cast<int>(v % (ny - 1)), k = static_cast<int>(v / (ny - 1));
        const std::size_t r0 = j + static_cast<std::size_t>(ny) * k;
        const std::size_t r[4] = { r0, r0 + 1, r0 + ny, r0 + ny + 1 };
        const std::uint8_t* const s[4] = { Side.data() + r[0] * nx, Side.data() + r[1] * nx,
          Side.data() + r[2] * nx, Side.data() + r[3] * nx };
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
        std::int64_t triangles = 0;
        for (int i = row.begin; i < row.end; ++i)
          triangles += table.cases[voxelCase(s, i)].triangleCount;
        FirstTriangle[v] = triangles;
        forOwnedEdges(Grid, j, k,
          [&](int rr, int d)
          {
            const int bits = DirectionBits[d], dx = bits & 1;
            const std::uint8_t* a = s[rr];
            const std::uint8_t* to = s[rr | (bits >> 1)] + dx;
            int count = 0;
            for (int i = row.begin; i <= row.end - dx; ++i)
              count += a[i] != to[i];
            FirstPoint[r[rr] * 7 + d] = count;
          });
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
  const int nx = g.nx, ny = g.ny;
  const std::size_t voxelRows = Rows.size();
  const double iso = Iso;

  // Pass 3: the points of the edges each row of voxels owns, in the order of
  // the counts.
  Parallel(voxelRows,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t v = b; v < e; ++v)
      {
        const Row row = Rows[v];
        if (row.begin >= row.end)
          continue;
        const int j = static_cast<int>(v % (ny - 1)), k = static_cast<int>(v / (ny - 1));
        forOwnedEdges(g, j, k,
          [&](int rr, int d)
          {
            const int bits = DirectionBits[d], dx = bits & 1, dy = (bits >> 1) & 1, dz = bits >> 2;
            const int jj = j + (rr & 1), kk = k + (rr >> 1);
            const std::size_t n0 = static_cast<std::size_t>(nx) * (jj + static_cast<std::size_t>(ny) * kk);
            const std::size_t step = dx + static_cast<std::size_t>(nx) * (dy + static_cast<std::size_t>(ny) * dz);
            const std::uint8_t* s = Side.data() + n0;
            const double* f = Values + n0;
            Real* out = points + 3 * FirstPoint[(n0 / nx) * 7 + d];
            for (int i = row.begin; i <= row.end - dx; ++i)
            {
              if (s[i] == s[i + step])
                continue;
              // As extractSlab's crossing, from the node at the lower corner.
              const double fa = f[i], fb = f[i + step];
              double t = (iso - fa) / (fb - fa);
              t = std::clamp(t, MarchingTetrahedraSnap, 1.0 - MarchingTetrahedraSnap);
              const Point3 pa = g.point(i, jj, kk);
              const Point3 pb = g.point(i + dx, jj + dy, kk + dz);
              const Point3 p = pa + t * (pb - pa);
              out[0] = static_cast<Real>(p.x()), out[1] = static_cast<Real>(p.y()), out[2] = static_cast<Real>(p.z());
              out += 3;
            }
          });
      }
    });

  // Pass 4: the triangles, each row of voxels from its first triangle; the
  // point ids of its edges follow per node row and direction from the first
  // point, counting the crossed edges passed.
  const CaseTable& table = caseTable(Orientation);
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
        const int j = static_cast<int>(v % (ny - 1)), k = static_cast<int>(v / (ny - 1));
        const std::size_t r0 = j + static_cast<std::size_t>(ny) * k;
        const std::size_t r[4] = { r0, r0 + 1, r0 + ny, r0 + ny + 1 };
        const std::uint8_t* const s[4] = { Side.data() + r[0] * nx, Side.data() + r[1] * nx,
          Side.data() + r[2] * nx, Side.data() + r[3] * nx };
        std::int64_t counter[28];
        for (int rr = 0; rr < 4; ++rr)
          for (int d = 0; d < 7; ++d)
            counter[rr * 7 + d] = FirstPoint[r[rr] * 7 + d];
        Index* out = triangles + 3 * FirstTriangle[v];
        for (int i = row.begin; i < row.end; ++i)
        {
          const int code = voxelCase(s, i);
          if (code == 0 || code == 255)
            continue;
          const CaseTable::Case& c = table.cases[code];
          std::int64_t id[19];
          for (int n = 0; n < c.edgeCount; ++n)
            id[c.edge[n]] = counter[c.slot[n]] + c.plus[n];
          for (int n = 0; n < c.itemCount; ++n)
          {
            const CaseTable::Item& item = c.item[n];
            const std::uint8_t* t = item.tri[0];
            if (item.quad)
            {
              const Point3 p00 = point(id[item.edge[0]]), p01 = point(id[item.edge[1]]);
              const Point3 p11 = point(id[item.edge[2]]), p10 = point(id[item.edge[3]]);
              if (!((p00 - p11).squaredNorm() <= (p01 - p10).squaredNorm()))
                t = item.tri[2];
              out[0] = static_cast<Index>(id[t[0]]), out[1] = static_cast<Index>(id[t[1]]),
              out[2] = static_cast<Index>(id[t[2]]);
              t += 3;
              out += 3;
            }
            out[0] = static_cast<Index>(id[t[0]]), out[1] = static_cast<Index>(id[t[1]]),
            out[2] = static_cast<Index>(id[t[2]]);
            out += 3;
          }
          for (int n = 0; n < c.incrementCount; ++n)
            ++counter[c.increment[n]];
        }
      }
    });
}

// long long where std::int64_t is long (LP64), long otherwise.
using OtherInt64 = std::conditional_t<std::is_same_v<std::int64_t, long long>, long, long long>;
template void MarchingTetrahedraExtraction::fill(double*, std::int64_t*) const;
template void MarchingTetrahedraExtraction::fill(float*, std::int64_t*) const;
template void MarchingTetrahedraExtraction::fill(double*, OtherInt64*) const;
template void MarchingTetrahedraExtraction::fill(float*, OtherInt64*) const;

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
