// The pictures of `geosketch render`, as a user makes them (under xvfb-run,
// as ctest runs here; without a display these tests fail): each view, a cut
// along a polyline, an exploded view. Each is compared with its baseline
// (Testing/Data/Baseline/TestRenderCommand-*.png, vtkTesting) and checked
// for what must be in it, from the model itself (`geosketch query`): where
// the scene's camera puts a point of a face it sees, the picture shows the
// colour of the rock there; the faces seen are the ones the view is named
// for; a cut shows the rocks it meets on its faces; an exploded view shows
// background between consecutive rocks, the younger above.
#include "PictureChecks.h"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace geosketch::clitest;

namespace
{
const std::string Fig10 = GEOSKETCH_DATA_DIR "/maps/fig10-normal-fault.json";
const std::string Reverse = GEOSKETCH_DATA_DIR "/maps/fig10-reverse-fault.json";
// Every sample map: [0, 1000] x [0, 1000] x [-400, 0].
const std::array<double, 6> MapBox = { 0, 1000, 0, 1000, -400, 0 };
const int Width = 480, Height = 360;
const double ZScale = 1.5;
const std::string Common = " --size 480x360 --zscale 1.5 --resolution 80x80x30";

void requireDisplay()
{
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "no X display: the pictures need one (run ctest under xvfb-run -a -s \"-screen 0 "
                                      "1280x1024x24\")";
}

/// render's scene scales z about z = 0 (vtkGeologicBlockScene).
Vec3 scaled(const Vec3& p)
{
  return { p[0], p[1], ZScale * p[2] };
}

std::array<double, 6> scaledBox()
{
  return { MapBox[0], MapBox[1], MapBox[2], MapBox[3], ZScale * MapBox[4], ZScale * MapBox[5] };
}

/// Not under the legend (top right).
bool clearOfLegend(double x, double y)
{
  return !(x > 0.78 * Width && y > 0.5 * Height);
}

std::string renderPicture(const std::string& name, const std::string& arguments)
{
  const std::string png = tempPath(name + ".png");
  std::remove(png.c_str());
  const Outcome r = run("render " + arguments + " --png " + png);
  EXPECT_EQ(r.code, 0) << r.err;
  return png;
}

/// Each rock seen by at least `least` points shows its colour at half of
/// them or more.
void expectEveryRockShown(const Agreement& a, int least = 5)
{
  for (const auto& [rock, n] : a.byRock)
    if (n[0] >= least)
      EXPECT_GE(n[1], (n[0] + 1) / 2) << rock << " is not where the model has it: " << a.summary();
}

const char* const ViewNames[] = { "iso", "top", "north", "south", "east", "west" };
}

class RenderViewPicture : public ::testing::TestWithParam<int>
{
};

TEST_P(RenderViewPicture, ShowsTheSidesItIsNamedFor)
{
  requireDisplay();
  const int view = GetParam();
  const std::string name = std::string("TestRenderCommand-view-") + ViewNames[view];
  const std::string png = renderPicture(name, Fig10 + Common + " --view " + ViewNames[view]);
  const Picture picture = readPng(png);
  ASSERT_EQ(picture.width, Width);
  ASSERT_EQ(picture.height, Height);
  EXPECT_TRUE(matchesBaseline(png, name));

  // The camera of the view looks at the sides the view is named for.
  const Camera camera = Camera::ofScene(view, scaledBox(), Width, Height);
  const std::vector<Face> faces = boxFaces(MapBox);
  const std::set<std::string> expected[] = { { "top", "south", "west" }, { "top" }, { "north" }, { "south" },
    { "east" }, { "west" } };
  EXPECT_EQ(facesSeen(camera, boxFaces(scaledBox())), expected[view]);

  // Those sides in the picture are the model's: its rocks where it has them
  // (on top, the map's regions).
  const Rocks rocks = mapRocks(Fig10);
  const std::vector<Sample> samples = surfaceRocks(Fig10, faces, 24, 20.0);
  const Agreement a = agreement(picture, camera, faces, samples, rocks, ZScale, scaled, clearOfLegend);
  std::cout << ViewNames[view] << ": " << a.summary() << "\n";
  EXPECT_GE(a.points, 200) << a.summary();
  EXPECT_GE(a.fraction(), 0.9) << a.summary();
  expectEveryRockShown(a);
  int rocksSeen = 0;
  for (const auto& [rock, n] : a.byRock)
    rocksSeen += n[0] >= 5;
  // (Fig. 10's west side is Limestone only; its other sides cross contacts.)
  EXPECT_GE(rocksSeen, view == vtkGeologicBlockScene::West ? 1 : 2) << a.summary();
}

INSTANTIATE_TEST_SUITE_P(RenderCommand, RenderViewPicture, ::testing::Range(0, 6),
  [](const ::testing::TestParamInfo<int>& info) { return std::string(ViewNames[info.param]); });

namespace
{
// The cut of Fig. 10's reverse fault: a polyline from the west edge to the
// south edge with a bend, (0, 600) - (450, 450) - (600, 0); the part on its
// right, the south-west corner toward the iso camera, is removed, and the
// cut's faces show all four rocks on both sides of the fault. The box's
// bounds stay, so the camera is the uncut picture's.
const std::vector<std::array<double, 2>> CutLine = { { 0, 600 }, { 450, 450 }, { 600, 0 } };
const std::vector<std::array<double, 2>> Removed = { { 0, 0 }, { 600, 0 }, { 450, 450 }, { 0, 600 } };

bool inRemovedPart(const Vec3& p, double margin)
{
  // A convex polygon, counter-clockwise: on the left of all its edges, or
  // within `margin` of it.
  double worst = -1e300;
  for (std::size_t k = 0; k < Removed.size(); ++k)
  {
    const auto& a = Removed[k];
    const auto& b = Removed[(k + 1) % Removed.size()];
    const double ex = b[0] - a[0], ey = b[1] - a[1], length = std::hypot(ex, ey);
    worst = std::max(worst, ((p[0] - a[0]) * ey - (p[1] - a[1]) * ex) / length); // > 0: outside this edge
  }
  return worst < margin;
}
}

TEST(RenderCommandPicture, CutAlongAPolylineShowsTheRocksItMeets)
{
  requireDisplay();
  const std::string name = "TestRenderCommand-cut";
  const std::string png = renderPicture(name, Reverse + Common + " --cut 0,600,450,450,600,0");
  const Picture picture = readPng(png);
  ASSERT_EQ(picture.width, Width);
  EXPECT_TRUE(matchesBaseline(png, name));
  const Rocks rocks = mapRocks(Reverse);
  ASSERT_EQ(rocks.names.size(), 4u);

  // The faces of what is kept: the box's outside where it is not removed,
  // and the two faces of the cut (outward: to the right of the line).
  const double delta = 20.0;
  std::vector<Face> outside = boxFaces(MapBox);
  for (Face& f : outside)
    f.keep = [delta](const Vec3& p) { return !inRemovedPart(p, delta); };
  std::vector<Face> cut;
  for (std::size_t k = 0; k + 1 < CutLine.size(); ++k)
  {
    const Vec3 a = { CutLine[k][0], CutLine[k][1], MapBox[4] };
    const Vec3 along = { CutLine[k + 1][0] - a[0], CutLine[k + 1][1] - a[1], 0 };
    cut.push_back({ "cut " + std::to_string(k), a, along, { 0, 0, MapBox[5] - MapBox[4] },
      unit(Vec3{ along[1], -along[0], 0 }) });
  }
  const Camera camera = Camera::ofScene(vtkGeologicBlockScene::Iso, scaledBox(), Width, Height);
  EXPECT_EQ(facesSeen(camera, cut).size(), 2u) << "the iso camera looks at both faces of the cut";

  // On the cut's faces: the rocks the cut meets, each where the model has it.
  const std::vector<Sample> onCut = surfaceRocks(Reverse, cut, 30, delta);
  std::set<std::string> met;
  for (const Sample& s : onCut)
    met.insert(s.rock);
  EXPECT_EQ(met.size(), 4u) << "the cut meets all four rocks";
  const Agreement a = agreement(picture, camera, cut, onCut, rocks, ZScale, scaled, clearOfLegend);
  std::cout << "cut faces: " << a.summary() << "\n";
  EXPECT_GE(a.points, 200) << a.summary();
  EXPECT_GE(a.fraction(), 0.9) << a.summary();
  expectEveryRockShown(a);

  // What is left of the outside is the model's too.
  const std::vector<Sample> onOutside = surfaceRocks(Reverse, outside, 24, delta);
  const Agreement b = agreement(picture, camera, outside, onOutside, rocks, ZScale, scaled, clearOfLegend);
  std::cout << "outside: " << b.summary() << "\n";
  EXPECT_GE(b.points, 200) << b.summary();
  EXPECT_GE(b.fraction(), 0.9) << b.summary();

  // The check sees the cut: the uncut block shows other rocks at those
  // places (its south and west faces, its top).
  const std::string uncut = renderPicture("TestRenderCommand-uncut", Reverse + Common);
  const Agreement c = agreement(readPng(uncut), camera, cut, onCut, rocks, ZScale, scaled, clearOfLegend);
  std::cout << "uncut picture at the cut's faces: " << c.summary() << "\n";
  EXPECT_LT(c.fraction(), 0.6) << "the cut's rocks are also where the uncut block is: " << c.summary();
}

TEST(RenderCommandPicture, ExplodedViewShowsBackgroundBetweenConsecutiveRocks)
{
  requireDisplay();
  const std::string name = "TestRenderCommand-exploded";
  const std::string png = renderPicture(name, Fig10 + Common + " --exploded 120");
  const Picture picture = readPng(png);
  ASSERT_EQ(picture.width, Width);
  EXPECT_TRUE(matchesBaseline(png, name));
  const Rocks rocks = mapRocks(Fig10);
  ASSERT_EQ(rocks.names.size(), 4u);
  // One series: the age is the rank the rocks are pulled apart by.
  std::vector<int> byAge(rocks.names.size());
  for (std::size_t r = 0; r < rocks.names.size(); ++r)
  {
    ASSERT_EQ(rocks.series[r], rocks.series[0]);
    ASSERT_GE(rocks.ages[r], 0);
    byAge[static_cast<std::size_t>(rocks.ages[r])] = static_cast<int>(r);
  }
  // Down vertical lines through the model (clear of the legend): each rock
  // right above a run of background right above the rock one older.
  expectGapsInAgeOrder(picture, rocks, byAge, clearOfLegend);
  // Every rock is in the picture.
  const auto counts = classCounts(picture, rocks.colors, 0.0);
  for (std::size_t r = 0; r < rocks.names.size(); ++r)
    EXPECT_GE(counts.count(static_cast<int>(r)) ? counts.at(static_cast<int>(r)) : 0, Width * Height / 200)
      << rocks.names[r] << " is missing from the picture";
}
