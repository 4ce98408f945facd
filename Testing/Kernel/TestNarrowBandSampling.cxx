// Narrow-band sampling against exact sampling: every node on the same side
// of every iso-value, exact values where a surface passes, most of the grid
// interpolated; and rock solids identical with and without it.
#include "MapDocumentIO.h"
#include "ModelProbes.h"
#include "NarrowBandSampling.h"
#include "ThreadedFor.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

using namespace geosketch;
using namespace geosketch::testing;

namespace
{
/// A grid of nx x ny x nz nodes over the model's box, its corners on the box's.
GridGeometry boxGrid(const GeologicModel& model, int nx, int ny, int nz)
{
  GridGeometry grid;
  grid.origin = model.box().min;
  grid.nx = nx, grid.ny = ny, grid.nz = nz;
  const Point3 d = model.box().max - model.box().min;
  grid.spacing = Point3(d.x() / (nx - 1), d.y() / (ny - 1), d.z() / (nz - 1));
  return grid;
}

/// The bases of series 0's rocks 1 to 3 (above its oldest): the iso-values
/// whose sides the sampling must keep.
std::vector<double> firstSeriesSurfaces(const GeologicModel& model)
{
  std::vector<double> iso;
  for (int a = 1; a < 4; ++a)
    iso.push_back(model.surfaceValue(0, a));
  return iso;
}
}

TEST(NarrowBandSampling, SameSidesAsExactSampling)
{
  for (const char* file : { "fig09-dome.json", "fig10-normal-fault.json", "fig14-complex.json" })
  {
    const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/" + file));
    const GridGeometry grid = boxGrid(m.model, 61, 57, 23);
    const std::vector<double> iso = firstSeriesSurfaces(m.model);
    const ScalarFunction f = [&](const Point3& x, Eigen::Vector3d* g)
    {
      if (g)
        *g = m.model.seriesGradient(0, x);
      return m.model.seriesValue(0, x);
    };
    NarrowBandStatistics stats;
    const auto band = sampleNarrowBand(f, grid, iso, NarrowBandOptions(), sequentialFor, &stats);
    NarrowBandOptions exactly;
    exactly.step = 1;
    const auto exact = sampleNarrowBand(f, grid, iso, exactly, sequentialFor);
    ASSERT_EQ(band.size(), exact.size());
    EXPECT_EQ(stats.exact + stats.interpolated, grid.size()) << file;
    EXPECT_GT(stats.interpolated, grid.size() / 10) << file;
    EXPECT_LT(stats.evaluations, grid.size()) << file;
    int wrongSide = 0;
    for (std::size_t p = 0; p < band.size(); ++p)
      for (double v : iso)
        wrongSide += (band[p] >= v) != (exact[p] >= v);
    EXPECT_EQ(wrongSide, 0) << file;
  }
}

TEST(NarrowBandSampling, TheCurvatureBoundKeepsTheSidesWithAThinnerBand)
{
  // A series within one fault block is smooth (the block's geometry
  // continued across its faults): with the curvature bound the sides stay
  // those of exact sampling, every node next to a node on the other side of
  // an iso-value is exact, and fewer nodes are evaluated than with the
  // gradient bound alone.
  for (const char* file : { "fig09-dome.json", "fig14-complex.json" })
  {
    const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/" + file));
    const GridGeometry grid = boxGrid(m.model, 97, 89, 33);
    const std::vector<double> iso = firstSeriesSurfaces(m.model);
    const ScalarFunction f = [&](const Point3& x, Eigen::Vector3d* g) { return m.model.seriesInBlock(0, x, 0, g); };
    NarrowBandOptions curved;
    curved.curvature = true;
    NarrowBandStatistics withCurvature, without;
    std::vector<double> band(grid.size());
    std::vector<char> exactHere(grid.size(), 0);
    sampleNarrowBand(f, grid, iso, curved, sequentialFor, &withCurvature, nullptr,
      [&](std::size_t p, double v, bool isExact)
      {
        band[p] = v;
        exactHere[p] = exactHere[p] || isExact;
      });
    sampleNarrowBand(f, grid, iso, NarrowBandOptions(), sequentialFor, &without);
    NarrowBandOptions exactly;
    exactly.step = 1;
    const auto exact = sampleNarrowBand(f, grid, iso, exactly, sequentialFor);
    EXPECT_LT(withCurvature.evaluations, without.evaluations) << file;
    // (Exact values agree to rounding: the coarse corners are evaluated with
    // their gradients, the other nodes without.)
    int wrongSide = 0, inexactAtCrossing = 0;
    for (int k = 0; k < grid.nz; ++k)
      for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i + 1 < grid.nx; ++i)
        {
          const std::size_t p = static_cast<std::size_t>(i) + grid.nx * (static_cast<std::size_t>(j) + grid.ny * static_cast<std::size_t>(k));
          for (double v : iso)
          {
            wrongSide += (band[p] >= v) != (exact[p] >= v);
            if ((exact[p] >= v) != (exact[p + 1] >= v))
              inexactAtCrossing += !exactHere[p] || !exactHere[p + 1] || std::abs(band[p] - exact[p]) > 1e-9 * (1 + std::abs(exact[p])) ||
                std::abs(band[p + 1] - exact[p + 1]) > 1e-9 * (1 + std::abs(exact[p + 1]));
          }
        }
    EXPECT_EQ(wrongSide, 0) << file;
    EXPECT_EQ(inexactAtCrossing, 0) << file;
  }
}

TEST(NarrowBandSampling, AGridWithinALargerOneNumbersItsNodesAsTheLargerOne)
{
  // Rock solids sample the box's nodes of a grid one node larger on every
  // side: `needed` and the sink then speak of the larger grid's nodes, and
  // the values are those of the box's grid sampled alone.
  const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig09-dome.json"));
  const GridGeometry inner = boxGrid(m.model, 23, 19, 11);
  const int nx = inner.nx + 2, ny = inner.ny + 2, nz = inner.nz + 2;
  auto outerIndex = [&](int i, int j, int k)
  { return static_cast<std::size_t>(i) + nx * (static_cast<std::size_t>(j) + ny * static_cast<std::size_t>(k)); };
  std::vector<double> iso{ m.model.surfaceValue(0, 1), m.model.surfaceValue(0, 2) };
  const ScalarFunction f = [&](const Point3& x, Eigen::Vector3d* g) { return m.model.seriesInBlock(0, x, 0, g); };
  // Only the nodes with x below the middle are needed.
  std::vector<char> needed(static_cast<std::size_t>(nx) * ny * nz, 0), neededAlone(inner.size(), 0);
  for (int k = 1; k <= inner.nz; ++k)
    for (int j = 1; j <= inner.ny; ++j)
      for (int i = 1; i <= inner.nx / 2; ++i)
      {
        needed[outerIndex(i, j, k)] = 1;
        neededAlone[static_cast<std::size_t>(i - 1) + inner.nx * (static_cast<std::size_t>(j - 1) + inner.ny * static_cast<std::size_t>(k - 1))] = 1;
      }
  std::vector<double> alone(inner.size(), std::nan(""));
  sampleNarrowBand(f, inner, iso, NarrowBandOptions(), sequentialFor, nullptr, neededAlone.data(),
    [&](std::size_t q, double v, bool) { alone[q] = v; });
  NarrowBandOptions within;
  within.numbering = { outerIndex(1, 1, 1), 1, static_cast<std::size_t>(nx), static_cast<std::size_t>(nx) * ny };
  std::vector<double> values(needed.size(), std::nan(""));
  sampleNarrowBand(f, inner, iso, within, sequentialFor, nullptr, needed.data(),
    [&](std::size_t p, double v, bool)
    {
      ASSERT_LT(p, values.size());
      values[p] = v;
    });
  int wrong = 0, missing = 0;
  for (int k = 0; k < inner.nz; ++k)
    for (int j = 0; j < inner.ny; ++j)
      for (int i = 0; i < inner.nx; ++i)
      {
        const double v = values[outerIndex(i + 1, j + 1, k + 1)];
        if (needed[outerIndex(i + 1, j + 1, k + 1)] && std::isnan(v))
          ++missing;
        else if (!std::isnan(v))
        {
          const double a = alone[static_cast<std::size_t>(i) + inner.nx * (static_cast<std::size_t>(j) + inner.ny * static_cast<std::size_t>(k))];
          wrong += !(v == a);
        }
      }
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(wrong, 0);
  // Nothing is written beyond the inner grid.
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (const int i : { 0, nx - 1 })
        EXPECT_TRUE(std::isnan(values[outerIndex(i, j, k)]));
}

TEST(NarrowBandSampling, NeededNodesHaveTheValuesOfTheWholeGridsSampling)
{
  // A fault block's nodes, bounded by an inclined plane across the coarse
  // cells: the needed nodes get exactly the values (and exactness) they
  // get when the whole grid is sampled, and the parts of the coarse cells
  // without a needed node are not evaluated.
  const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig14-complex.json"));
  const GridGeometry grid = boxGrid(m.model, 50, 50, 18);
  const std::vector<double> iso = firstSeriesSurfaces(m.model);
  const ScalarFunction f = [&](const Point3& x, Eigen::Vector3d* g) { return m.model.seriesInBlock(0, x, 0, g); };
  NarrowBandOptions options;
  options.curvature = true;
  std::vector<double> all(grid.size(), std::nan("")), some(grid.size(), std::nan(""));
  std::vector<char> allExact(grid.size(), 0), someExact(grid.size(), 0), needed(grid.size(), 0);
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i)
        needed[static_cast<std::size_t>(i) + grid.nx * (static_cast<std::size_t>(j) + grid.ny * static_cast<std::size_t>(k))] =
          2 * i + j + 3 * k < 60;
  NarrowBandStatistics whole, part;
  sampleNarrowBand(f, grid, iso, options, sequentialFor, &whole, nullptr,
    [&](std::size_t p, double v, bool exact) { all[p] = v, allExact[p] = exact; });
  sampleNarrowBand(f, grid, iso, options, sequentialFor, &part, needed.data(),
    [&](std::size_t p, double v, bool exact)
    {
      ASSERT_TRUE(needed[p]) << "a node not needed was handed over";
      some[p] = v, someExact[p] = exact;
    });
  int differ = 0, missing = 0, neededCount = 0;
  for (std::size_t p = 0; p < grid.size(); ++p)
    if (needed[p])
    {
      ++neededCount;
      missing += std::isnan(some[p]);
      differ += !(some[p] == all[p]) || someExact[p] != allExact[p];
    }
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(differ, 0);
  // 15% of the nodes. The coarse cells the plane crosses are evaluated on
  // its needed side only: 3.8 k evaluations of the whole grid's 24.3 k
  // (6.9 k when such cells were refined whole).
  EXPECT_LT(neededCount, static_cast<int>(grid.size()) / 5);
  EXPECT_LT(part.evaluations, whole.evaluations / 5) << part.evaluations << " of " << whole.evaluations;
}

TEST(NarrowBandSampling, ANodeOnAFaceBetweenCellsIsEvaluatedOnce)
{
  // Two cells that a surface crosses refine the face between them alike:
  // the exact values one finds there are the other's, so no point is
  // evaluated twice (one thread: with several, two cells refined at once
  // may both evaluate a node, with the same value). Threads or not, the
  // values and their exactness are the same.
  const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig14-complex.json"));
  const GridGeometry grid = boxGrid(m.model, 97, 89, 33);
  const std::vector<double> iso = firstSeriesSurfaces(m.model);
  std::map<std::array<double, 3>, int> calls;
  const ScalarFunction counted = [&](const Point3& x, Eigen::Vector3d* g)
  {
    ++calls[{ { x.x(), x.y(), x.z() } }];
    return m.model.seriesInBlock(0, x, 0, g);
  };
  const ScalarFunction f = [&](const Point3& x, Eigen::Vector3d* g) { return m.model.seriesInBlock(0, x, 0, g); };
  NarrowBandOptions options;
  options.curvature = true;
  NarrowBandStatistics stats;
  std::vector<double> one(grid.size(), std::nan("")), many(grid.size(), std::nan(""));
  std::vector<char> oneExact(grid.size(), 0), manyExact(grid.size(), 0);
  sampleNarrowBand(counted, grid, iso, options, sequentialFor, &stats, nullptr,
    [&](std::size_t p, double v, bool exact) { one[p] = v, oneExact[p] = oneExact[p] || exact; });
  int twice = 0;
  for (const auto& entry : calls)
    twice += entry.second > 1;
  EXPECT_EQ(twice, 0);
  EXPECT_EQ(stats.evaluations, calls.size());
  // (73.9 k points; each cell evaluating its faces itself made 92.0 k
  // evaluations of them.)
  EXPECT_GT(calls.size(), 50000u);
  sampleNarrowBand(f, grid, iso, options, threadedFor, nullptr, nullptr,
    [&](std::size_t p, double v, bool exact) { many[p] = v, manyExact[p] = manyExact[p] || exact; });
  int differ = 0;
  for (std::size_t p = 0; p < grid.size(); ++p)
    differ += !(one[p] == many[p]) || oneExact[p] != manyExact[p];
  EXPECT_EQ(differ, 0);
}
