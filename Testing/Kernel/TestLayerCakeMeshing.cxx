// The section triangulated, extruded and textured: areas, volumes, blocks,
// closed solids, and the conformal map's quality, against hand-worked numbers.
#include "ConformalMap.h"
#include "ConstrainedTriangulation.h"
#include "LayerCakeModel.h"
#include "LayerCakeProbes.h"
#include "LayerSolids.h"
#include "LayerTexturing.h"
#include "LithologyPatterns.h"
#include "Lithology.h"
#include "SectionCurves.h"
#include "SectionMesh.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace geosketch;
using geosketch::testing::closedAndOriented;
using geosketch::testing::sectionWith;

namespace
{
struct Built
{
  LayerCakeModel model;
  SectionMesh mesh;
  SectionTexture texture;
  std::vector<LayerBlockSolid> solids;
};

Built build(const SectionDocument& document)
{
  Built b;
  b.model = buildLayerCake(document);
  b.mesh = refineOneToFour(meshSection(b.model));
  b.texture = textureSection(b.model, b.mesh);
  b.solids = extrudeBlocks(b.mesh, b.texture, document.section.depth, document.section.height);
  return b;
}

/// Every solid closed and its volume the area of its block times the depth.
void expectSolidsMatchAreas(const Built& b, const std::vector<double>& areas)
{
  std::vector<double> volume(b.model.layerCount(), 0.0);
  for (const LayerBlockSolid& s : b.solids)
  {
    EXPECT_TRUE(closedAndOriented(s)) << "layer " << s.layer << " block " << s.index;
    volume[s.layer] += enclosedVolume(s);
  }
  const std::vector<double> meshed = layerAreas(b.mesh, b.model.layerCount());
  ASSERT_EQ(areas.size(), volume.size());
  for (std::size_t k = 0; k < areas.size(); ++k)
  {
    EXPECT_NEAR(meshed[k], areas[k], 1e-6 * areas[k]) << "layer " << k;
    EXPECT_NEAR(volume[k], areas[k] * 600, 1e-6 * areas[k] * 600) << "layer " << k;
  }
}
}

TEST(LayerCakeMeshing, FoldedLayersHaveTheAreasOfTheirBoundaries)
{
  // Both boundaries lifted by a triangle 400 wide and 100 high (area 20 000).
  const Built b = build(sectionWith(R"(
    {"op": "boundary", "points": [[0, 100], [1000, 100]]},
    {"op": "boundary", "points": [[0, 200], [1000, 200]]},
    {"op": "fold", "points": [[300, 200], [500, 300], [700, 200]]})"));
  EXPECT_EQ(b.mesh.blocksPerLayer, (std::vector<int>{ 1, 1, 1 }));
  expectSolidsMatchAreas(b, { 100000 + 20000, 100000, 200000 - 20000 });
  // Neighbouring layers share the boundary's vertices: the whole section is one conforming mesh.
  for (std::size_t t = 0; t < b.mesh.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i)
      if (b.mesh.neighbors[t][i] < 0)
      {
        const Point2 a = b.mesh.points[b.mesh.triangles[t][(i + 1) % 3]];
        const Point2 c = b.mesh.points[b.mesh.triangles[t][(i + 2) % 3]];
        const bool onEdge = (a.x() == 0 && c.x() == 0) || (a.x() == 1000 && c.x() == 1000) ||
          (a.y() == 0 && c.y() == 0) || (a.y() == 400 && c.y() == 400);
        EXPECT_TRUE(onEdge) << "an open edge inside the section at " << a.transpose();
      }
}

TEST(LayerCakeMeshing, NormalFaultAreasAndBlocks)
{
  // Fault x = 600 - y / 2; the hanging wall (right) 53.67 lower. Areas by
  // integrating the footwall's width 600 - y/2 and the hanging wall's
  // 400 + y/2 over each layer's heights.
  const double down = 120.0 / std::sqrt(5.0);
  auto foot = [](double a, double b) { return 600 * (b - a) - (b * b - a * a) / 4; };
  auto hanging = [](double a, double b) { return 400 * (b - a) + (b * b - a * a) / 4; };
  auto area = [&](double f0, double f1, double h0, double h1) {
    auto clamp = [](double y) { return std::clamp(y, 0.0, 400.0); };
    return foot(clamp(f0), clamp(f1)) + hanging(clamp(h0), clamp(h1));
  };
  {
    const Built b = build(sectionWith(R"(
      {"op": "boundary", "points": [[0, 100], [1000, 100]]},
      {"op": "boundary", "points": [[0, 200], [1000, 200]]},
      {"op": "fault", "points": [[400, 400], [600, 0]], "force": [[700, 300], [760, 300]]})"));
    EXPECT_EQ(b.mesh.blocksPerLayer, (std::vector<int>{ 1, 1, 1 }));
    expectSolidsMatchAreas(b, { area(0, 100, 0, 100 - down), area(100, 200, 100 - down, 200 - down),
                                area(200, 400, 200 - down, 400) });
    // One block, but the texture is cut at the fault: two pieces per layer.
    std::set<int> pieces;
    for (std::size_t t = 0; t < b.mesh.triangles.size(); ++t)
      if (b.mesh.layer[t] == 1)
        pieces.insert(b.mesh.piece[t]);
    EXPECT_EQ(pieces.size(), 2u);
  }
  {
    // Layer 1 only 40 thick: the 53.67 drop separates it into two blocks.
    const Built b = build(sectionWith(R"(
      {"op": "boundary", "points": [[0, 100], [1000, 100]]},
      {"op": "boundary", "points": [[0, 140], [1000, 140]]},
      {"op": "fault", "points": [[400, 400], [600, 0]], "force": [[700, 300], [760, 300]]})"));
    EXPECT_EQ(b.mesh.blocksPerLayer, (std::vector<int>{ 1, 2, 1 }));
    ASSERT_EQ(b.solids.size(), 4u);
    EXPECT_EQ(b.solids[1].layer, 1);
    EXPECT_EQ(b.solids[1].index, 0);
    EXPECT_EQ(b.solids[2].index, 1);
    EXPECT_EQ(b.solids[2].blocks, 2);
    // Block 0 is the left (footwall) one: 100 <= y <= 140 left of the fault.
    EXPECT_NEAR(enclosedVolume(b.solids[1]), foot(100, 140) * 600, 1e-6 * foot(100, 140) * 600);
    expectSolidsMatchAreas(b, { area(0, 100, 0, 100 - down), area(100, 140, 100 - down, 140 - down),
                                area(140, 400, 140 - down, 400) });
  }
}

TEST(LayerCakeMeshing, ReverseAndBlindFaultsGiveClosedSolidsOfTheRightVolume)
{
  // Reverse, 2:1, up 53.67: the hanging wall overhangs the footwall. The
  // section's total area is kept and every layer is closed.
  for (const char* force : { R"([[760, 300], [700, 300]])", R"([[700, 300], [760, 300]])" })
  {
    const Built b = build(sectionWith(std::string(R"(
      {"op": "boundary", "points": [[0, 100], [1000, 100]]},
      {"op": "boundary", "points": [[0, 200], [1000, 200]]},
      {"op": "fault", "points": [[400, 400], [600, 0]], "force": )") + force + "}"));
    double total = 0;
    for (const LayerBlockSolid& s : b.solids)
    {
      EXPECT_TRUE(closedAndOriented(s));
      total += enclosedVolume(s);
    }
    EXPECT_NEAR(total, 1000.0 * 400 * 600, 1e-6 * 1000.0 * 400 * 600);
  }
  const Built blind = build(sectionWith(R"(
    {"op": "boundary", "points": [[0, 100], [1000, 100]]},
    {"op": "boundary", "points": [[0, 200], [1000, 200]]},
    {"op": "boundary", "points": [[0, 300], [1000, 300]]},
    {"op": "fault", "points": [[525, 50], [425, 250]], "force": [[800, 150], [790, 130]]})"));
  EXPECT_EQ(blind.mesh.blocksPerLayer, (std::vector<int>{ 1, 1, 1, 1 }));
  for (const LayerBlockSolid& s : blind.solids)
    EXPECT_TRUE(closedAndOriented(s));
  // The top layer is untouched: 100 * 1000.
  const std::vector<double> areas = layerAreas(blind.mesh, 4);
  EXPECT_NEAR(areas[3], 100000, 1e-6 * 100000);
}

TEST(ConformalMap, TwoPinsReproduceASimilarity)
{
  // A 4 x 4 grid pinned at two corners mapped by a rotation and a scale.
  std::vector<Point2> points;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i)
      points.emplace_back(i, j + 0.3 * i);
  std::vector<std::array<int, 3>> triangles;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
    {
      const int a = j * 5 + i;
      triangles.push_back({ a, a + 1, a + 6 });
      triangles.push_back({ a, a + 6, a + 5 });
    }
  const Eigen::Matrix2d similarity = 2.0 * Eigen::Rotation2Dd(0.4).toRotationMatrix();
  const Point2 shift(5, -1);
  const std::vector<Point2> uv =
    leastSquaresConformalMap(points, triangles, { 0, 24 }, { shift + similarity * points[0], shift + similarity * points[24] });
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_NEAR((uv[i] - (shift + similarity * points[i])).norm(), 0, 1e-9) << i;
  EXPECT_THROW(leastSquaresConformalMap(points, triangles, { 0 }, { Point2(0, 0) }), std::invalid_argument);
}

TEST(ConformalMap, StronglyFoldedLayerIsMappedWithLittleDistortion)
{
  // Two boundaries 80 apart folded by a sine of amplitude 120 and wavelength
  // 400 (limbs dipping up to 62 degrees).
  std::string fold = R"({"op": "fold", "points": [)";
  for (int x = 100; x <= 900; x += 10)
    fold += (x > 100 ? ", [" : "[") + std::to_string(x) + ", " +
      std::to_string(200 + 120 * std::sin(2 * 3.14159265358979 * (x - 100) / 400)) + "]";
  fold += "]}";
  const Built b = build(sectionWith(R"(
    {"op": "boundary", "points": [[0, 160], [1000, 160]]},
    {"op": "boundary", "points": [[0, 240], [1000, 240]]}, )" + fold));
  ASSERT_TRUE(b.model.strokes.back().accepted) << b.model.strokes.back().message;
  std::vector<std::array<int, 3>> layer;
  std::vector<std::array<Point2, 3>> uv;
  for (std::size_t t = 0; t < b.mesh.triangles.size(); ++t)
    if (b.mesh.layer[t] == 1)
    {
      layer.push_back(b.mesh.triangles[t]);
      uv.push_back(b.texture.uv[t]);
    }
  const AngleDistortion d = angleDistortion(b.mesh.points, layer, uv);
  RecordProperty("MeanAngleDistortionDegrees", std::to_string(d.mean));
  std::cout << "folded layer: " << d.triangles << " triangles, mean angle distortion " << d.mean
            << " degrees, largest " << d.largest << ", flipped " << d.flipped << "\n";
  EXPECT_EQ(b.texture.levelPieces, 0);
  EXPECT_EQ(d.flipped, 0);
  EXPECT_LT(d.mean, 2.0);
  // The paper's pinning (u by arc length along both boundaries too) for
  // comparison: it shears the pattern where the layer thins.
  SectionTextureOptions paper;
  paper.arcLengthPins = true;
  const SectionTexture sheared = textureSection(b.model, b.mesh, paper);
  std::vector<std::array<Point2, 3>> uvPaper;
  for (std::size_t t = 0; t < b.mesh.triangles.size(); ++t)
    if (b.mesh.layer[t] == 1)
      uvPaper.push_back(sheared.uv[t]);
  const AngleDistortion dp = angleDistortion(b.mesh.points, layer, uvPaper);
  std::cout << "with the whole outline pinned by arc length: mean " << dp.mean << " degrees, largest " << dp.largest
            << ", flipped " << dp.flipped << "\n";
  EXPECT_GT(dp.mean, d.mean);
  // The pattern follows the layer: v is 0 on the bottom boundary, its
  // thickness on the top (the strip's area over its mean length).
  for (std::size_t t = 0; t < layer.size(); ++t)
    for (int i = 0; i < 3; ++i)
    {
      const Point2 p = b.mesh.points[layer[t][i]];
      if (std::abs(p.x() - 500) < 1e-9)
        EXPECT_TRUE(uv[t][i].y() > -1e-6 && uv[t][i].y() < 120) << p.transpose() << " -> " << uv[t][i].transpose();
    }
}

TEST(ConformalMap, OneLevelGuideGivesALevelPattern)
{
  // A folded layer with a level texture stroke: the strip between its copies
  // is a rectangle, whose map is the identity up to a shift.
  const Built b = build(sectionWith(R"(
    {"op": "boundary", "points": [[0, 100], [1000, 100]]},
    {"op": "boundary", "points": [[0, 200], [1000, 200]]},
    {"op": "fold", "points": [[300, 200], [500, 300], [700, 200]]},
    {"op": "texture", "layer": 1, "guides": [[[100, 250], [900, 250]]]})"));
  ASSERT_EQ(b.model.textures.size(), 1u);
  for (std::size_t t = 0; t < b.mesh.triangles.size(); ++t)
  {
    if (b.mesh.layer[t] != 1)
      continue;
    for (int i = 0; i < 3; ++i)
    {
      const Point2 p = b.mesh.points[b.mesh.triangles[t][i]];
      // The strip runs from y = 100 (below the layer's lowest point) to 300.
      EXPECT_NEAR(b.texture.uv[t][i].x(), p.x(), 1e-6);
      EXPECT_NEAR(b.texture.uv[t][i].y(), p.y() - 100, 1e-6);
    }
  }
}

TEST(LithologyPatterns, EveryNameGivesItsOwnTileOfLineWork)
{
  std::set<std::vector<std::uint8_t>> seen;
  for (const std::string& name : lithologyNames())
  {
    const PatternImage image = lithologyPattern(name, { 0.9, 0.8, 0.6 }, 128);
    ASSERT_EQ(image.size, 128);
    ASSERT_EQ(image.rgb.size(), 128u * 128 * 3);
    std::size_t dark = 0;
    for (int y = 0; y < 128; ++y)
      for (int x = 0; x < 128; ++x)
        dark += image.at(x, y)[0] < 128;
    const double fraction = dark / (128.0 * 128.0);
    if (name == "coal")
      EXPECT_EQ(fraction, 1.0);
    else
    {
      EXPECT_GT(fraction, 0.01) << name;
      EXPECT_LT(fraction, 0.45) << name;
    }
    EXPECT_TRUE(seen.insert(image.rgb).second) << name << " looks like another pattern";
    // The background is the rock's colour: the brightest pixel is (230, 204, 153).
    if (name != "coal")
      EXPECT_EQ(*std::max_element(image.rgb.begin(), image.rgb.end()), 230) << name;
  }
  EXPECT_THROW(lithologyPattern("marble", { 1, 1, 1 }), std::invalid_argument);
}

TEST(LithologyPatterns, TilesWrapAround)
{
  // A tile's left column continues its right one: the same dark rows cross the seam.
  const PatternImage image = lithologyPattern("mudstone", { 1, 1, 1 }, 128);
  for (int y = 0; y < 128; ++y)
    EXPECT_NEAR(image.at(0, y)[0], image.at(127, y)[0], 1) << y;
}

TEST(ConformalMap, AStripWhoseGuidesCrossIsStillMapped)
{
  // Crossing guides bound two strips that touch at a point: the map falls
  // back to level pins on the part the pins miss instead of failing.
  const Polyline2 bottom{ Point2(0, 140), Point2(500, 175), Point2(1000, 200) };
  const Polyline2 top{ Point2(0, 28), Point2(500, 245), Point2(1000, 220) };
  StripMap strip;
  EXPECT_NO_THROW(strip = mapStrip(bottom, top, 1000, 30, 0.1));
  ASSERT_EQ(strip.uv.size(), strip.mesh.points.size());
  for (const Point2& uv : strip.uv)
    EXPECT_TRUE(std::isfinite(uv.x()) && std::isfinite(uv.y()));
}

TEST(ConstrainedTriangulation, ConstraintsOnOneLineBoundNothing)
{
  // (Found by FuzzLayerCake: Testing/Data/FuzzCrashes/layercake-boundary-on-top-edge.json.)
  // Two copies of a level line (a strip of no area): the triangulation is one
  // dimensional, which CGAL's mesher must not be given.
  const Polyline2 line{ Point2(0, 200), Point2(400, 200), Point2(1000, 200) };
  PlanarMesh mesh;
  EXPECT_NO_THROW(mesh = triangulateDomain({ line, line, { line.front(), line.front() } }, 30));
  EXPECT_TRUE(mesh.triangles.empty());
  EXPECT_TRUE(mesh.points.empty());
  const StripMap strip = mapStrip(line, line, 1000, 30, 0.1);
  EXPECT_TRUE(strip.mesh.triangles.empty());
}

TEST(LayerCakeMeshing, BoundariesOnAndAboveTheTopEdgeLeaveEmptyLayers)
{
  // (Found by FuzzLayerCake: Testing/Data/FuzzCrashes/layercake-boundary-on-top-edge.json.)
  // Boundary 1 lies on the top edge, boundary 2 above the section, and the
  // fold lifts both further: layers 2 and 3 hold nothing, and the texture
  // stroke of layer 3 has a strip of no area (its copies meet at the top).
  const Built b = build(sectionWith(R"(
    {"op": "boundary", "points": [[0, 250], [1000, 250]]},
    {"op": "boundary", "points": [[0, 400], [1000, 400]]},
    {"op": "boundary", "points": [[0, 480], [1000, 480]]},
    {"op": "fold", "points": [[100, 5], [300, 90], [500, 130], [700, 90], [900, 0]]},
    {"op": "texture", "layer": 3, "guides": [[[0, 580], [1000, 580]]]})"));
  for (const SectionStrokeOutcome& s : b.model.strokes)
    EXPECT_TRUE(s.accepted) << s.index << ": " << s.message;
  const std::vector<double> areas = layerAreas(b.mesh, b.model.layerCount());
  ASSERT_EQ(areas.size(), 4u);
  EXPECT_EQ(areas[2], 0.0);
  EXPECT_EQ(areas[3], 0.0);
  EXPECT_NEAR(areas[0] + areas[1], 1000.0 * 400.0, 1e-6 * 1000 * 400);
  // The fold lifts boundary 0 (250 at the ends of the stroke's chord) into
  // layer 1's place: layer 1 is thinner than the 150 it started with.
  EXPECT_GT(areas[0], 250.0 * 1000);
  EXPECT_GT(areas[1], 0.0);
  double volume = 0;
  for (const LayerBlockSolid& s : b.solids)
  {
    EXPECT_TRUE(closedAndOriented(s)) << "layer " << s.layer << " block " << s.index;
    EXPECT_LT(s.layer, 2);
    volume += enclosedVolume(s);
  }
  EXPECT_NEAR(volume, 1000.0 * 400 * 600, 1e-6 * 1000 * 400 * 600);
}

TEST(ConformalMap, GuidesThatCoincideGuideNothing)
{
  // Two guides drawn on top of each other touch everywhere (so they do not
  // cross) but bound no strip: the layer is mapped as if unguided.
  const std::string strokes = R"(
    {"op": "boundary", "points": [[0, 100], [1000, 100]]},
    {"op": "boundary", "points": [[0, 200], [1000, 200]]},
    {"op": "fold", "points": [[300, 200], [500, 300], [700, 200]]})";
  const Built guided = build(sectionWith(strokes + R"(,
    {"op": "texture", "layer": 1, "guides": [[[0, 150], [1000, 160]], [[0, 150], [1000, 160]]]})"));
  const Built plain = build(sectionWith(strokes));
  ASSERT_TRUE(guided.model.strokes[3].accepted) << guided.model.strokes[3].message;
  ASSERT_EQ(guided.mesh.triangles.size(), plain.mesh.triangles.size());
  for (std::size_t t = 0; t < guided.mesh.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(guided.texture.uv[t][i], plain.texture.uv[t][i]) << t;
}

TEST(ConstrainedTriangulation, CurvesCloserThanTheJoinDistanceAreMadeOne)
{
  // Line 1 runs 0.5 above line 0 with its vertices elsewhere; joined within 1
  // they coincide, on line 0's shape (earlier lines keep theirs).
  const Polyline2 first{ Point2(0, 100), Point2(300, 100), Point2(600, 130), Point2(1000, 130) };
  std::vector<Polyline2> lines{ first,
    { Point2(0, 100.5), Point2(150, 100.5), Point2(299, 100.5), Point2(450, 115.5), Point2(601, 130.5),
      Point2(800, 130.5), Point2(1000, 130.5) } };
  snapConstraints(lines, 1e-9, 1.0);
  EXPECT_EQ(lines[0], lines[1]);
  for (const Point2& p : first)
    EXPECT_NE(std::find(lines[0].begin(), lines[0].end(), p), lines[0].end()) << p.transpose();
  for (const Point2& p : lines[0])
    EXPECT_LE(distanceToPolyline(first, p), 1e-9) << p.transpose();

  // Farther apart than the join distance nothing moves.
  std::vector<Polyline2> apart{ first, { Point2(0, 102), Point2(450, 117), Point2(1000, 132) } };
  const std::vector<Polyline2> before = apart;
  snapConstraints(apart, 1e-9, 1.0);
  EXPECT_EQ(apart, before);
}

TEST(ConstrainedTriangulation, TheOutlineKeepsItsShape)
{
  // A curve 0.5 under the top edge, and one whose end lies 0.5 right of a
  // corner: the curves move onto the outline, which stays a rectangle.
  std::vector<Polyline2> lines{ { Point2(0, 0), Point2(1000, 0), Point2(1000, 400), Point2(0, 400), Point2(0, 0) },
    { Point2(0, 300), Point2(200, 399.5), Point2(700, 399.5), Point2(1000, 300) },
    { Point2(0.5, 0), Point2(500, 200) } };
  snapConstraints(lines, 1e-9, 1.0);
  EXPECT_EQ(lines[0].front(), Point2(0, 0));
  for (const Point2& p : lines[0])
    EXPECT_TRUE(p.x() == 0 || p.x() == 1000 || p.y() == 0 || p.y() == 400) << p.transpose();
  EXPECT_EQ(lines[1][1], Point2(200, 400));
  EXPECT_EQ(lines[1][2], Point2(700, 400));
  EXPECT_EQ(lines[2].front(), Point2(0, 0));
}

TEST(LayerCakeMeshing, ALayerThinnerThanTheJoinDistanceVanishes)
{
  // The join distance of a 1000 x 400 section is 1.077. A layer 0.001 thick
  // would need millions of quality triangles; it is meshed as none (its top
  // joined to its bottom, which keeps its place), and the others keep their
  // exact areas. A layer 3 thick keeps its own.
  const Built thin = build(sectionWith(R"(
    {"op": "boundary", "points": [[0, 100], [1000, 100]]},
    {"op": "boundary", "points": [[0, 100.001], [1000, 100.001]]},
    {"op": "boundary", "points": [[0, 200], [1000, 200]]},
    {"op": "boundary", "points": [[0, 203], [1000, 203]]})"));
  const std::vector<double> areas = layerAreas(thin.mesh, 5);
  EXPECT_NEAR(areas[0], 100000, 1e-6 * 100000);
  EXPECT_EQ(areas[1], 0.0);
  EXPECT_NEAR(areas[2], 100000, 1e-6 * 100000); // from the boundary it was joined to
  EXPECT_NEAR(areas[3], 3000, 1e-6 * 3000);
  EXPECT_NEAR(areas[4], 197000, 1e-6 * 197000);
  EXPECT_LT(thin.mesh.triangles.size(), 40000u);
}

TEST(LayerCakeMeshing, BoundaryEndsThatNearlyMeetOnAFaultMeshCoarsely)
{
  // (Found by FuzzLayerCake: Testing/Data/FuzzCrashes/layercake-fault-ends-nearly-meet.json.)
  // A reverse fault whose throw (59.96) nearly equals the layers' spacing
  // (60): on the fault, a boundary's hanging-wall end lies 0.05 from the next
  // boundary's footwall end. Joining those two points would have moved one
  // boundary off the fault trace it shares, leaving slivers 70 long that the
  // mesher filled with 55 000 triangles; the points stay apart (the fault
  // passes through both) and the mesh is as coarse as for any other throw.
  const std::string boundaries = R"(
    {"op": "boundary", "points": [[0, 100], [1000, 100]]},
    {"op": "boundary", "points": [[0, 170], [1000, 170]]},
    {"op": "boundary", "points": [[0, 230], [1000, 230]]},
    {"op": "boundary", "points": [[0, 290], [1000, 290]]},)";
  SectionMeshOptions options;
  const LayerCakeModel nearly = buildLayerCake(sectionWith(boundaries + R"(
    {"op": "fault", "points": [[380, 400], [621, 0]], "force": [[800, 200], [730, 200]]})"));
  const LayerCakeModel apart = buildLayerCake(sectionWith(boundaries + R"(
    {"op": "fault", "points": [[380, 400], [621, 0]], "force": [[800, 200], [750, 200]]})"));
  ASSERT_TRUE(nearly.strokes[4].accepted && apart.strokes[4].accepted);
  const SectionMesh a = meshSection(nearly, options), b = meshSection(apart, options);
  EXPECT_LT(a.triangles.size(), 2 * b.triangles.size());
  const std::vector<double> areas = layerAreas(a, 5);
  double sum = 0;
  for (double v : areas)
  {
    EXPECT_GT(v, 0.0);
    sum += v;
  }
  EXPECT_NEAR(sum, 1000.0 * 400, 1e-6 * 1000 * 400);
}

TEST(LayerCakeMeshing, ABoundaryMeetingAFaultAtASmallAngleIsJoinedToIt)
{
  // (Found by FuzzLayerCake: Testing/Data/FuzzCrashes/layercake-boundary-meets-fault-at-corner.json.)
  // A level fault along y = 200, and a boundary falling from 220 to meet it
  // at the section's right edge (1 in 50): over the last 54 the two run
  // closer than the join distance and are joined. The fault took the
  // boundary's points but one, which was left a rounding error off the
  // fault's new segment (CGAL's mesher then hung, or asserted on a NaN); the
  // joins are now followed by a pass at the rounding tolerance.
  const Built b = build(sectionWith(R"(
    {"op": "boundary", "points": [[0, 220], [1000, 200]]},
    {"op": "fault", "points": [[0, 200], [1000, 200]], "force": [[500, 300], [600, 300]]})"));
  ASSERT_TRUE(b.model.strokes[1].accepted) << b.model.strokes[1].message;
  EXPECT_LT(b.mesh.triangles.size(), 40000u);
  const std::vector<double> areas = layerAreas(b.mesh, b.model.layerCount());
  double sum = 0;
  for (double a : areas)
    sum += a;
  EXPECT_NEAR(sum, 1000.0 * 400, 1e-6 * 1000 * 400);
  double volume = 0;
  for (const LayerBlockSolid& s : b.solids)
  {
    EXPECT_TRUE(closedAndOriented(s)) << "layer " << s.layer << " block " << s.index;
    volume += enclosedVolume(s);
  }
  EXPECT_NEAR(volume, 1000.0 * 400 * 600, 1e-6 * 1000 * 400 * 600);
}
