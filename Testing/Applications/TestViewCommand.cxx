// `geosketch view` as a user runs it: --help, unusable input or options
// (exit 2, with or without a display), no display (exit 1), and under a
// display (these tests fail without one) the window opens and waits for the
// user (stopped by timeout, exit 124 of timeout). Sessions played back into
// the window and its pictures: TestViewPlayback.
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
  for (const char* word : { "INPUT", "--zscale", "--resolution", "cut plane", "gap", "--record", "--play",
         "--screenshot" })
    EXPECT_NE(r.out.find(word), std::string::npos) << word << " missing from:\n" << r.out;
}

TEST(ViewCommand, UnusableInput)
{
  const std::string notJson = writeTemp("not-json.json", "{ \"format\": ");
  const std::string wrongFormat = writeTemp("wrong-format.json", R"({"format": "geosketch-section/1"})");
  const std::string notSolids = writeTemp("not-solids.vtm", "<VTKFile type=\"vtkMultiBlockDataSet\"></VTKFile>\n");
  for (const std::string& prefix : { std::string(), std::string("env -u DISPLAY ") })
  {
    for (const std::string& input : { notJson, wrongFormat, std::string("/nonexistent/map.json"),
           std::string("/nonexistent/model.vtm"), notSolids })
    {
      const Outcome r = run("view " + input, prefix);
      EXPECT_EQ(r.code, 2) << prefix << input << "\n" << r.err;
      EXPECT_NE(r.err.find(input), std::string::npos) << "the message names the file: " << r.err;
    }
    EXPECT_EQ(run("view " + Fig10 + " --resolution 10x10", prefix).code, 2);
    EXPECT_EQ(run("view " + Fig10 + " --zscale 0", prefix).code, 2);
  }
}

TEST(ViewCommand, UnusableSessionOptions)
{
  const std::string png = tempPath("never.png");
  std::remove(png.c_str());
  const std::string notEvents = writeTemp("not-events.log", "# StreamVersion 1.1\nMouseMoveEvent 10 20 0 0 0 0\nhello world\n");
  const std::string shortEvent = writeTemp("short-event.log", "LeftButtonPressEvent 10\n");
  const std::string events = writeTemp("events.log", "# StreamVersion 1.1\nMouseMoveEvent 10 20 0 0 0 0\n");
  // Each: the arguments, and what the message names (the file, the line).
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
    { " --play /nonexistent/events.log --screenshot " + png, { "/nonexistent/events.log" } },
    { " --play " + notEvents + " --screenshot " + png, { notEvents, "line 3", "hello world" } },
    { " --play " + shortEvent, { shortEvent, "line 1" } },
    { " --play " + events + " --screenshot " + tempPath("x.jpg"), { "x.jpg" } },
    { " --record " + tempPath("r.log") + " --play " + events, { "--record" } },
    { " --record " + tempPath("r.log") + " --screenshot " + png, { "--record" } },
    { " --record /nonexistent/folder/r.log", { "/nonexistent/folder/r.log" } },
  };
  for (const std::string& prefix : { std::string(), std::string("env -u DISPLAY ") })
    for (const auto& [args, named] : cases)
    {
      const Outcome r = run("view " + Fig10 + " --resolution 20x20x8" + args, prefix);
      EXPECT_EQ(r.code, 2) << prefix << args << "\n" << r.err;
      for (const std::string& word : named)
        EXPECT_NE(r.err.find(word), std::string::npos) << "the message names " << word << ":\n" << r.err;
      EXPECT_FALSE(exists(png));
    }
  // Usable, but no display: exit 1, no picture.
  const Outcome headless = run("view " + Fig10 + " --resolution 20x20x8 --play " + events + " --screenshot " + png,
    "env -u DISPLAY ");
  EXPECT_EQ(headless.code, 1) << headless.err;
  EXPECT_FALSE(exists(png));
}

TEST(ViewCommand, NoDisplay)
{
  const Outcome r = run("view " + Fig10 + " --resolution 20x20x8", "env -u DISPLAY ");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("display"), std::string::npos) << r.err;
}

TEST(ViewCommand, OpensAWindowAndWaits)
{
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "no X display: view needs one (run ctest under xvfb-run -a -s \"-screen 0 "
                                      "1280x1024x24\")";
  const Outcome r = run("view " + Fig10 + " --resolution 20x20x8 --zscale 2", "timeout 10 ");
  EXPECT_EQ(r.code, 124) << "view should still be waiting for the user after 10 s:\n" << r.err;
  EXPECT_NE(r.err.find("window open"), std::string::npos) << r.err;
}
