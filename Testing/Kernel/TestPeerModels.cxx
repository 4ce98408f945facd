// Other modellers' data imported and modelled: the geometry GemPy's models
// 1, 2, 5 and 6 are known to have (../shared/data/peers/*/README.md), for
// every data set the share of contact observations the model honours, and
// its rock solids closed and tiling the box.
#include "GempyImport.h"
#include "LoopImport.h"
#include "ModelProbes.h"
#include "RockSolids.h"
#include "SolidProbes.h"
#include "ThreadedFor.h"

#include <gtest/gtest.h>

#include <iomanip>
#include <iostream>

using namespace geosketch;
using namespace geosketch::testing;

namespace
{
const std::string Peers = GEOSKETCH_SHARED_DIR "/data/peers/";

BuiltModel gempyModel(const std::string& dir, const std::string& points, const std::string& orientations,
  const std::string& column, std::vector<std::string> faults, std::array<double, 6> bounds)
{
  GempyImportOptions options;
  options.column = column;
  options.faults = std::move(faults);
  options.bounds = bounds;
  return buildModel(importGempy(Peers + dir + "/" + points, Peers + dir + "/" + orientations, options));
}

constexpr std::array<double, 6> Cube = { 0, 0, 0, 1000, 1000, 1000 };

struct Case
{
  const char* dir;
  const char* points;
  const char* orientations;
  const char* column;
  std::vector<std::string> faults;
  std::array<double, 6> bounds;
  double atLeast; // share of contact observations honoured, required
};
const std::vector<Case>& peerCases()
{
  static const std::vector<Case> cases = {
    { "model1_horizontal", "model1_surface_points.csv", "model1_orientations.csv", "rock1,rock2", {}, Cube, 1.0 },
    { "model2_anticline", "model2_surface_points.csv", "model2_orientations.csv", "rock1,rock2", {}, Cube, 1.0 },
    { "model3_recumbent_fold", "model3_surface_points.csv", "model3_orientations.csv", "rock1,rock2", {}, Cube, 0.9 },
    { "model4_pinchout", "model4_surface_points.csv", "model4_orientations.csv", "rock1,rock2", {}, Cube, 1.0 },
    { "model5_fault", "model5_surface_points.csv", "model5_orientations.csv", "rock1,rock2", { "fault" }, Cube, 1.0 },
    { "model6_unconformity", "model6_surface_points.csv", "model6_orientations.csv", "rock1,rock2/rock3", {}, Cube, 1.0 },
    { "model7_combination", "model7_surface_points.csv", "model7_orientations.csv", "rock1,rock2/rock3",
      { "fault" }, { 0, 0, 0, 2500, 1000, 1000 }, 0.9 },
    { "simple_fault_model", "simple_fault_model_points.csv", "simple_fault_model_orientations.csv",
      "Sandstone_1,Shale,Siltstone,Sandstone_2", { "Main_Fault" }, { 0, 0, 0, 2000, 2000, 750 }, 0.9 },
    { "tutorial_ch1_1_basics", "Tutorial_ch1-1_Basics_surface_points.csv", "Tutorial_ch1-1_Basics_orientations.csv",
      "Sandstone_1,Shale,Siltstone,Sandstone_2", { "Main_Fault" }, { 0, 0, 0, 2000, 2000, 2000 }, 0.9 },
    { "fault_unconformity_model", "fault_unconformity_model_points.csv", "fault_unconformity_model_orientations.csv",
      "Sandstone_1,Shale,Siltstone,Sandstone_2/Carbonate", { "Main_Fault" }, { 0, 0, 0, 2000, 2000, 2000 }, 0.9 },
  };
  return cases;
}

void expectAllBuilt(const BuiltModel& m)
{
  for (const auto& s : m.report.series)
    EXPECT_TRUE(s.built) << s.message;
  for (const auto& f : m.report.faults)
    EXPECT_TRUE(f.built) << f.message;
  EXPECT_TRUE(m.report.errors.empty()) << m.report.errors.front();
}
}

TEST(PeerModels, Model1HorizontalLayersAt400And600)
{
  const auto m = gempyModel("model1_horizontal", "model1_surface_points.csv", "model1_orientations.csv",
    "rock1,rock2", {}, Cube);
  expectAllBuilt(m);
  for (double x : { 50.0, 300.0, 500.0, 950.0 })
    for (double y : { 50.0, 500.0, 950.0 })
    {
      EXPECT_NEAR(baseElevation(m.model, x, y, "rock1"), 400.0, 1e-3) << x << "," << y;
      EXPECT_NEAR(baseElevation(m.model, x, y, "rock2"), 600.0, 1e-3) << x << "," << y;
      EXPECT_EQ(rockName(m.model, Point3(x, y, 100)), "basement");
      EXPECT_EQ(rockName(m.model, Point3(x, y, 500)), "rock1");
      EXPECT_EQ(rockName(m.model, Point3(x, y, 900)), "rock2");
    }
}

TEST(PeerModels, Model2AnticlineCrestAtX500)
{
  const auto m = gempyModel("model2_anticline", "model2_surface_points.csv", "model2_orientations.csv",
    "rock1,rock2", {}, Cube);
  expectAllBuilt(m);
  for (double y : { 100.0, 500.0, 900.0 })
  {
    // The data: rock1 at 200 / 400 / 600 at x = 0 / 200 / 400, mirrored.
    EXPECT_NEAR(baseElevation(m.model, 0, y, "rock1"), 200.0, 1e-3);
    EXPECT_NEAR(baseElevation(m.model, 200, y, "rock1"), 400.0, 1e-3);
    EXPECT_NEAR(baseElevation(m.model, 600, y, "rock1"), 600.0, 1e-3);
    EXPECT_NEAR(baseElevation(m.model, 1000, y, "rock2"), 400.0, 1e-3);
    // The crest: highest at x = 500, symmetric about it, y-invariant.
    double bestX = 0, bestZ = -1e9;
    for (double x = 0; x <= 1000; x += 10)
    {
      const double z = baseElevation(m.model, x, y, "rock1");
      if (z > bestZ)
      {
        bestZ = z;
        bestX = x;
      }
      EXPECT_NEAR(z, baseElevation(m.model, 1000 - x, y, "rock1"), 1.0) << x;
      // Cylindrical to 0.5% of the box (the data are three rows of points).
      EXPECT_NEAR(z, baseElevation(m.model, x, 500, "rock1"), 5.0) << x;
    }
    EXPECT_NEAR(bestX, 500.0, 10.0);
    EXPECT_GT(bestZ, 600.0);
  }
}

TEST(PeerModels, Model5NormalFaultDropsTheEastBlock400m)
{
  const auto m = gempyModel("model5_fault", "model5_surface_points.csv", "model5_orientations.csv",
    "rock1,rock2", { "fault" }, Cube);
  expectAllBuilt(m);
  ASSERT_EQ(m.document.structures.size(), 1u);
  const Structure& fault = m.document.structures[0];
  EXPECT_EQ(fault.type, StructureType::NormalFault);
  ASSERT_TRUE(fault.throwValue);
  EXPECT_NEAR(*fault.throwValue, 400.0, 1.0);
  EXPECT_NEAR(fault.dip, 60.0, 1e-9);
  for (double y : { 200.0, 500.0, 800.0 })
  {
    for (double x : { 0.0, 100.0, 200.0 }) // footwall (west)
    {
      EXPECT_NEAR(baseElevation(m.model, x, y, "rock1"), 600.0, 0.5) << x;
      EXPECT_NEAR(baseElevation(m.model, x, y, "rock2"), 800.0, 0.5) << x;
    }
    for (double x : { 800.0, 900.0, 1000.0 }) // hanging wall (east), 400 m down
    {
      EXPECT_NEAR(baseElevation(m.model, x, y, "rock1"), 200.0, 0.5) << x;
      EXPECT_NEAR(baseElevation(m.model, x, y, "rock2"), 400.0, 0.5) << x;
    }
  }
}

TEST(PeerModels, Model6EverythingAbove701IsRock3)
{
  const auto m = gempyModel("model6_unconformity", "model6_surface_points.csv", "model6_orientations.csv",
    "rock1,rock2/rock3", {}, Cube);
  expectAllBuilt(m);
  ASSERT_EQ(m.interpretation.series.size(), 2u);
  for (double x = 0; x <= 1000; x += 100)
    for (double y : { 0.0, 500.0, 1000.0 })
    {
      EXPECT_NEAR(baseElevation(m.model, x, y, "rock3"), 701.0, 0.5) << x;
      for (double z : { 705.0, 800.0, 1000.0 })
        EXPECT_EQ(rockName(m.model, Point3(x, y, z)), "rock3");
      EXPECT_NE(rockName(m.model, Point3(x, y, 695)), "rock3");
    }
  // The older series is an anticline cut by the unconformity.
  EXPECT_GT(baseElevation(m.model, 500, 500, "rock1"), baseElevation(m.model, 100, 500, "rock1") + 50);
}

TEST(PeerModels, ShareOfContactObservationsHonoured)
{
  std::cout << "share of contact observations honoured (rock just above = label, just below = next older):\n";
  for (const auto& c : peerCases())
  {
    const auto m = gempyModel(c.dir, c.points, c.orientations, c.column, c.faults, c.bounds);
    for (const auto& s : m.report.series)
      EXPECT_TRUE(s.built) << c.dir << ": " << s.message;
    const double step = 1e-4 * (m.model.box().max - m.model.box().min).maxCoeff();
    const ContactHonour h = honouredContacts(m.model, m.document, step);
    std::cout << "  " << std::left << std::setw(31) << c.dir << h.honoured << "/" << h.observations << " = "
              << std::fixed << std::setprecision(1) << 100.0 * h.share() << "%\n";
    EXPECT_GE(h.share(), c.atLeast) << c.dir;
  }
  {
    const MapDocument doc = importLoop(Peers + "loopstructural_geological_map", true);
    const auto m = buildModel(doc);
    for (const auto& s : m.report.series)
      EXPECT_TRUE(s.built) << s.message;
    const double step = 1e-4 * (m.model.box().max - m.model.box().min).maxCoeff();
    const ContactHonour h = honouredContacts(m.model, m.document, step);
    std::cout << "  " << std::left << std::setw(31) << "loopstructural_geological_map" << h.honoured << "/"
              << h.observations << " = " << std::fixed << std::setprecision(1) << 100.0 * h.share() << "% ("
              << h.outside << " more lie outside the model box)\n";
    EXPECT_GE(h.share(), 0.95);
  }
}

TEST(PeerModels, RockSolidsAreClosedAndTileTheBox)
{
  // The exact sets on data the bundled maps do not cover: GemPy's models,
  // with horizontal contacts through the grid's nodes (model 1 and 6: a
  // term below an iso-value is the complement of the one above, so the
  // rocks part exactly there), and the Hamersley map with its six faults,
  // whose functions coincide across blocks where a fault does not displace
  // them. RockSolids tilts such classes apart by 1e-8 of their range: the
  // rocks are closed and tile the box, but where a contact crosses such a
  // fault it steps by that much, in needle triangles (Hamersley: about
  // 1 000 a rock at 40 x 40 x 16; before the tilt, points 1e19 m away and
  // open surfaces). Marching tetrahedra on the minimum of the terms filled
  // 92.6% of the Hamersley box and 99.9% of model 6's.
  std::vector<BuiltModel> models;
  std::vector<std::string> names;
  for (const auto& c : peerCases())
  {
    models.push_back(gempyModel(c.dir, c.points, c.orientations, c.column, c.faults, c.bounds));
    names.push_back(c.dir);
  }
  models.push_back(buildModel(importLoop(Peers + "loopstructural_geological_map", true)));
  names.push_back("loopstructural_geological_map");
  for (std::size_t k = 0; k < models.size(); ++k)
  {
    const bool hamersley = k + 1 == models.size();
    const GeologicModel& model = models[k].model;
    RockSolidsOptions options;
    options.nx = 40, options.ny = 40, options.nz = 16;
    const auto solids = rockSolids(model, options, threadedFor);
    EXPECT_FALSE(solids.empty()) << names[k];
    double total = 0;
    for (const auto& s : solids)
    {
      expectClosedAndOriented(s.mesh, names[k] + " " + model.rockNames()[static_cast<std::size_t>(s.rock)], !hamersley);
      if (hamersley)
        EXPECT_LT(flatTriangles(s.mesh), s.mesh.triangles.size() / 10) << model.rockNames()[static_cast<std::size_t>(s.rock)];
      const Box3& box = model.box();
      std::size_t beyond = 0;
      for (const Point3& p : s.mesh.points)
        beyond += (p - p.cwiseMax(box.min).cwiseMin(box.max)).norm() > 1e-9 * (box.max - box.min).norm();
      EXPECT_EQ(beyond, 0u) << names[k] << ": points beyond the box";
      total += s.volume;
    }
    EXPECT_NEAR(total, boxVolume(model), 1e-9 * boxVolume(model)) << names[k];
  }
}

TEST(PeerModels, EveryFaultAtOnceIsEachFaultAloneBitForBit)
{
  // The fault blocks take every fault at a ghost in one pass, each fault's
  // restoration made once for the older ones (GeologicModel::faultsInBlock);
  // what they give must be what faultInBlock gives for each fault alone,
  // exactly: the six faults of the Hamersley map, in every block, at points
  // all over the box.
  const BuiltModel m = buildModel(importLoop(Peers + "loopstructural_geological_map", true));
  const GeologicModel& model = m.model;
  const std::size_t faults = model.faults().size();
  ASSERT_EQ(faults, 6u);
  const Box3& box = model.box();
  std::size_t mismatches = 0, compared = 0, restored = 0;
  std::vector<double> together(faults);
  for (int k = 0; k < 200; ++k)
  {
    // (A low-discrepancy spread of points over the box.)
    const Eigen::Array3d t(std::fmod(0.5 + 0.618034 * k, 1.0), std::fmod(0.5 + 0.754878 * k, 1.0), std::fmod(0.5 + 0.569840 * k, 1.0));
    const Point3 x = box.min.array() + t * (box.max - box.min).array();
    for (std::uint64_t mask = 0; mask < (std::uint64_t(1) << faults); ++mask)
    {
      model.faultsInBlock(x, mask, together.data());
      for (std::size_t f = 0; f < faults; ++f)
      {
        const double alone = model.faultInBlock(static_cast<int>(f), x, mask, nullptr);
        mismatches += !(together[f] == alone);
        ++compared;
        // (Where an older fault's value differs from that at x itself, the
        // younger faults' restorations moved the point: the chain is tested.)
        restored += f > 0 && alone != model.faults()[f].surface().value(x);
      }
    }
  }
  EXPECT_EQ(mismatches, 0u) << "of " << compared;
  EXPECT_GT(restored, compared / 4);
}
