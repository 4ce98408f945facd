// Rock solids: every rock a closed, 2-manifold, outward surface; the volumes
// tile the model box; a planar dip gives the analytic volumes; CSG edges are
// sharp (vertices on the crease of the contact and the map surface); faults
// give closed blocks.
#include "MapDocumentIO.h"
#include "ModelProbes.h"
#include "PolylineCut.h"
#include "RockSolids.h"
#include "ThreadedFor.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <iostream>

#include <cmath>
#include <map>

using namespace geosketch;
using namespace geosketch::testing;

namespace
{
void expectClosedAndOriented(const TriangleMesh& m, const std::string& what)
{
  std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e)
      ++directed[{ t[e], t[(e + 1) % 3] }];
  int bad = 0;
  for (const auto& [edge, count] : directed)
    bad += count != 1 || directed.count({ edge.second, edge.first }) != 1;
  EXPECT_EQ(bad, 0) << what << ": edges not shared by exactly two oppositely oriented triangles";
  int degenerate = 0;
  for (const auto& t : m.triangles)
    degenerate += (m.points[t[1]] - m.points[t[0]]).cross(m.points[t[2]] - m.points[t[0]]).norm() < 1e-9;
  EXPECT_EQ(degenerate, 0) << what << ": degenerate triangles";
}

double boxVolume(const GeologicModel& model)
{
  const Point3 d = model.box().max - model.box().min;
  return d.x() * d.y() * d.z();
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
  EXPECT_NEAR(total, boxVolume(m.model), 0.005 * boxVolume(m.model));
  // B: above the plane z = -(x - 500) tan 30 inside the box.
  const double b = std::tan(M_PI / 6) * 500 * 500 / 2 * 1000;
  const auto& B = solids[1].rock == m.model.rockIndex("B") ? solids[1] : solids[0];
  EXPECT_NEAR(B.volume, b, 0.002 * boxVolume(m.model));
  // The crease where the contact meets the map surface is sharp: some
  // vertices lie on both (x = 500, z = 0), within the marching-tetrahedra
  // snap of an edge (1e-3 of the 25 m spacing: the contact passes through
  // grid nodes there).
  int onCrease = 0;
  for (const auto& p : B.mesh.points)
    onCrease += std::abs(p.z()) < 1e-6 && std::abs(p.x() - 500) <= 25 * MarchingTetrahedraSnap + 1e-9;
  EXPECT_GE(onCrease, 5);
}

TEST(RockSolids, AVerticalCutKeepsTheLeftWithAFlatSection)
{
  // The planar dip cut along x = 710, drawn northward: the east (its right)
  // is removed; both rocks stay closed with a face on x = 710 and keep their
  // analytic volumes (within 0.2% of the box, as uncut: the thin wedge where
  // the contact meets the map surface is what the sampling loses). (Not on a
  // grid plane: a node exactly on the cut gives its CSG field 0 there, and
  // the section then stops at that node layer; see solids.md.)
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
    // (Within the marching-tetrahedra snap of an edge: 1e-3 of the 25 m spacing.)
    for (const auto& p : s.mesh.points)
      ASSERT_LE(p.x(), 710 + 25 * MarchingTetrahedraSnap + 1e-9);
    total += s.volume;
  }
  EXPECT_NEAR(total, kept, 0.002 * boxVolume(m.model));
  const auto& B = solids[1].rock == m.model.rockIndex("B") ? solids[1] : solids[0];
  EXPECT_NEAR(B.volume, b, 0.002 * boxVolume(m.model));
  // The section is flat: every vertex within the snap of x = 710 or away from it.
  int onSection = 0;
  for (const auto& p : B.mesh.points)
    onSection += std::abs(p.x() - 710) < 25 * MarchingTetrahedraSnap + 1e-9;
  EXPECT_GT(onSection, 20);
}

TEST(RockSolids, NarrowBandSamplingChangesNothing)
{
  // Without crease splitting the surfaces are exactly those of exact
  // sampling: same sides everywhere, exact values at both ends of every
  // crossed edge. Crease splitting takes each vertex's surface from the
  // samples, so at vertices that lie on two surfaces at once (a contact
  // crossing a face of the box along the face) it may split other edges,
  // and a few split points may stay on their edges instead of projecting:
  // the volumes agree to 5e-4, the numbers of points to 1%.
  const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig14-complex.json"));
  for (const bool snap : { false, true })
  {
    RockSolidsOptions options;
    options.nx = 50, options.ny = 50, options.nz = 18;
    options.snap = snap;
    RockSolidsReport band, all;
    const auto a = rockSolids(m.model, options, sequentialFor, &band);
    options.coarseStep = 1;
    const auto b = rockSolids(m.model, options, sequentialFor, &all);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
    {
      if (snap)
      {
        const double n = static_cast<double>(b[k].mesh.points.size());
        EXPECT_NEAR(static_cast<double>(a[k].mesh.points.size()), n, 1e-2 * n);
      }
      else
      {
        ASSERT_EQ(a[k].mesh.points.size(), b[k].mesh.points.size());
        EXPECT_EQ(a[k].mesh.triangles, b[k].mesh.triangles);
        for (std::size_t p = 0; p < a[k].mesh.points.size(); ++p)
          ASSERT_LE((a[k].mesh.points[p] - b[k].mesh.points[p]).norm(), 1e-9 * a[k].volume) << p;
      }
      EXPECT_NEAR(a[k].volume, b[k].volume, (snap ? 5e-4 : 1e-12) * a[k].volume);
    }
    EXPECT_EQ(all.interpolated, 0u);
    EXPECT_LT(band.exact, all.exact);
  }
}

TEST(RockSolids, FaultedAndUnconformableMapsGiveClosedSolidsThatTileTheBox)
{
  // The issue asks for the box within 0.5%. Wedges thinner than the grid
  // spacing (a 25 m bed meeting the unconformity at a low angle) are lost to
  // the sampling: at the default resolution Fig. 14 fills 99.81% of the
  // box, Fig. 10 99.97% and Fig. 11 99.98%.
  for (const auto& [file, tolerance] : std::vector<std::pair<const char*, double>>{
         { "fig10-normal-fault.json", 0.001 }, { "fig11-unconformity-step3.json", 0.001 }, { "fig14-complex.json", 0.005 } })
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
    EXPECT_NEAR(total, boxVolume(m.model), tolerance * boxVolume(m.model)) << file;
    EXPECT_LT(total, boxVolume(m.model) * 1.001) << file; // no overlaps beyond the snapping
    // Each rock's volume against a count of rockAt at cell centres.
    std::vector<double> count(m.model.rockNames().size(), 0.0);
    const int n = 40;
    const Point3 d = m.model.box().max - m.model.box().min;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
        {
          const Point3 p = m.model.box().min + Point3((i + 0.5) * d.x() / n, (j + 0.5) * d.y() / n, (k + 0.5) * d.z() / n);
          const int r = m.model.rockAt(p);
          if (r >= 0)
            count[static_cast<std::size_t>(r)] += boxVolume(m.model) / (n * n * n);
        }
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

TEST(RockSolids, CreasePointsLieOnBothExactSurfaces)
{
  // Where a contact meets another surface (the map surface, an
  // unconformity, a fault) the solids have a sharp edge: the edges across
  // it are split at points on both exact surfaces, not rounded off by the
  // sampling. A split point goes part of the way, or stays on its edge,
  // where the whole way would fold a triangle (a crease passing close to a
  // vertex); shallow creases (a bed thinning out against the map surface)
  // need long moves and fold more often. Each projected point is on both
  // its exact surfaces to 2e-3 of the spacing (the projection stops when a
  // step moves less than 2e-3), and most points of the creases steeper
  // than 45 degrees end within 5% of the spacing of both surfaces: at
  // 50 x 50 x 18, 932 of 1356 in Fig. 14, 1230 of 1999 in Fig. 10 (Fig. 11
  // has two such: its unconformity is flat, its beds dip gently). The
  // others were pulled back because the whole way would fold a triangle or
  // push the surface through itself (SurfaceCrossings.h).
  std::size_t steep = 0, sharp = 0;
  for (const char* file : { "fig14-complex.json", "fig11-unconformity-step3.json", "fig10-normal-fault.json" })
  {
    const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/" + file));
    RockSolidsOptions options;
    options.nx = 50, options.ny = 50, options.nz = 18;
    options.measureCreases = true;
    RockSolidsReport report;
    const auto measured = rockSolids(m.model, options, sequentialFor, &report);
    // (Measuring changes nothing of the solids; unasked, it is not done.)
    options.measureCreases = false;
    RockSolidsReport unmeasured;
    const auto plain = rockSolids(m.model, options, sequentialFor, &unmeasured);
    EXPECT_EQ(unmeasured.creaseSplits, 0u) << file;
    ASSERT_EQ(plain.size(), measured.size()) << file;
    for (std::size_t b = 0; b < plain.size(); ++b)
    {
      EXPECT_EQ(plain[b].mesh.triangles, measured[b].mesh.triangles) << file;
      EXPECT_EQ(plain[b].mesh.points, measured[b].mesh.points) << file;
    }
    EXPECT_GT(report.creaseSplits, 100u) << file;
    // The surface's vertices lie on the terms they are on (within 10% of
    // the spacing), but for a few that a fold took back (FoldMending.h):
    // where marching tetrahedra interpolated the minimum across a fault's
    // two blocks, no term is near. (Fig. 14: 0.32% of the vertices; 0.75%
    // when folds were only taken back and kept their terms.)
    std::size_t points = 0;
    for (const auto& s : measured)
      points += s.mesh.points.size();
    EXPECT_LT(static_cast<double>(report.verticesOffTheirTerm), 5e-3 * static_cast<double>(points))
      << file << ": " << report.verticesOffTheirTerm << " of " << points;
    std::cout << file << ": " << report.verticesOffTheirTerm << " of " << points << " vertices off their term, " << report.foldFlips << " folds flipped\n";
    EXPECT_GE(10 * (report.creaseProjected + report.creasePartly), 4 * report.creaseSplits) << file;
    EXPECT_LT(report.creaseResidual, 2e-3) << file;
    steep += report.steepCreaseSplits;
    sharp += report.steepCreaseSharp;
  }
  EXPECT_GT(steep, 1000u);
  EXPECT_GE(static_cast<double>(sharp), 0.6 * static_cast<double>(steep)) << sharp << " of " << steep;
}

TEST(RockSolids, ThreadsDoNotChangeTheSolids)
{
  // Crease splitting pulls back what a moved piece crosses; which of
  // several crossed triangles that is must not depend on which thread finds
  // it first, or two builds of one map differ.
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

TEST(RockSolids, ExactCsgGivesClosedSolidsThatTileTheBoxToRounding)
{
  // The rocks' sets found exactly for the interpolants share their
  // contacts exactly (one function each side) and meet the faults and the
  // box exactly, so their volumes add up to the box's to rounding, not to
  // the 0.1-0.5% of marching tetrahedra on the minimum; each is closed and
  // 2-manifold, the same on any threads.
  for (const char* file : { "fig10-normal-fault.json", "fig10-reverse-fault.json", "fig11-unconformity-step3.json", "fig14-complex.json" })
  {
    const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/" + file));
    RockSolidsOptions options;
    options.nx = 50, options.ny = 50, options.nz = 18;
    options.exactCsg = true;
    const auto solids = rockSolids(m.model, options, threadedFor);
    EXPECT_EQ(solids.size(), m.model.rockNames().size()) << file;
    double total = 0;
    for (const auto& s : solids)
    {
      expectClosedAndOriented(s.mesh, std::string(file) + " " + m.model.rockNames()[static_cast<std::size_t>(s.rock)]);
      total += s.volume;
    }
    EXPECT_NEAR(total, boxVolume(m.model), 1e-9 * boxVolume(m.model)) << file;
    const auto again = rockSolids(m.model, options, sequentialFor);
    ASSERT_EQ(again.size(), solids.size());
    for (std::size_t k = 0; k < solids.size(); ++k)
    {
      EXPECT_EQ(again[k].mesh.triangles, solids[k].mesh.triangles) << file;
      EXPECT_TRUE(again[k].mesh.points == solids[k].mesh.points) << file;
    }
  }
}

TEST(RockSolids, ExactCsgKeepsAWedgeToItsEdge)
{
  // Fig. 11 step 3: the limestone thins out against the unconformity at a
  // low angle, thinner than the grid over several voxels. Marching
  // tetrahedra on the minimum lose it node by node (a toothed edge, 0.12%
  // of its volume at 50 x 50 x 18); found exactly for the interpolants it
  // keeps its edge, and its volume at 50 x 50 x 18 is that at 100 x 100 x 36
  // to 1e-5 (a second-order error). The points of its pinch-out lie on both
  // surfaces: within 3% of the spacing of its base on average (0.1 of it
  // without), the rest of the way being the interpolants' own error.
  const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig11-unconformity-step3.json"));
  const int limestone = m.model.rockIndex("Limestone");
  const int series = m.model.seriesOfRock(limestone);
  const double base = m.model.surfaceValue(series, m.model.ageOfRock(limestone));
  int younger = -1;
  for (int t : m.model.seriesByAge())
    if (t != series && !m.model.seriesIsOldest(t))
      younger = t;
  ASSERT_GE(younger, 0);
  auto build = [&](int nx, int ny, int nz, bool exact, double* h)
  {
    RockSolidsOptions options;
    options.nx = nx, options.ny = ny, options.nz = nz;
    options.exactCsg = exact;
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
  const RockSolid exact50 = build(50, 50, 18, true, &h50), exact100 = build(100, 100, 36, true, &h100);
  const RockSolid sampled50 = build(50, 50, 18, false, &h50);
  ASSERT_FALSE(exact50.mesh.triangles.empty());
  EXPECT_NEAR(exact50.volume, exact100.volume, 1e-5 * exact100.volume);
  EXPECT_GT(std::abs(sampled50.volume - exact100.volume), 5e-4 * exact100.volume); // (what the exact sets mend)
  EXPECT_LT(pinchOut(exact50, h50), 0.03);
  EXPECT_GT(pinchOut(sampled50, h50), 0.06);
}
