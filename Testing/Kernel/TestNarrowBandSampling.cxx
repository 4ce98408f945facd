// Narrow-band sampling against exact sampling: every node on the same side
// of every iso-value, exact values where a surface passes, most of the grid
// interpolated; and rock solids identical with and without it.
#include "MapDocumentIO.h"
#include "ModelProbes.h"
#include "NarrowBandSampling.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace geosketch;
using namespace geosketch::testing;

TEST(NarrowBandSampling, SameSidesAsExactSampling)
{
  for (const char* file : { "fig09-dome.json", "fig10-normal-fault.json", "fig14-complex.json" })
  {
    const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/" + file));
    GridGeometry grid;
    grid.origin = m.model.box().min;
    grid.nx = 61, grid.ny = 57, grid.nz = 23;
    const Point3 d = m.model.box().max - m.model.box().min;
    grid.spacing = Point3(d.x() / (grid.nx - 1), d.y() / (grid.ny - 1), d.z() / (grid.nz - 1));
    std::vector<double> iso;
    for (int a = 1; a < 4; ++a)
      iso.push_back(m.model.surfaceValue(0, a));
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
    GridGeometry grid;
    grid.origin = m.model.box().min;
    grid.nx = 97, grid.ny = 89, grid.nz = 33;
    const Point3 d = m.model.box().max - m.model.box().min;
    grid.spacing = Point3(d.x() / (grid.nx - 1), d.y() / (grid.ny - 1), d.z() / (grid.nz - 1));
    std::vector<double> iso;
    for (int a = 1; a < 4; ++a)
      iso.push_back(m.model.surfaceValue(0, a));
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
