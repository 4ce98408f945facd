// Rock solids: every rock a closed, 2-manifold, outward surface; the volumes
// tile the model box to rounding; a planar dip gives the analytic volumes;
// CSG edges are sharp (vertices on the crease of the contact and the map
// surface); every vertex lies on the model's surfaces; faults give closed
// blocks; a wedge thinner than the grid keeps its edge.
#include "MapDocumentIO.h"
#include "ModelProbes.h"
#include "PolylineCut.h"
#include "RockSolids.h"
#include "SolidProbes.h"
#include "TextFile.h"
#include "ThreadedFor.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <iomanip>
#include <iostream>

#include <cmath>
#include <map>

using namespace geosketch;
using namespace geosketch::testing;

namespace
{
/// Each rock's volume by rockAt at the centres of n x n x n cells of the box.
std::vector<double> classifiedVolumes(const GeologicModel& model, int n)
{
  std::vector<double> count(model.rockNames().size(), 0.0);
  const Point3 d = model.box().max - model.box().min;
  const double cell = d.x() * d.y() * d.z() / (double(n) * n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
      {
        const int r = model.rockAt(model.box().min + Point3((i + 0.5) * d.x() / n, (j + 0.5) * d.y() / n, (k + 0.5) * d.z() / n));
        if (r >= 0)
          count[static_cast<std::size_t>(r)] += cell;
      }
  return count;
}
}

TEST(RockSolids, PlanarDipTilesTheBoxWithTheAnalyticVolumes)
{
  const auto m = planarDipModel();
  RockSolidsOptions options;
  options.nx = 41, options.ny = 11, options.nz = 17;
  const auto solids = rockSolids(m.model, options);
  ASSERT_EQ(solids.size(), 2u);
  double total = 0;
  for (const auto& s : solids)
  {
    expectClosedAndOriented(s.mesh, m.model.rockNames()[static_cast<std::size_t>(s.rock)]);
    EXPECT_GT(s.volume, 0);
    total += s.volume;
  }
  EXPECT_NEAR(total, boxVolume(m.model), 1e-9 * boxVolume(m.model));
  // B: above the plane z = -(x - 500) tan 30 inside the box.
  const double b = std::tan(M_PI / 6) * 500 * 500 / 2 * 1000;
  const auto& B = solids[1].rock == m.model.rockIndex("B") ? solids[1] : solids[0];
  EXPECT_NEAR(B.volume, b, 2e-4 * b);
  // The crease where the contact meets the map surface is sharp: vertices
  // lie on both (x = 500, z = 0), but for the push that keeps the contact
  // off the grid's nodes (it passes through them there): 1e-3 of the
  // values' largest difference to a neighbour, 1.7e-3 of the 25 m spacing
  // along x here.
  int onCrease = 0;
  for (const auto& p : B.mesh.points)
    onCrease += std::abs(p.z()) < 1e-9 && std::abs(p.x() - 500) <= 25 * 4e-3;
  EXPECT_GE(onCrease, 5);
}

TEST(RockSolids, AVerticalCutKeepsTheLeftWithAFlatSection)
{
  // The planar dip cut along x = 710, drawn northward: the east (its right)
  // is removed; both rocks stay closed with a face on x = 710 and keep their
  // analytic volumes.
  const auto m = planarDipModel();
  const PolylineCut cut({ Point2(710, 0), Point2(710, 1000) });
  RockSolidsOptions options;
  options.nx = 41, options.ny = 11, options.nz = 17;
  options.cut = [&](const Point3& x, Eigen::Vector3d* g) { return cut.value(x, g); };
  const auto solids = rockSolids(m.model, options);
  ASSERT_EQ(solids.size(), 2u);
  const double kept = 710.0 * 1000 * 400;
  const double b = std::tan(M_PI / 6) * 210 * 210 / 2 * 1000;
  double total = 0;
  for (const auto& s : solids)
  {
    expectClosedAndOriented(s.mesh, m.model.rockNames()[static_cast<std::size_t>(s.rock)]);
    for (const auto& p : s.mesh.points)
      ASSERT_LE(p.x(), 710 + 1e-9);
    total += s.volume;
  }
  EXPECT_NEAR(total, kept, 1e-9 * kept);
  const auto& B = solids[1].rock == m.model.rockIndex("B") ? solids[1] : solids[0];
  EXPECT_NEAR(B.volume, b, 2e-4 * b);
  // The section is flat: on x = 710.
  int onSection = 0;
  for (const auto& p : B.mesh.points)
    onSection += std::abs(p.x() - 710) < 1e-9;
  EXPECT_GT(onSection, 20);
}

TEST(RockSolids, NarrowBandSamplingChangesNothing)
{
  // The narrow band samples every function exactly where it changes sign
  // and next to that, so the surfaces are those of exact sampling: the same
  // points and triangles, the volumes to rounding.
  const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig14-complex.json"));
  RockSolidsOptions options;
  options.nx = 50, options.ny = 50, options.nz = 18;
  RockSolidsReport band, all;
  const auto a = rockSolids(m.model, options, sequentialFor, &band);
  options.coarseStep = 1;
  const auto b = rockSolids(m.model, options, sequentialFor, &all);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    ASSERT_EQ(a[k].mesh.points.size(), b[k].mesh.points.size());
    EXPECT_EQ(a[k].mesh.triangles, b[k].mesh.triangles);
    double moved = 0;
    for (std::size_t p = 0; p < a[k].mesh.points.size(); ++p)
      moved = std::max(moved, (a[k].mesh.points[p] - b[k].mesh.points[p]).norm());
    EXPECT_LT(moved, 1e-6) << m.model.rockNames()[static_cast<std::size_t>(a[k].rock)];
    EXPECT_NEAR(a[k].volume, b[k].volume, 1e-9 * a[k].volume);
  }
  EXPECT_EQ(all.interpolated, 0u);
  EXPECT_LT(band.exact, all.exact);
}

TEST(RockSolids, FaultedAndUnconformableMapsGiveClosedSolidsThatTileTheBox)
{
  // The issue asks for the box within 0.5%; the rocks share their
  // contacts exactly (one function each side) and meet the faults and the
  // box exactly, so they tile it to rounding.
  for (const char* file : { "fig10-normal-fault.json", "fig10-reverse-fault.json", "fig11-unconformity-step3.json", "fig14-complex.json" })
  {
    const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/" + file));
    const RockSolidsOptions options; // the default resolution of `build`, 100 x 100 x 36
    const auto solids = rockSolids(m.model, options);
    EXPECT_EQ(solids.size(), m.model.rockNames().size()) << file;
    double total = 0;
    for (const auto& s : solids)
    {
      expectClosedAndOriented(s.mesh, std::string(file) + " " + m.model.rockNames()[static_cast<std::size_t>(s.rock)]);
      total += s.volume;
    }
    EXPECT_NEAR(total, boxVolume(m.model), 1e-9 * boxVolume(m.model)) << file;
    // Each rock's volume against a count of rockAt at cell centres.
    const std::vector<double> count = classifiedVolumes(m.model, 40);
    for (const auto& s : solids)
      EXPECT_NEAR(s.volume, count[static_cast<std::size_t>(s.rock)], 0.02 * boxVolume(m.model))
        << file << " " << m.model.rockNames()[static_cast<std::size_t>(s.rock)];
  }
}

TEST(RockSolids, TheBoxFacesAndEdgesAreExact)
{
  // The solids end exactly on the faces of the model box (no vertex beyond
  // it, the vertices on a face exactly on its plane), and the box's edges
  // and corners are sharp: vertices on each edge of the box (on two faces
  // at once) and at its eight corners.
  const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig09-dome.json"));
  RockSolidsOptions options;
  options.nx = 30, options.ny = 26, options.nz = 12;
  const auto solids = rockSolids(m.model, options);
  const Box3& box = m.model.box();
  int beyond = 0, corners = 0, onEdges = 0;
  for (const auto& s : solids)
    for (const auto& p : s.mesh.points)
    {
      int faces = 0;
      for (int a = 0; a < 3; ++a)
      {
        beyond += p(a) < box.min(a) || p(a) > box.max(a);
        faces += p(a) == box.min(a) || p(a) == box.max(a);
      }
      onEdges += faces == 2;
      corners += faces == 3;
    }
  EXPECT_EQ(beyond, 0);
  EXPECT_GE(corners, 8); // each corner in one rock at least
  EXPECT_GE(onEdges, 2 * (options.nx + options.ny + options.nz));
}

TEST(RockSolids, EveryVertexLiesOnTheModelsSurfaces)
{
  // Every vertex lies on a contact, an unconformity, a fault or a face of
  // the box, exactly for the functions' interpolants: so within their
  // interpolation error of the model's own surfaces, the creases (where a
  // contact meets another surface) included. The distance is |f - v| / |grad f|
  // to the nearest of them, in the vertex's fault block or (on a fault)
  // the one across it; in spacings.
  for (const char* file : { "fig14-complex.json", "fig11-unconformity-step3.json", "fig10-normal-fault.json" })
  {
    const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/" + file));
    const GeologicModel& model = m.model;
    RockSolidsOptions options;
    options.nx = 50, options.ny = 50, options.nz = 18;
    const auto solids = rockSolids(model, options, threadedFor);
    const Point3 e = model.box().max - model.box().min;
    const double h = std::min({ e.x() / (options.nx - 1), e.y() / (options.ny - 1), e.z() / (options.nz - 1) });
    auto distance = [&](const Point3& x)
    {
      double d = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a)
        d = std::min({ d, std::abs(x(a) - model.box().min(a)), std::abs(x(a) - model.box().max(a)) });
      std::vector<std::uint64_t> masks{ model.blockOf(x) };
      for (std::size_t f = 0; f < model.faults().size(); ++f)
        masks.push_back(masks[0] ^ (std::uint64_t(1) << f));
      for (const std::uint64_t mask : masks)
      {
        for (std::size_t f = 0; f < model.faults().size(); ++f)
        {
          Eigen::Vector3d g;
          const double v = model.faultInBlock(static_cast<int>(f), x, mask, &g);
          d = std::min(d, std::abs(v) / g.norm());
        }
        for (int r = 0; r < static_cast<int>(model.rockNames().size()); ++r)
        {
          const int s = model.seriesOfRock(r);
          const double iso = model.surfaceValue(s, model.ageOfRock(r));
          if (!model.seriesBuilt(s) || !std::isfinite(iso))
            continue;
          Eigen::Vector3d g;
          const double v = model.seriesInBlock(s, x, mask, &g);
          d = std::min(d, std::abs(v - iso) / g.norm());
        }
      }
      return d / h;
    };
    double largest = 0, sum = 0;
    std::size_t count = 0, far = 0;
    for (const auto& solid : solids)
      for (const Point3& x : solid.mesh.points)
      {
        const double d = distance(x);
        largest = std::max(largest, d);
        sum += d;
        far += d > 0.05;
        ++count;
      }
    std::cout << std::defaultfloat << std::setprecision(3) << file << ": vertices' distance from the surfaces, mean " << sum / static_cast<double>(count) << ", largest " << largest
              << " spacings; " << far << " of " << count << " beyond 0.05\n";
    EXPECT_LT(sum / static_cast<double>(count), 0.01) << file;
    EXPECT_LT(largest, 0.25) << file;
  }
}

TEST(RockSolids, ThreadsDoNotChangeTheSolids)
{
  // The points are numbered layer of voxels by layer, whatever thread made
  // them: two builds of one map are the same.
  const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig14-complex.json"));
  RockSolidsOptions options;
  options.nx = 100, options.ny = 100, options.nz = 36;
  const auto one = rockSolids(m.model, options, sequentialFor);
  const auto four = rockSolids(m.model, options, geosketch::testing::threadedFor);
  ASSERT_EQ(one.size(), four.size());
  for (std::size_t k = 0; k < one.size(); ++k)
  {
    EXPECT_EQ(one[k].mesh.triangles, four[k].mesh.triangles) << one[k].rock;
    EXPECT_TRUE(one[k].mesh.points == four[k].mesh.points) << one[k].rock;
  }
}

TEST(RockSolids, AWedgeThinnerThanTheGridKeepsItsEdge)
{
  // Fig. 11 step 3: the limestone thins out against the unconformity at a
  // low angle, thinner than the grid over several voxels. Marching
  // tetrahedra on the minimum of its terms lost it node by node (a toothed
  // edge, 0.12% of its volume at 50 x 50 x 18); found exactly for the
  // interpolants it keeps its edge, and its volume at 50 x 50 x 18 is that
  // at 100 x 100 x 36 to 1e-5 (a second-order error). The points of its
  // pinch-out lie on both surfaces: within 3% of the spacing of its base on
  // average (0.1 of it with the minimum), the rest of the way being the
  // interpolants' own error.
  const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig11-unconformity-step3.json"));
  const int limestone = m.model.rockIndex("Limestone");
  const int series = m.model.seriesOfRock(limestone);
  const double base = m.model.surfaceValue(series, m.model.ageOfRock(limestone));
  int younger = -1;
  for (int t : m.model.seriesByAge())
    if (t != series && !m.model.seriesIsOldest(t))
      younger = t;
  ASSERT_GE(younger, 0);
  auto build = [&](int nx, int ny, int nz, double* h)
  {
    RockSolidsOptions options;
    options.nx = nx, options.ny = ny, options.nz = nz;
    const Point3 e = m.model.box().max - m.model.box().min;
    *h = std::min({ e.x() / (nx - 1), e.y() / (ny - 1), e.z() / (nz - 1) });
    for (auto& s : rockSolids(m.model, options))
      if (s.rock == limestone)
        return s;
    return RockSolid{};
  };
  // The mean distance (in spacings) from the limestone's base of the points
  // where its face on the unconformity ends near that base: the pinch-out.
  auto pinchOut = [&](const RockSolid& s, double h)
  {
    auto fromUnconformity = [&](const Point3& x)
    { return std::abs(m.model.seriesValue(younger, x) - m.model.surfaceValue(younger, 0)) / m.model.seriesGradient(younger, x).norm() / h; };
    auto fromBase = [&](const Point3& x)
    { return std::abs(m.model.seriesValue(series, x) - base) / m.model.seriesGradient(series, x).norm() / h; };
    std::vector<char> onUnconformity(s.mesh.triangles.size());
    for (std::size_t t = 0; t < s.mesh.triangles.size(); ++t)
    {
      bool all = true;
      for (std::int64_t v : s.mesh.triangles[t])
        all = all && fromUnconformity(s.mesh.points[static_cast<std::size_t>(v)]) < 1e-2;
      onUnconformity[t] = all;
    }
    std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::size_t>> edges;
    for (std::size_t t = 0; t < s.mesh.triangles.size(); ++t)
      for (std::size_t k = 0; k < 3; ++k)
      {
        const std::int64_t a = s.mesh.triangles[t][k], b = s.mesh.triangles[t][(k + 1) % 3];
        edges[{ std::min(a, b), std::max(a, b) }].push_back(t);
      }
    double sum = 0;
    std::size_t count = 0;
    for (const auto& [edge, triangles] : edges)
      if (triangles.size() == 2 && onUnconformity[triangles[0]] != onUnconformity[triangles[1]])
      {
        const double d = std::max(fromBase(s.mesh.points[static_cast<std::size_t>(edge.first)]),
          fromBase(s.mesh.points[static_cast<std::size_t>(edge.second)]));
        if (d < 0.5)
          sum += d, ++count;
      }
    EXPECT_GT(count, 20u);
    return sum / static_cast<double>(std::max<std::size_t>(count, 1));
  };
  double h50 = 0, h100 = 0;
  const RockSolid exact50 = build(50, 50, 18, &h50), exact100 = build(100, 100, 36, &h100);
  ASSERT_FALSE(exact50.mesh.triangles.empty());
  EXPECT_NEAR(exact50.volume, exact100.volume, 1e-5 * exact100.volume);
  EXPECT_LT(pinchOut(exact50, h50), 0.03);
}

TEST(RockSolids, AnOlderRootSeriesHasNoSolidAsItHasNoRock)
{
  // A contacts graph in unconnected parts has several root series; the
  // model's rock at a point looks from the youngest series down and stops at
  // the youngest root, so an older root's rocks are nowhere. Their solids
  // were meshed all the same, over the youngest root's, and the volumes
  // added up to 1.5 boxes (a fuzzer's case: base rock A and a lone contact
  // of B both roots, 400 x 400 x 80 far from the origin).
  std::vector<std::string> warnings;
  const auto m = buildModel(parseMapDocument(
    readTextFile(GEOSKETCH_TESTING_DATA_DIR "/FuzzCrashes/rocksolids-two-root-series.json"), "two-roots.json", &warnings));
  int roots = 0;
  for (std::size_t s = 0; s < m.model.numberOfSeries(); ++s)
    roots += m.model.seriesIsOldest(static_cast<int>(s));
  ASSERT_GE(roots, 2);
  RockSolidsOptions options;
  options.nx = options.ny = options.nz = 6;
  options.coarseStep = 1;
  const auto solids = rockSolids(m.model, options);
  double total = 0;
  const std::vector<double> count = classifiedVolumes(m.model, 30);
  for (const auto& s : solids)
  {
    const std::string& name = m.model.rockNames()[static_cast<std::size_t>(s.rock)];
    expectClosedAndOriented(s.mesh, name);
    EXPECT_GT(count[static_cast<std::size_t>(s.rock)], 0.0) << name << ": a solid of a rock found nowhere";
    total += s.volume;
  }
  EXPECT_NEAR(total, boxVolume(m.model), 1e-9 * boxVolume(m.model));
}

TEST(RockSolids, ARockThinnerThanTheKeptDistanceIsClosed)
{
  // A fuzzer's map: rock B is 2 cm thick (its series' surfaces 0 and 0.021
  // apart) under the box's top at 80 m a spacing, where both its
  // functions lie within 1e-3 of a spacing of 0 at the top's nodes. Its
  // solid had 6 edges without their opposite (CsgTetrahedra's
  // ABedThinnerThanTheKeptDistanceIsClosed).
  std::vector<std::string> warnings;
  const MapDocument doc = parseMapDocument(
    readTextFile(GEOSKETCH_TESTING_DATA_DIR "/FuzzCrashes/rocksolids-thin-rock-under-the-top.json"), "thin.json", &warnings);
  GeologicModelOptions modelOptions;
  modelOptions.contactSpacing = 0.05 * doc.map.bounds.diagonal(); // as the fuzzer builds it
  const GeologicModel model = GeologicModel::build(doc, interpretMap(doc), nullptr, modelOptions);
  RockSolidsOptions options;
  options.nx = options.ny = options.nz = 6;
  options.coarseStep = 1;
  const auto solids = rockSolids(model, options);
  bool thin = false;
  for (const auto& s : solids)
  {
    const std::string& name = model.rockNames()[static_cast<std::size_t>(s.rock)];
    expectClosedAndOriented(s.mesh, name, false);
    EXPECT_GT(s.volume, 0.0) << name;
    thin = thin || name == "B";
  }
  EXPECT_TRUE(thin) << "rock B has no solid";
}
