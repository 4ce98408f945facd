// `geosketch render` as a user runs it (under xvfb-run, as ctest runs here;
// the tests that draw fail without a display): a PNG of the requested size
// from a map or from a built .vtm; an unusable input or option is exit 2
// with or without a display (the input is checked before the display is
// looked for); a usable one without a display is exit 1. What the pictures
// show: TestRenderPictures.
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
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "no X display: render needs one (run ctest under xvfb-run -a -s \"-screen 0 "
                                      "1280x1024x24\")";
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
  const std::string vtm = tempPath("model.vtm");
  ASSERT_EQ(run("build " + Fig10 + " -o " + vtm + " --resolution 12x12x6").code, 0);
  const std::string notJson = writeTemp("not-json.json", "{ \"format\": ");
  const std::string wrongFormat = writeTemp("wrong-format.json", R"({"format": "geosketch-section/1"})");
  const std::string notVtm = writeTemp("not-a-model.vtm", "not XML\n");
  // A cut stroke of one point: the document cannot be used.
  const std::string badCut = writeTemp("bad-cut.json", R"({"format": "geosketch-map/1",
    "map": {"bounds": [0, 0, 1000, 1000], "top": 0, "bottom": -400, "base_rock": "A"},
    "rocks": [{"name": "A"}], "strokes": [{"pen": "cut", "points": [[100, 100], [100, 100]]}]})");
  // Each unusable: exit 2 whether there is a display or not, no picture,
  // and the message names what is wrong.
  const std::vector<std::pair<std::string, std::string>> cases = {
    { Fig10 + " --png " + png + " --size 10", "--size" },
    { Fig10 + " --png " + png + " --view up", "--view" },
    { Fig10 + " --png " + tempPath("x.jpg"), "x.jpg" },
    { Fig10 + " --png " + png + " --zscale 0", "--zscale" },
    { Fig10 + " --png " + png + " --resolution 10x10", "--resolution" },
    { Fig10 + " --png " + png + " --exploded -1", "--exploded" },
    // A cut line with fewer than two distinct points, or not numbers.
    { Fig10 + " --png " + png + " --cut 100,100", "--cut" },
    { Fig10 + " --png " + png + " --cut 100,100,100,100", "--cut" },
    { Fig10 + " --png " + png + " --cut 1,2,3", "--cut" },
    { Fig10 + " --png " + png + " --cut a,b,c,d", "--cut" },
    { vtm + " --png " + png + " --cut 0,300,1000,700", "--cut" },
    { "/nonexistent/model.vtm --png " + png, "/nonexistent/model.vtm" },
    { "/nonexistent/map.json --png " + png, "/nonexistent/map.json" },
    { notJson + " --png " + png, notJson },
    { wrongFormat + " --png " + png, wrongFormat },
    { notVtm + " --png " + png, notVtm },
    { badCut + " --png " + png, "/strokes/0" },
  };
  for (const std::string& prefix : { std::string(), std::string("env -u DISPLAY ") })
    for (const auto& [args, named] : cases)
    {
      const Outcome r = run("render " + args, prefix);
      EXPECT_EQ(r.code, 2) << prefix << args << "\n" << r.err;
      EXPECT_NE(r.err.find(named), std::string::npos) << prefix << args << ": the message names " << named << ":\n"
                                                     << r.err;
      EXPECT_FALSE(exists(png)) << prefix << args;
    }
  // A usable input without a display: exit 1 and a message, no picture.
  for (const std::string& input : { Fig10, vtm, std::string(GEOSKETCH_DATA_DIR "/maps/fig14-complex.json") })
  {
    const Outcome headless = run("render " + input + " --png " + png + " --resolution 20x20x8", "env -u DISPLAY ");
    EXPECT_EQ(headless.code, 1) << input << "\n" << headless.err;
    EXPECT_NE(headless.err.find("display"), std::string::npos) << headless.err;
    EXPECT_FALSE(exists(png));
  }
}
