// ModelSampler and RockMesher: sampled and meshed again after a change,
// they keep the samples and the rocks that the change did not touch, and
// the solids are exactly those rockSolids makes of the new model.
#include "GeologicModeller.h"
#include "ModelSampler.h"
#include "RockMesher.h"
#include "SessionProbes.h"

#include <gtest/gtest.h>

using namespace geosketch;
using namespace geosketch::testing;

namespace
{
struct Stages
{
  GeologicModeller modeller;
  ModelSampler sampler;
  RockMesher mesher;
  GeologicModel model;
  SharedRockSolids solids;
  RockSolidsReport report;

  void run(const MapDocument& doc, int n = 24, const RockSolidsOptions& options = {})
  {
    model = modeller.build(doc, interpretMap(doc));
    const auto samples = sampler.sample(model, n, n, n / 2, 8, sequentialFor);
    report = {};
    solids = mesher.mesh(model, *samples, options, sequentialFor, &report);
  }
};

RockSolidsOptions atResolution(int n, const RockSolidsOptions& options = {})
{
  RockSolidsOptions o = options;
  o.nx = o.ny = n;
  o.nz = n / 2;
  return o;
}
}

TEST(RockMesher, TheSameModelAgainMeshesNothing)
{
  Stages s;
  const MapDocument doc = bundledMap("fig14-complex");
  s.run(doc);
  const SharedRockSolids first = s.solids;
  s.run(doc);
  EXPECT_TRUE(s.sampler.lastSampling().blocksKept);
  EXPECT_EQ(s.sampler.lastSampling().seriesSampled, 0u);
  EXPECT_TRUE(s.report.meshedRocks.empty());
  EXPECT_EQ(s.report.rocksKept, first.size());
  EXPECT_EQ(s.report.classesMade, 0u);
  EXPECT_TRUE(sameSolids(s.solids, first));
  EXPECT_TRUE(sameSolids(s.solids, rockSolids(s.model, atResolution(24))));
}

TEST(RockMesher, AChangeOfTheOlderSeriesKeepsTheYoungerSeriesRocks)
{
  // Fig. 11 step 3: a dip of the older series (structure 0) changed; the
  // rocks of the younger series above the unconformity have no term of
  // the older series, so they are kept.
  const MapDocument doc = bundledMap("fig11-unconformity-step3");
  Stages s;
  s.run(doc);
  MapDocument changed = doc;
  const MapInterpretation in = interpretMap(doc);
  int older = -1; // a dip-strike in the older series (id 0, the root)
  for (std::size_t k = 0; k < doc.structures.size(); ++k)
    if (const auto where = in.graph->locate(doc.structures[k].at); where && where->series == 0)
      older = static_cast<int>(k);
  ASSERT_GE(older, 0);
  changed.structures[static_cast<std::size_t>(older)].dip += 5.0;
  s.run(changed);
  EXPECT_TRUE(s.sampler.lastSampling().blocksKept);
  EXPECT_GE(s.sampler.lastSampling().seriesKept, 1u);
  EXPECT_FALSE(s.report.meshedRocks.empty());
  EXPECT_GT(s.report.rocksKept, 0u) << "the younger series' rocks are kept";
  for (int r : s.report.meshedRocks)
    EXPECT_EQ(s.model.seriesOfRock(r), s.model.seriesByAge().front()) << "only rocks of the older series are meshed again";
  EXPECT_TRUE(sameSolids(s.solids, rockSolids(s.model, atResolution(24))));
}

TEST(RockMesher, AFaultChangedMeshesEveryRockItBounds)
{
  const MapDocument doc = bundledMap("fig10-normal-fault");
  Stages s;
  s.run(doc);
  MapDocument changed = doc;
  for (Structure& st : changed.structures)
    if (isFault(st.type))
      st.throwValue = 80.0;
  s.run(changed);
  EXPECT_FALSE(s.sampler.lastSampling().blocksKept);
  EXPECT_EQ(s.report.rocksKept, 0u);
  EXPECT_TRUE(sameSolids(s.solids, rockSolids(s.model, atResolution(24))));
}

TEST(RockMesher, ACutIsKeptByItsIdAndMeshedAgainWithANewOne)
{
  const MapDocument doc = bundledMap("fig10-normal-fault");
  Stages s;
  RockSolidsOptions cut;
  cut.cut = [](const Point3& x, Eigen::Vector3d* g)
  {
    if (g)
      *g = Eigen::Vector3d(1, 0, 0);
    return x.x() - 600.0;
  };
  cut.cutId = 1;
  s.run(doc, 24, cut);
  const SharedRockSolids first = s.solids;
  s.run(doc, 24, cut);
  EXPECT_TRUE(s.report.meshedRocks.empty()) << "the same cut id: every rock kept";
  EXPECT_TRUE(sameSolids(s.solids, first));
  cut.cut = [](const Point3& x, Eigen::Vector3d* g)
  {
    if (g)
      *g = Eigen::Vector3d(1, 0, 0);
    return x.x() - 400.0;
  };
  cut.cutId = 2;
  s.run(doc, 24, cut);
  EXPECT_EQ(s.report.rocksKept, 0u) << "a new cut: every rock meshed again";
  EXPECT_TRUE(sameSolids(s.solids, rockSolids(s.model, atResolution(24, cut))));
  // No cut: the rocks without it (meshed again, their sets changed).
  s.run(doc);
  EXPECT_TRUE(sameSolids(s.solids, rockSolids(s.model, atResolution(24))));
}

TEST(RockMesher, SamplesOnAnotherGridAreMadeAgain)
{
  const MapDocument doc = bundledMap("fig10-normal-fault");
  Stages s;
  s.run(doc, 24);
  s.run(doc, 20);
  EXPECT_FALSE(s.sampler.lastSampling().blocksKept);
  EXPECT_TRUE(sameSolids(s.solids, rockSolids(s.model, atResolution(20))));
}

TEST(RockSolidsMemory, GrowsWithTheGridAndTheFaultsAndRefusesWhatTheMachineHasNot)
{
  const MapDocument faulted = bundledMap("fig14-complex"); // two faults, two series
  const GeologicModel withFaults = GeologicModel::build(faulted, interpretMap(faulted));
  const MapDocument plain = bundledMap("fig11-unconformity-step3"); // no fault
  const GeologicModel withoutFaults = GeologicModel::build(plain, interpretMap(plain));
  const std::size_t small = rockSolidsMemory(withFaults, 50, 50, 18), large = rockSolidsMemory(withFaults, 100, 100, 36);
  EXPECT_GT(large, 7 * small); // (8 times the nodes, the outer layer aside)
  EXPECT_GT(rockSolidsMemory(withFaults, 100, 100, 36), rockSolidsMemory(withoutFaults, 100, 100, 36));
  // Per node, at least the samples of every fault and series.
  EXPECT_GE(large, std::size_t(102) * 102 * 38 * 8 * 4);
  EXPECT_GT(availableMemory(), std::size_t(0)) << "Linux tells its available memory";
  EXPECT_NO_THROW(checkRockSolidsMemory(withFaults, 100, 100, 36));
  // Eight billion nodes: more than any of these machines has.
  EXPECT_THROW(checkRockSolidsMemory(withFaults, 2000, 2000, 2000), std::length_error);
  ModelSampler sampler;
  EXPECT_THROW(sampler.sample(withFaults, 2000, 2000, 2000, 8, sequentialFor), std::length_error);
}
