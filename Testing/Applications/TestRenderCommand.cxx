// `geosketch render` as a user runs it (under xvfb-run, as ctest runs here):
// a PNG of the requested size from a map or from a built .vtm; bad sizes and
// views are input errors; without a display it says so and exits 1.
#include "CliRun.h"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace geosketch::clitest;

namespace
{
const std::string Fig10 = GEOSKETCH_DATA_DIR "/maps/fig10-normal-fault.json";

/// Width and height from a PNG header, or {0, 0}.
std::pair<int, int> pngSize(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), 24);
  if (!in || h[1] != 'P' || h[2] != 'N' || h[3] != 'G')
    return { 0, 0 };
  auto be = [&](int o) { return (h[o] << 24) | (h[o + 1] << 16) | (h[o + 2] << 8) | h[o + 3]; };
  return { be(16), be(20) };
}
}

TEST(RenderCommand, PicturesOfAMapAndOfABuiltModel)
{
  if (!std::getenv("DISPLAY"))
    GTEST_SKIP() << "no X display (ctest runs under xvfb-run in CI)";
  const std::string png = tempPath("fig10.png");
  const Outcome r = run("render " + Fig10 + " --png " + png + " --size 320x240 --view north --zscale 2 --resolution 40x40x15");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(pngSize(png), std::make_pair(320, 240));
  const std::string vtm = tempPath("fig10.vtm"), fromVtm = tempPath("fig10-vtm.png");
  ASSERT_EQ(run("build " + Fig10 + " -o " + vtm + " --resolution 30x30x12").code, 0);
  const Outcome v = run("render " + vtm + " --png " + fromVtm + " --size 200x150");
  ASSERT_EQ(v.code, 0) << v.err;
  EXPECT_EQ(pngSize(fromVtm), std::make_pair(200, 150));
  // Cut along a line: from a map, yes; from a .vtm (surfaces only), an input error.
  const std::string cut = tempPath("fig10-cut.png");
  const Outcome c = run("render " + Fig10 + " --png " + cut + " --size 200x150 --resolution 30x30x12 --cut 0,300,1000,700");
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_EQ(pngSize(cut), std::make_pair(200, 150));
  EXPECT_EQ(run("render " + vtm + " --png " + cut + " --cut 0,300,1000,700").code, 2);
}

TEST(RenderCommand, BadOptionsAndNoDisplay)
{
  const std::string png = tempPath("never.png");
  std::remove(png.c_str());
  for (const std::string& args : { " --png " + png + " --size 10", " --png " + png + " --view up",
         " --png " + tempPath("x.jpg"), " --png " + png + " --zscale 0",
         // A cut line with fewer than two distinct points, or not numbers.
         " --png " + png + " --cut 100,100", " --png " + png + " --cut 100,100,100,100",
         " --png " + png + " --cut 1,2,3", " --png " + png + " --cut a,b,c,d" })
    EXPECT_EQ(run("render " + Fig10 + args).code, 2) << args;
  EXPECT_EQ(run("render /nonexistent/model.vtm --png " + png).code, 2);
  EXPECT_NE(run("render " + Fig10 + " --png " + png + " --cut 100,100,100,100").err.find("--cut"), std::string::npos);
  EXPECT_FALSE(exists(png));
  // Without a display: exit 1 and a message, no picture.
  const Outcome headless = run("render " + Fig10 + " --png " + png + " --resolution 20x20x8", "env -u DISPLAY ");
  EXPECT_EQ(headless.code, 1);
  EXPECT_NE(headless.err.find("display"), std::string::npos) << headless.err;
  EXPECT_FALSE(exists(png));
}
