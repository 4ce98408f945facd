// `geosketch view` as a user runs it: --help, unusable input (exit 2, with or
// without a display), no display (exit 1), and under a display the window
// opens and waits for the user (stopped by timeout, exit 124 of timeout).
#include "CliRun.h"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace geosketch::clitest;

namespace
{
const std::string Fig10 = GEOSKETCH_DATA_DIR "/maps/fig10-normal-fault.json";
}

TEST(ViewCommand, Help)
{
  const Outcome r = run("view --help");
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* word : { "INPUT", "--zscale", "--resolution", "cut plane", "gap" })
    EXPECT_NE(r.out.find(word), std::string::npos) << word << " missing from:\n" << r.out;
}

TEST(ViewCommand, UnusableInput)
{
  const std::string notJson = writeTemp("not-json.json", "{ \"format\": ");
  const std::string wrongFormat = writeTemp("wrong-format.json", R"({"format": "geosketch-section/1"})");
  for (const std::string& prefix : { std::string(), std::string("env -u DISPLAY ") })
  {
    for (const std::string& input : { notJson, wrongFormat, std::string("/nonexistent/map.json"),
           std::string("/nonexistent/model.vtm") })
    {
      const Outcome r = run("view " + input, prefix);
      EXPECT_EQ(r.code, 2) << prefix << input << "\n" << r.err;
      EXPECT_NE(r.err.find(input), std::string::npos) << "the message names the file: " << r.err;
    }
    EXPECT_EQ(run("view " + Fig10 + " --resolution 10x10", prefix).code, 2);
    EXPECT_EQ(run("view " + Fig10 + " --zscale 0", prefix).code, 2);
  }
}

TEST(ViewCommand, NoDisplay)
{
  const Outcome r = run("view " + Fig10 + " --resolution 20x20x8", "env -u DISPLAY ");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("display"), std::string::npos) << r.err;
}

TEST(ViewCommand, OpensAWindowAndWaits)
{
  if (!std::getenv("DISPLAY"))
    GTEST_SKIP() << "no X display (ctest runs under xvfb-run in CI)";
  const Outcome r = run("view " + Fig10 + " --resolution 20x20x8 --zscale 2", "timeout 10 ");
  EXPECT_EQ(r.code, 124) << "view should still be waiting for the user after 10 s:\n" << r.err;
  EXPECT_NE(r.err.find("window open"), std::string::npos) << r.err;
}
