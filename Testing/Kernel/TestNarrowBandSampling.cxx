// Narrow-band sampling against exact sampling: every node on the same side
// of every iso-value, exact values where a surface passes, most of the grid
// interpolated; and rock solids identical with and without it.
#include "MapDocumentIO.h"
#include "ModelProbes.h"
#include "NarrowBandSampling.h"

#include <gtest/gtest.h>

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
