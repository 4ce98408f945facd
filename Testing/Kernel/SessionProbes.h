// What the tests of the incremental stages compare: two interpretations
// (their reports), two models (their functions at points), two sets of
// rock solids (their meshes, exactly).
#pragma once

#include "GeologicModel.h"
#include "MapDocumentIO.h"
#include "MapInterpretation.h"
#include "RockSolids.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace geosketch::testing
{
/// The bundled maps of Data/maps.
inline std::vector<std::string> bundledMaps()
{
  return { "fig09-anticline", "fig09-basin", "fig09-dome", "fig09-syncline", "fig10-normal-fault", "fig10-reverse-fault",
    "fig11-unconformity-step1", "fig11-unconformity-step2", "fig11-unconformity-step3", "fig12-plunging-syncline-w",
    "fig12-plunging-w", "fig13-plunging-v", "fig14-complex" };
}

inline MapDocument bundledMap(const std::string& name)
{
  return readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/" + name + ".json");
}

/// The interpretations are the same: the same report (strokes, rocks,
/// series, symbols, faults, errors, warnings) and the same graph.
inline ::testing::AssertionResult sameInterpretation(const MapInterpretation& a, const MapInterpretation& b)
{
  const nlohmann::json ra = interpretationReport(a), rb = interpretationReport(b);
  if (ra != rb)
    return ::testing::AssertionFailure() << "reports differ:\n" << ra.dump(1) << "\nagainst\n" << rb.dump(1);
  if (a.graph->edgeCount() != b.graph->edgeCount())
    return ::testing::AssertionFailure() << "graphs of " << a.graph->edgeCount() << " and " << b.graph->edgeCount() << " edges";
  const auto regionsA = a.graph->regions(), regionsB = b.graph->regions();
  if (regionsA.size() != regionsB.size())
    return ::testing::AssertionFailure() << regionsA.size() << " and " << regionsB.size() << " regions";
  for (std::size_t r = 0; r < regionsA.size(); ++r)
    if (regionsA[r].rock != regionsB[r].rock || regionsA[r].area != regionsB[r].area || regionsA[r].rings != regionsB[r].rings)
      return ::testing::AssertionFailure() << "region " << r << " differs";
  return ::testing::AssertionSuccess();
}

/// The models are the same: rocks, series and their functions at random
/// points of the box (exactly), the rock there.
inline ::testing::AssertionResult sameModel(const GeologicModel& a, const GeologicModel& b, int points = 200)
{
  if (a.rockNames() != b.rockNames() || a.numberOfSeries() != b.numberOfSeries() || a.faults().size() != b.faults().size())
    return ::testing::AssertionFailure() << "the models have other rocks, series or faults";
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Box3& box = a.box();
  for (int k = 0; k < points; ++k)
  {
    const Point3 p(box.min.x() + u(rng) * (box.max.x() - box.min.x()), box.min.y() + u(rng) * (box.max.y() - box.min.y()),
      box.min.z() + u(rng) * (box.max.z() - box.min.z()));
    if (a.rockAt(p) != b.rockAt(p))
      return ::testing::AssertionFailure() << "another rock at " << p.transpose();
    for (std::size_t s = 0; s < a.numberOfSeries(); ++s)
      if (a.seriesBuilt(static_cast<int>(s)) != b.seriesBuilt(static_cast<int>(s)) ||
        (a.seriesBuilt(static_cast<int>(s)) &&
          a.seriesValue(static_cast<int>(s), p) != b.seriesValue(static_cast<int>(s), p)))
        return ::testing::AssertionFailure() << "series " << s << " differs at " << p.transpose();
  }
  return ::testing::AssertionSuccess();
}

/// The solids as values.
inline std::vector<RockSolid> valuesOf(const SharedRockSolids& shared)
{
  std::vector<RockSolid> out;
  for (const auto& s : shared)
    out.push_back(*s);
  return out;
}

/// The solids are the same, point for point and triangle for triangle.
inline ::testing::AssertionResult sameSolids(const std::vector<RockSolid>& a, const std::vector<RockSolid>& b);
inline ::testing::AssertionResult sameSolids(const SharedRockSolids& a, const std::vector<RockSolid>& b)
{
  return sameSolids(valuesOf(a), b);
}
inline ::testing::AssertionResult sameSolids(const SharedRockSolids& a, const SharedRockSolids& b)
{
  return sameSolids(valuesOf(a), valuesOf(b));
}
inline ::testing::AssertionResult sameSolids(const std::vector<RockSolid>& a, const std::vector<RockSolid>& b)
{
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << a.size() << " and " << b.size() << " solids";
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    if (a[k].rock != b[k].rock || a[k].series != b[k].series)
      return ::testing::AssertionFailure() << "solid " << k << " is of rock " << a[k].rock << " and " << b[k].rock;
    if (a[k].mesh.points != b[k].mesh.points || a[k].mesh.triangles != b[k].mesh.triangles || a[k].volume != b[k].volume)
      return ::testing::AssertionFailure() << "the solid of rock " << a[k].rock << " differs (" << a[k].mesh.triangles.size()
                                           << " and " << b[k].mesh.triangles.size() << " triangles)";
  }
  return ::testing::AssertionSuccess();
}
}
