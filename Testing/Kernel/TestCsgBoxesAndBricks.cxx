// Functions given over a box, and bricks of least and greatest values
// (CsgFunction::boxed, CsgFunction::bricks), give csgTetrahedra exactly the
// surfaces of the same functions given densely and evaluated everywhere:
// the same points, triangles and functions in the same order, on both
// paths. The functions are random smooth ones, planes with exact zeros at
// nodes, nearly coinciding ones, coarsely rounded ones (many equal values)
// and shifted copies of one array (rocks' iso-values of one series),
// stored over a random box and tilted; the grid extracted is a random
// box of the values' grid (a layout with a non-zero origin). The dense
// arrays compared with are built here as the contract says (the box's
// nearest node, then the tilt), the bricks as FunctionClasses.cxx makes
// them (least and greatest over each brick's nodes within the box).
//
// And bricks do skip work: a clause with a literal false throughout the
// bricks around a node has all its literals set false there without being
// evaluated (a literal true there reads false), only there, with the tilt
// taken into account, and never where the literal's function reaches 0.
// With a scale far from 1 the margin for rounding scales with it.
#include "CsgTetrahedra.h"

#include "CsgExtractor.h" // (the extractor's masks: what was evaluated)
#include "ThreadedFor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>

using namespace geosketch;
using geosketch::testing::threadedFor;

namespace
{
using Int3 = std::array<int, 3>;

/// One array of samples on the values' grid, stored over a box and as the
/// dense array it stands for, with the bricks of either.
struct Samples
{
  Int3 size{}; // the values' grid
  Int3 lo{}, hi{};
  std::vector<double> box; // the box's nodes, x fastest
  std::array<double, 3> tilt{ { 0, 0, 0 } }, step{ { 0, 0, 0 } };
  std::vector<double> dense; // every node of the values' grid: the box's nearest node, then the tilt
  // Bricks of the box (the tilt not included) and of the dense array.
  std::vector<double> boxLeast, boxGreatest, denseLeast, denseGreatest;
  Int3 boxBrickLo{}, boxBrickHi{}, denseBrickLo{}, denseBrickHi{};

  std::size_t index(int i, int j, int k) const
  {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(size[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(size[1]) * static_cast<std::size_t>(k));
  }
  bool tilted() const { return tilt[0] != 0 || tilt[1] != 0 || tilt[2] != 0; }
};

/// The least and greatest value per brick meeting the box lo..hi of a
/// grid of `size` nodes (values: the box's, x fastest), over the brick's
/// nodes within the box: as FunctionClasses.cxx makes them.
void bricksOf(const std::vector<double>& values, const Int3& lo, const Int3& hi, const Int3& size, std::vector<double>& least,
  std::vector<double>& greatest, Int3& brickLo, Int3& brickHi)
{
  const int B = CsgBrickSize;
  for (std::size_t a = 0; a < 3; ++a)
  {
    brickLo[a] = std::max(0, (lo[a] - 1) / B);
    brickHi[a] = std::max(brickLo[a], std::min(hi[a], size[a] - 2) / B);
  }
  const int nx = hi[0] - lo[0] + 1, ny = hi[1] - lo[1] + 1;
  least.clear();
  greatest.clear();
  for (int bz = brickLo[2]; bz <= brickHi[2]; ++bz)
    for (int by = brickLo[1]; by <= brickHi[1]; ++by)
      for (int bx = brickLo[0]; bx <= brickHi[0]; ++bx)
      {
        const int index[3] = { bx, by, bz };
        int from[3], to[3];
        for (std::size_t a = 0; a < 3; ++a)
        {
          from[a] = std::clamp(B * index[a], lo[a], hi[a]) - lo[a];
          to[a] = std::clamp(B * index[a] + B, lo[a], hi[a]) - lo[a];
        }
        double low = std::numeric_limits<double>::infinity(), high = -low;
        for (int k = from[2]; k <= to[2]; ++k)
          for (int j = from[1]; j <= to[1]; ++j)
            for (int i = from[0]; i <= to[0]; ++i)
            {
              const double v = values[static_cast<std::size_t>(i + nx * (j + ny * k))];
              low = std::min(low, v);
              high = std::max(high, v);
            }
        least.push_back(low);
        greatest.push_back(high);
      }
}

/// Stores `raw` (on the whole values' grid) over the box lo..hi with this
/// tilt, and builds the dense array that stands for (CsgFunction::boxed:
/// the box's nearest node, then the tilt, in the contract's order) and
/// both sets of bricks.
Samples store(const std::vector<double>& raw, const Int3& size, const Int3& lo, const Int3& hi, const std::array<double, 3>& tilt,
  const std::array<double, 3>& step)
{
  Samples s;
  s.size = size;
  s.lo = lo, s.hi = hi;
  s.tilt = tilt, s.step = step;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i)
        s.box.push_back(raw[s.index(i, j, k)]);
  const int nx = hi[0] - lo[0] + 1, ny = hi[1] - lo[1] + 1;
  s.dense.resize(raw.size());
  for (int k = 0; k < size[2]; ++k)
    for (int j = 0; j < size[1]; ++j)
      for (int i = 0; i < size[0]; ++i)
      {
        const int q[3] = { std::clamp(i, lo[0], hi[0]) - lo[0], std::clamp(j, lo[1], hi[1]) - lo[1], std::clamp(k, lo[2], hi[2]) - lo[2] };
        double v = s.box[static_cast<std::size_t>(q[0] + nx * (q[1] + ny * q[2]))];
        if (s.tilted())
          v += (tilt[1] * (j * step[1] - 1.0) + tilt[2] * (k * step[2] - 1.0)) + tilt[0] * (i * step[0] - 1.0);
        s.dense[s.index(i, j, k)] = v;
      }
  bricksOf(s.box, lo, hi, size, s.boxLeast, s.boxGreatest, s.boxBrickLo, s.boxBrickHi);
  bricksOf(s.dense, { 0, 0, 0 }, { size[0] - 1, size[1] - 1, size[2] - 1 }, size, s.denseLeast, s.denseGreatest, s.denseBrickLo,
    s.denseBrickHi);
  return s;
}

/// How a function is handed to csgTetrahedra.
enum class Form
{
  Dense,
  Boxed,
  DenseBricks,
  BoxedBricks
};

CsgFunction functionOf(const Samples& s, Form form, double scale, double shift, double spread)
{
  CsgFunction f;
  f.scale = scale;
  f.shift = shift;
  f.spread = spread;
  if (form == Form::Dense || form == Form::DenseBricks)
  {
    f.values = s.dense.data();
    if (form == Form::DenseBricks)
    {
      f.bricks.least = s.denseLeast.data();
      f.bricks.greatest = s.denseGreatest.data();
      f.bricks.lo = s.denseBrickLo;
      f.bricks.hi = s.denseBrickHi;
    }
    return f;
  }
  f.values = s.box.data();
  f.boxed = true;
  f.lo = s.lo, f.hi = s.hi;
  f.tilt = s.tilt, f.step = s.step;
  if (form == Form::BoxedBricks)
  {
    f.bricks.least = s.boxLeast.data();
    f.bricks.greatest = s.boxGreatest.data();
    f.bricks.lo = s.boxBrickLo;
    f.bricks.hi = s.boxBrickHi;
  }
  return f;
}

/// A box of the values' grid to extract: its geometry and layout.
struct SubGrid
{
  GridGeometry grid;
  CsgLayout layout;
};

SubGrid subGrid(const GridGeometry& values, const Int3& first, const Int3& count)
{
  SubGrid s;
  s.grid.spacing = values.spacing;
  s.grid.origin = values.point(first[0], first[1], first[2]);
  s.grid.nx = count[0], s.grid.ny = count[1], s.grid.nz = count[2];
  s.layout.rowStride = static_cast<std::size_t>(values.nx);
  s.layout.layerStride = static_cast<std::size_t>(values.nx) * static_cast<std::size_t>(values.ny);
  s.layout.origin = static_cast<std::size_t>(first[0]) + s.layout.rowStride * static_cast<std::size_t>(first[1]) +
    s.layout.layerStride * static_cast<std::size_t>(first[2]);
  s.layout.node = first;
  s.layout.valuesSize = { values.nx, values.ny, values.nz };
  return s;
}

/// Whether two surfaces are the same (points, triangles and functions in
/// the same order); the first difference otherwise.
::testing::AssertionResult sameSurface(const CsgSurface& a, const CsgSurface& b)
{
  if (a.mesh.points.size() != b.mesh.points.size() || a.mesh.triangles.size() != b.mesh.triangles.size())
    return ::testing::AssertionFailure() << a.mesh.points.size() << " points and " << a.mesh.triangles.size() << " triangles against "
                                         << b.mesh.points.size() << " and " << b.mesh.triangles.size();
  for (std::size_t i = 0; i < a.mesh.points.size(); ++i)
    if (a.mesh.points[i] != b.mesh.points[i] || a.pointFunctions[i] != b.pointFunctions[i])
      return ::testing::AssertionFailure() << "point " << i << " differs: " << a.mesh.points[i].transpose() << " against "
                                           << b.mesh.points[i].transpose();
  for (std::size_t i = 0; i < a.mesh.triangles.size(); ++i)
    if (a.mesh.triangles[i] != b.mesh.triangles[i] || a.function[i] != b.function[i])
      return ::testing::AssertionFailure() << "triangle " << i << " differs";
  return ::testing::AssertionSuccess();
}

/// Per clause and node of the grid, the clause's negative literals as the
/// extractor packs them (what csgTetrahedra reads; nodes x fastest).
std::vector<std::vector<std::uint64_t>> masksOf(
  const SubGrid& s, const std::vector<CsgFunction>& functions, const std::vector<CsgClause>& clauses)
{
  csg::Extractor extractor(s.grid, functions, clauses, s.layout);
  extractor.computeMasks(sequentialFor);
  std::vector<std::vector<std::uint64_t>> out(clauses.size());
  for (std::size_t c = 0; c < clauses.size(); ++c)
    for (int k = 0; k < s.grid.nz; ++k)
      for (int j = 0; j < s.grid.ny; ++j)
        for (int i = 0; i < s.grid.nx; ++i)
          out[c].push_back(extractor.mask(c, extractor.nodeIndex({ i, j, k })));
  return out;
}
}

TEST(CsgBoxesAndBricks, BoxedAndBrickedFunctionsGiveTheDenseSurfaces)
{
  std::mt19937 random(20261224);
  std::uniform_real_distribution<double> u(-1, 1);
  auto integer = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(random); };
  int nonEmpty = 0, pruned = 0;
  const int rounds = 240;
  for (int round = 0; round < rounds; ++round)
  {
    SCOPED_TRACE("round " + std::to_string(round) + " (seed 20261224)");
    GridGeometry values;
    values.nx = integer(5, 14), values.ny = integer(5, 13), values.nz = integer(4, 11);
    values.spacing = Point3(0.1 + 0.05 * u(random), 0.1 + 0.05 * u(random), 0.08 + 0.04 * u(random));
    if (round % 5 == 4)
      values.spacing.x() = -values.spacing.x();
    values.origin = Point3(u(random), u(random), u(random));
    const Int3 size{ values.nx, values.ny, values.nz };
    const std::size_t nodes = values.size();

    // The arrays: random smooth ones, planes with exact zeros at nodes,
    // one nearly coinciding with another, coarsely rounded ones.
    std::vector<Samples> arrays;
    std::vector<std::vector<double>> raws;
    const int count = integer(2, 4);
    for (int a = 0; a < count; ++a)
    {
      std::vector<double> raw(nodes);
      const int kind = a == 0 ? integer(0, 1) : integer(0, 3);
      const Eigen::Vector3d n = Eigen::Vector3d(u(random), u(random), u(random)).normalized();
      const Point3 centre = values.point(integer(0, size[0] - 1), integer(0, size[1] - 1), integer(0, size[2] - 1)) +
        0.3 * Point3(u(random), u(random), u(random)) * values.spacing.norm();
      const double curvature = 3 * u(random), wave = 0.1 * u(random);
      const int pa = integer(-2, 2), pb = integer(-2, 2), pc = integer(-1, 1) == 0 ? 1 : integer(-2, 2);
      const int pd = integer(0, size[0] + size[1]);
      const std::vector<double>* twin = raws.empty() ? nullptr : &raws[static_cast<std::size_t>(integer(0, static_cast<int>(raws.size()) - 1))];
      const double nearly = std::pow(10.0, -integer(6, 13));
      for (int k = 0; k < size[2]; ++k)
        for (int j = 0; j < size[1]; ++j)
          for (int i = 0; i < size[0]; ++i)
          {
            const std::size_t at = static_cast<std::size_t>(i + size[0] * (j + size[1] * k));
            const Point3 p = values.point(i, j, k);
            const double smooth = n.dot(p - centre) + curvature * (p - centre).squaredNorm() + wave * std::sin(7 * p.x() + 5 * p.y());
            switch (kind)
            {
              case 0: raw[at] = smooth; break;
              case 1: raw[at] = pa * i + pb * j + pc * k - pd; break; // (zero at nodes on the plane)
              case 2: raw[at] = (*twin)[at] + nearly * (0.5 * (i - j) + k); break; // (nearly the twin's zero set)
              default: raw[at] = 0.25 * std::round(4 * smooth); break; // (many equal values, zeros)
            }
          }
      Int3 lo{}, hi{};
      for (std::size_t x = 0; x < 3; ++x)
      {
        if (integer(0, 3) == 0)
          lo[x] = 0, hi[x] = size[x] - 1;
        else
        {
          lo[x] = integer(0, size[x] - 1);
          hi[x] = integer(lo[x], size[x] - 1);
        }
      }
      std::array<double, 3> tilt{ { 0, 0, 0 } }, step{ { 0, 0, 0 } };
      if (integer(0, 1) == 1)
      {
        const double magnitude = integer(0, 1) == 0 ? 1e-8 : 0.05;
        for (std::size_t x = 0; x < 3; ++x)
        {
          tilt[x] = integer(0, 3) == 0 ? 0.0 : magnitude * u(random);
          step[x] = integer(0, 2) == 0 ? 0.3 * (1 + u(random)) : 2.0 / std::max(size[x] - 1, 1);
        }
      }
      arrays.push_back(store(raw, size, lo, hi, tilt, step));
      raws.push_back(std::move(raw));
    }
    // The functions: each array once or more, with its own scale and shift
    // (a shift equal to a value at a node: an exact zero there).
    struct Use
    {
      std::size_t array;
      double scale, shift, spread;
    };
    std::vector<Use> uses;
    for (std::size_t a = 0; a < arrays.size(); ++a)
      for (int copies = integer(1, 3), c = 0; c < copies; ++c)
      {
        const std::vector<double>& d = arrays[a].dense;
        const auto [low, high] = std::minmax_element(d.begin(), d.end());
        const double scales[] = { 1, -1, 2.5, -0.75 };
        const double scale = scales[integer(0, 3)];
        const int shiftKind = integer(0, 2);
        const double shift = shiftKind == 0 ? 0.0 : shiftKind == 1 ? d[static_cast<std::size_t>(integer(0, static_cast<int>(nodes) - 1))]
                                                                   : *low + (*high - *low) * 0.5 * (1 + u(random));
        uses.push_back({ a, scale, shift, integer(0, 2) == 0 ? *high - *low : -1.0 });
      }
    std::vector<CsgClause> clauses;
    for (int c = 0, n = integer(1, 4); c < n; ++c)
    {
      CsgClause clause;
      for (int l = 0, m = integer(1, 4); l < m; ++l)
        clause.push_back({ static_cast<std::uint32_t>(integer(0, static_cast<int>(uses.size()) - 1)), integer(0, 1) == 1 });
      clauses.push_back(clause);
    }
    auto functions = [&](const std::function<Form(std::size_t)>& form)
    {
      std::vector<CsgFunction> out;
      for (std::size_t f = 0; f < uses.size(); ++f)
        out.push_back(functionOf(arrays[uses[f].array], form(f), uses[f].scale, uses[f].shift, uses[f].spread));
      return out;
    };
    std::vector<Form> mixed;
    for (std::size_t f = 0; f < uses.size(); ++f)
      mixed.push_back(static_cast<Form>(integer(0, 3)));
    const std::vector<CsgFunction> dense = functions([](std::size_t) { return Form::Dense; });
    const std::vector<CsgFunction> boxed = functions([](std::size_t) { return Form::Boxed; });
    const std::vector<CsgFunction> denseBricks = functions([](std::size_t) { return Form::DenseBricks; });
    const std::vector<CsgFunction> boxedBricks = functions([](std::size_t) { return Form::BoxedBricks; });
    const std::vector<CsgFunction> some = functions([&](std::size_t f) { return mixed[f]; });

    // A box of the values' grid, from a node other than the first.
    Int3 first{}, extent{};
    for (std::size_t x = 0; x < 3; ++x)
    {
      first[x] = integer(round % 3 == 0 ? 0 : 1, size[x] - 2);
      extent[x] = integer(2, size[x] - first[x]);
    }
    const SubGrid s = subGrid(values, first, extent);

    for (CsgPath path : { CsgPath::Fastest, CsgPath::GeneralOnly })
    {
      SCOPED_TRACE(path == CsgPath::Fastest ? "fastest path" : "general path only");
      const CsgSurface expected = csgTetrahedra(s.grid, dense, clauses, sequentialFor, path, s.layout);
      if (path == CsgPath::Fastest && !expected.mesh.triangles.empty())
        ++nonEmpty;
      EXPECT_TRUE(sameSurface(expected, csgTetrahedra(s.grid, boxed, clauses, sequentialFor, path, s.layout))) << "boxed";
      EXPECT_TRUE(sameSurface(expected, csgTetrahedra(s.grid, denseBricks, clauses, sequentialFor, path, s.layout))) << "dense, bricks";
      EXPECT_TRUE(sameSurface(expected, csgTetrahedra(s.grid, boxedBricks, clauses, sequentialFor, path, s.layout))) << "boxed, bricks";
      EXPECT_TRUE(sameSurface(expected, csgTetrahedra(s.grid, boxedBricks, clauses, threadedFor, path, s.layout)))
        << "boxed, bricks, on threads";
      EXPECT_TRUE(sameSurface(expected, csgTetrahedra(s.grid, some, clauses, sequentialFor, path, s.layout))) << "mixed";
    }

    // The masks: where the bricks changed a clause's, all its literals are
    // set, and every voxel with such a corner lies where a literal of the
    // clause is negative at all eight corners (as evaluated).
    const auto evaluated = masksOf(s, dense, clauses), skipped = masksOf(s, boxedBricks, clauses);
    bool any = false;
    for (std::size_t c = 0; c < clauses.size(); ++c)
    {
      const std::uint64_t all = clauses[c].size() == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << clauses[c].size()) - 1;
      auto at = [&](int i, int j, int k) { return static_cast<std::size_t>(i + extent[0] * (j + extent[1] * k)); };
      for (int k = 0; k + 1 < extent[2]; ++k)
        for (int j = 0; j + 1 < extent[1]; ++j)
          for (int i = 0; i + 1 < extent[0]; ++i)
          {
            bool changed = false;
            std::uint64_t negativeEverywhere = all;
            for (int corner = 0; corner < 8; ++corner)
            {
              const std::size_t n = at(i + (corner & 1), j + ((corner >> 1) & 1), k + ((corner >> 2) & 1));
              if (skipped[c][n] != evaluated[c][n])
              {
                changed = true;
                EXPECT_EQ(skipped[c][n], all) << "clause " << c << ": a node's literals set in part";
              }
              negativeEverywhere &= evaluated[c][n];
            }
            if (changed)
            {
              any = true;
              EXPECT_NE(negativeEverywhere, 0u) << "clause " << c << " skipped in voxel " << i << " " << j << " " << k << " where it may hold";
            }
          }
    }
    pruned += any;
  }
  // (Not a vacuous comparison: most rounds have a surface, and in many the
  // bricks skip a clause somewhere.)
  EXPECT_GT(nonEmpty, rounds / 2);
  EXPECT_GT(pruned, rounds / 5);
}

namespace
{
/// The nodes of the values' grid along one axis, 0..count-1, and whether
/// each is skipped for a clause given which bricks (along that axis alone,
/// the others live) are dead: a node is skipped when every brick of the
/// voxels on either side of it (within the grid's voxels first..last) is.
std::vector<bool> skippedAlong(int first, int last, const std::function<bool(int)>& deadBrick)
{
  std::vector<bool> out;
  for (int g = first; g <= last + 1; ++g)
  {
    bool skipped = true;
    for (int voxel : { g - 1, g })
      if (voxel >= first && voxel <= last && !deadBrick(voxel / CsgBrickSize))
        skipped = false;
    out.push_back(skipped);
  }
  return out;
}
}

TEST(CsgBoxesAndBricks, BricksSkipClausesWhereALiteralCannotHold)
{
  // A values' grid of 21 x 9 x 10 nodes (bricks of 4 voxels: nodes 0..4,
  // 4..8, ...), and clauses of a literal that is false over a part of the
  // grid and one that is true everywhere: where the bricks skip the clause,
  // the true literal reads false too (it was not evaluated).
  GridGeometry values;
  values.nx = 21, values.ny = 9, values.nz = 10;
  values.spacing = Point3(0.1, 0.2, 0.15);
  const Int3 size{ values.nx, values.ny, values.nz };
  std::vector<double> east(values.size()), ones(values.size(), 1.0), south(values.size());
  for (int k = 0; k < size[2]; ++k)
    for (int j = 0; j < size[1]; ++j)
      for (int i = 0; i < size[0]; ++i)
      {
        const std::size_t n = static_cast<std::size_t>(i + size[0] * (j + size[1] * k));
        east[n] = i - 8.5; // negative up to node 8: bricks 0 and 1 (nodes 0..8) all negative
        south[n] = 4.5 - j; // positive up to node 4: brick 0 along y (nodes 0..4) all positive
      }
  const Int3 whole{ size[0] - 1, size[1] - 1, size[2] - 1 };
  const Samples e = store(east, size, { 0, 0, 0 }, whole, { { 0, 0, 0 } }, { { 0, 0, 0 } });
  const Samples one = store(ones, size, { 0, 0, 0 }, whole, { { 0, 0, 0 } }, { { 0, 0, 0 } });
  const Samples s = store(south, size, { 0, 0, 0 }, whole, { { 0, 0, 0 } }, { { 0, 0, 0 } });
  // Clause 0: east >= 0 and 1 >= 0. Clause 1: not (south >= 0) (south < 0)
  // and 1 >= 0. Clause 2: 1 >= 0 alone (never skipped).
  const std::vector<CsgClause> clauses = { { { 0, false }, { 1, false } }, { { 2, true }, { 1, false } }, { { 1, false } } };
  for (const Int3 first : { Int3{ 0, 0, 0 }, Int3{ 3, 1, 2 }, Int3{ 6, 0, 5 } })
  {
    SCOPED_TRACE("grid from node " + std::to_string(first[0]) + " " + std::to_string(first[1]) + " " + std::to_string(first[2]));
    const Int3 extent{ size[0] - first[0], size[1] - first[1], size[2] - first[2] };
    const SubGrid sub = subGrid(values, first, extent);
    for (Form form : { Form::DenseBricks, Form::BoxedBricks })
    {
      const std::vector<CsgFunction> functions = { functionOf(e, form, 1, 0, -1), functionOf(one, form, 1, 0, -1), functionOf(s, form, 1, 0, -1) };
      const auto masks = masksOf(sub, functions, clauses);
      // Along x, clause 0 is skipped where the bricks around a node are
      // 0 or 1 (east < 0 throughout); along y, clause 1 (south < 0 needed)
      // where they are brick 0 (nodes 0..4, south 4.5..0.5 throughout).
      const std::vector<bool> skipX = skippedAlong(first[0], size[0] - 2, [](int b) { return b <= 1; });
      const std::vector<bool> skipY = skippedAlong(first[1], size[1] - 2, [](int b) { return b == 0; });
      std::size_t skipped0 = 0, skipped1 = 0;
      for (int k = 0; k < extent[2]; ++k)
        for (int j = 0; j < extent[1]; ++j)
          for (int i = 0; i < extent[0]; ++i)
          {
            const std::size_t n = static_cast<std::size_t>(i + extent[0] * (j + extent[1] * k));
            const int gi = first[0] + i, gj = first[1] + j;
            // Evaluated: bit 0 where east < 0; skipped: both bits.
            const std::uint64_t east0 = skipX[static_cast<std::size_t>(i)] ? 3u : (gi - 8.5 < 0 ? 1u : 0u);
            EXPECT_EQ(masks[0][n], east0) << "clause 0 at node " << gi;
            skipped0 += skipX[static_cast<std::size_t>(i)];
            const std::uint64_t south1 = skipY[static_cast<std::size_t>(j)] ? 3u : (4.5 - gj >= 0 ? 1u : 0u);
            EXPECT_EQ(masks[1][n], south1) << "clause 1 at node " << gj;
            skipped1 += skipY[static_cast<std::size_t>(j)];
            EXPECT_EQ(masks[2][n], 0u);
          }
      EXPECT_GT(skipped0, 0u);
      if (first[1] == 0)
        EXPECT_GT(skipped1, 0u);
      // And the surfaces are those of the functions evaluated everywhere.
      const std::vector<CsgFunction> plain = { functionOf(e, Form::Dense, 1, 0, -1), functionOf(one, Form::Dense, 1, 0, -1),
        functionOf(s, Form::Dense, 1, 0, -1) };
      EXPECT_TRUE(sameSurface(csgTetrahedra(sub.grid, plain, clauses, sequentialFor, CsgPath::Fastest, sub.layout),
        csgTetrahedra(sub.grid, functions, clauses, sequentialFor, CsgPath::Fastest, sub.layout)));
    }
  }
}

TEST(CsgBoxesAndBricks, ALiteralReachingZeroInABrickIsEvaluatedThere)
{
  // east = i - 8: 0 at node 8 (0 counts as positive: the literal holds
  // there), so brick 1 (nodes 4..8) is not skipped; brick 0 (nodes 0..4,
  // at most -4) is. Negated, with scale -1 (-(i - 8) < 0 is i > 8), the
  // same bricks.
  GridGeometry values;
  values.nx = 17, values.ny = 5, values.nz = 5;
  const Int3 size{ values.nx, values.ny, values.nz };
  std::vector<double> east(values.size()), ones(values.size(), 1.0);
  for (std::size_t n = 0; n < east.size(); ++n)
    east[n] = static_cast<double>(n % 17) - 8;
  const Int3 whole{ size[0] - 1, size[1] - 1, size[2] - 1 };
  const Samples e = store(east, size, { 0, 0, 0 }, whole, { { 0, 0, 0 } }, { { 0, 0, 0 } });
  const Samples one = store(ones, size, { 0, 0, 0 }, whole, { { 0, 0, 0 } }, { { 0, 0, 0 } });
  const SubGrid sub = subGrid(values, { 0, 0, 0 }, size);
  for (const bool negated : { false, true })
  {
    SCOPED_TRACE(negated ? "negated, scale -1" : "plain");
    const std::vector<CsgFunction> functions = { functionOf(e, Form::BoxedBricks, negated ? -1 : 1, 0, -1), functionOf(one, Form::BoxedBricks, 1, 0, -1) };
    const auto masks = masksOf(sub, functions, { { { 0, negated }, { 1, false } } });
    for (int i = 0; i < size[0]; ++i)
    {
      // Skipped at nodes 0..3 (only brick 0 around them); evaluated from 4
      // (false below 8, negated up to 8).
      const std::uint64_t expected = i <= 3 ? 3u : (negated ? i <= 8 : i < 8) ? 1u : 0u;
      EXPECT_EQ(masks[0][static_cast<std::size_t>(i)], expected) << "node " << i;
    }
  }
}

TEST(CsgBoxesAndBricks, TheTiltCountsInTheBricks)
{
  // A boxed function whose box values are all -0.001 and whose tilt
  // along x (0.01 (i step - 1), step 2 / 16) makes it positive from node 9:
  // the box's bricks (tilt excluded) say negative everywhere, the tilt
  // added makes bricks 2 and 3 (nodes 8..16) live.
  GridGeometry values;
  values.nx = 17, values.ny = 6, values.nz = 5;
  const Int3 size{ values.nx, values.ny, values.nz };
  const std::vector<double> flat(values.size(), -0.001), ones(values.size(), 1.0);
  const std::array<double, 3> tilt{ { 0.01, 0, 0 } }, step{ { 2.0 / 16, 0, 0 } };
  // (Stored over a box of x 5..11 only: beyond it, the box's end values.)
  const Samples f = store(flat, size, { 5, 0, 0 }, { 11, size[1] - 1, size[2] - 1 }, tilt, step);
  const Samples one = store(ones, size, { 0, 0, 0 }, { size[0] - 1, size[1] - 1, size[2] - 1 }, { { 0, 0, 0 } }, { { 0, 0, 0 } });
  const SubGrid sub = subGrid(values, { 0, 0, 0 }, size);
  const std::vector<CsgClause> clauses = { { { 0, false }, { 1, false } } };
  const std::vector<CsgFunction> functions = { functionOf(f, Form::BoxedBricks, 1, 0, -1), functionOf(one, Form::BoxedBricks, 1, 0, -1) };
  const auto masks = masksOf(sub, functions, clauses);
  for (int i = 0; i < size[0]; ++i)
  {
    const double v = f.dense[static_cast<std::size_t>(i)];
    // Bricks 0 and 1 (nodes 0..8) are negative throughout: nodes 0..7
    // skipped; node 8 borders brick 2.
    const std::uint64_t expected = i <= 7 ? 3u : v < 0 ? 1u : 0u;
    EXPECT_EQ(masks[0][static_cast<std::size_t>(i)], expected) << "node " << i << " value " << v;
  }
  EXPECT_LT(f.dense[8], 0.0);
  EXPECT_GT(f.dense[9], 0.0);
  const std::vector<CsgFunction> plain = { functionOf(f, Form::Dense, 1, 0, -1), functionOf(one, Form::Dense, 1, 0, -1) };
  const CsgSurface expected = csgTetrahedra(sub.grid, plain, clauses);
  EXPECT_FALSE(expected.mesh.triangles.empty());
  EXPECT_TRUE(sameSurface(expected, csgTetrahedra(sub.grid, functions, clauses, sequentialFor, CsgPath::Fastest, sub.layout)));
}

// The bricks' margin for the rounding of the tilt is compared with the
// bounds scaled, so it must scale too: were it 1e-9 of the unscaled bounds'
// size, a scale far above 1 would put it below the rounding, and a brick
// where the literal holds at one node (by the rounding of the tilt's terms
// added in another order) would be skipped.
TEST(CsgBoxesAndBricks, AScaleFarFromOneKeepsTheBricksSound)
{
  // A constant function tilted along all three axes, shifted to its
  // greatest value over brick 0 (at one node of it, where the literal holds
  // and a corner of the set is): with bricks, the same surface.
  GridGeometry values;
  values.nx = 9, values.ny = 9, values.nz = 5;
  const Int3 size{ values.nx, values.ny, values.nz };
  const std::vector<double> flat(values.size(), 0.30532623379096047), ones(values.size(), 1.0);
  const std::array<double, 3> tilt{ { -0.00035660630044882682, -0.00076498432510546091, -0.00028063025972288537 } },
    step{ { 0.25, 0.25, 0.5 } };
  const Int3 whole{ size[0] - 1, size[1] - 1, size[2] - 1 };
  const Samples f = store(flat, size, { 0, 0, 0 }, whole, tilt, step);
  const Samples one = store(ones, size, { 0, 0, 0 }, whole, { { 0, 0, 0 } }, { { 0, 0, 0 } });
  double shift = -std::numeric_limits<double>::infinity();
  for (int k = 0; k <= CsgBrickSize; ++k)
    for (int j = 0; j <= CsgBrickSize; ++j)
      for (int i = 0; i <= CsgBrickSize; ++i)
        shift = std::max(shift, f.dense[f.index(i, j, k)]);
  const SubGrid sub = subGrid(values, { 0, 0, 0 }, size);
  const std::vector<CsgClause> clauses = { { { 0, false }, { 1, false } } };
  for (const double scale : { 1.0, 1e8 })
  {
    SCOPED_TRACE("scale " + std::to_string(scale));
    const CsgSurface expected = csgTetrahedra(sub.grid, { functionOf(f, Form::Boxed, scale, shift, -1), functionOf(one, Form::Boxed, 1, 0, -1) },
      clauses, sequentialFor, CsgPath::Fastest, sub.layout);
    EXPECT_FALSE(expected.mesh.triangles.empty());
    EXPECT_TRUE(sameSurface(expected,
      csgTetrahedra(sub.grid, { functionOf(f, Form::BoxedBricks, scale, shift, -1), functionOf(one, Form::BoxedBricks, 1, 0, -1) }, clauses,
        sequentialFor, CsgPath::Fastest, sub.layout)));
  }
}
