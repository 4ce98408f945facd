// `geosketch build` as a user runs it: a multiblock, TSurf or OBJ file with
// one solid per rock, written whole or not at all; bad outputs and
// resolutions are input errors; a map with nothing to model exits 1.
#include "CliRun.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace geosketch::clitest;

namespace
{
const std::string Fig14 = GEOSKETCH_DATA_DIR "/maps/fig14-complex.json";

int count(const std::string& text, const std::string& what)
{
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1))
    ++n;
  return n;
}

std::string slurp(const std::string& path)
{
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
}

TEST(BuildCommand, WritesOneSolidPerRockInEachFormat)
{
  const std::string obj = tempPath("fig14.obj"), ts = tempPath("fig14.ts"), vtm = tempPath("fig14.vtm");
  ASSERT_EQ(run("build " + Fig14 + " -o " + obj + " --resolution 40x40x15").code, 0);
  const std::string o = slurp(obj);
  EXPECT_EQ(count(o, "\no "), 8);
  EXPECT_NE(o.find("\no Dolomite\n"), std::string::npos);
  EXPECT_NE(o.find("\no Chalk\n"), std::string::npos);
  ASSERT_EQ(run("build " + Fig14 + " -o " + ts + " --resolution 40x40x15").code, 0);
  const std::string t = slurp(ts);
  EXPECT_EQ(count(t, "GOCAD TSurf 1\n"), 8);
  EXPECT_EQ(count(t, "\nEND\n"), 8);
  EXPECT_NE(t.find("name:Siltstone"), std::string::npos);
  EXPECT_GT(count(t, "\nTRGL "), 1000);
  const Outcome r = run("build " + Fig14 + " -o " + vtm + " --resolution 40x40x15");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string m = slurp(vtm);
  EXPECT_EQ(count(m, "<DataSet "), 8);
  EXPECT_NE(m.find("name=\"Conglomerate\""), std::string::npos);
}

TEST(BuildCommand, BadOutputsAndResolutionsAreInputErrors)
{
  const std::string out = tempPath("never.obj");
  std::remove(out.c_str());
  for (const std::string& args : { " -o " + tempPath("x.stl"), " -o " + out + " --resolution 40x40",
         " -o " + out + " --resolution 1x40x40", " -o " + out + " --resolution ax2x2" })
  {
    const Outcome r = run("build " + Fig14 + args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
  }
  EXPECT_FALSE(exists(out));
  EXPECT_EQ(run("build /nonexistent/map.json -o " + out).code, 2);
  EXPECT_FALSE(exists(out));
  // Nothing to model: exit 1, no file.
  const Outcome none = run("build " GEOSKETCH_DATA_DIR "/maps/fig11-unconformity-step1.json -o " + out);
  EXPECT_EQ(none.code, 1);
  EXPECT_FALSE(exists(out));
}
