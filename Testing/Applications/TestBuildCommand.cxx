// `geosketch build` as a user runs it: a multiblock, TSurf or OBJ file with
// one solid per rock, written whole or not at all; bad outputs and
// resolutions are input errors; a map with nothing to model exits 1;
// --volume adds tetrahedral solids to a .vtm or a .ts and refuses .obj.
#include "CliRun.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLMultiBlockDataReader.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <sstream>
#include <vector>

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

// Each rock of the OBJ uses its own material, in the MTL beside it, whose
// diffuse colour is the rock's legend colour in the document ("#rrggbb");
// the TSurf header gives the same colour. An output folder that does not
// exist is made, for OBJ as for the multiblock.
TEST(BuildCommand, ObjAndTSurfCarryEachRocksLegendColour)
{
  const std::string folder = tempPath("obj-colours-new-folder");
  std::filesystem::remove_all(folder);
  const std::string obj = folder + "/fig14.obj", mtl = folder + "/fig14.mtl", ts = folder + "/fig14.ts";
  const Outcome r = run("build " + Fig14 + " -o " + obj + " --resolution 30x30x12");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(exists(mtl));
  ASSERT_EQ(run("build " + Fig14 + " -o " + ts + " --resolution 30x30x12").code, 0);
  const std::string o = slurp(obj), m = slurp(mtl), t = slurp(ts);
  EXPECT_EQ(o.rfind("# GeoSketch", 0), 0u);
  EXPECT_NE(o.find("\nmtllib fig14.mtl\n"), std::string::npos);
  // The legend's colours, from the document itself.
  const std::vector<std::pair<std::string, std::string>> legend = { { "Siltstone", "#c9b48a" }, { "Conglomerate", "#d9925b" },
    { "Shale", "#8a8f7a" }, { "Limestone", "#9fc5e8" }, { "Dolomite", "#b7a1c9" } };
  for (const auto& [name, hex] : legend)
  {
    SCOPED_TRACE(name);
    EXPECT_NE(o.find("\no " + name + "\ng " + name + "\nusemtl " + name + "\n"), std::string::npos);
    const std::size_t at = m.find("newmtl " + name + "\n");
    ASSERT_NE(at, std::string::npos);
    const std::size_t next = m.find("newmtl ", at + 1), kdAt = m.find("\nKd ", at);
    ASSERT_LT(kdAt, next); // (its own material's)
    std::array<double, 3> kd{ -1, -1, -1 };
    std::istringstream(m.substr(kdAt + 4)) >> kd[0] >> kd[1] >> kd[2];
    for (int c = 0; c < 3; ++c)
    {
      const double expected = std::stoi(hex.substr(1 + 2 * static_cast<std::size_t>(c), 2), nullptr, 16) / 255.0;
      EXPECT_NEAR(kd[static_cast<std::size_t>(c)], expected, 1e-5) << "channel " << c;
    }
    const std::size_t header = t.find("name:" + name + "\n");
    ASSERT_NE(header, std::string::npos);
    std::istringstream colour(t.substr(t.find("*solid*color:", header) + 13));
    std::array<double, 3> solid{};
    colour >> solid[0] >> solid[1] >> solid[2];
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(solid[static_cast<std::size_t>(c)], kd[static_cast<std::size_t>(c)], 1e-5) << "channel " << c;
  }
  std::filesystem::remove_all(folder);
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

/// A planar dip: two rocks in a 1000 x 1000 x 400 box.
std::string writePlanarDip()
{
  const std::string map = tempPath("planar.json");
  std::ofstream out(map);
  out << R"({"format": "geosketch-map/1",
    "map": {"bounds": [0, 0, 1000, 1000], "top": 0, "bottom": -400, "base_rock": "A"},
    "strokes": [{"pen": "contact", "rock": "B", "side": "right", "points": [[500, -50], [500, 1050]]}],
    "structures": [{"type": "dip-strike", "at": [300, 500], "dip": 30, "dip_direction": 90}]})";
  return map;
}

TEST(BuildCommand, VolumeAddsTetrahedralSolidsAfterTheSurfaces)
{
  // Each surface block followed (after all the surfaces) by "<rock>
  // (volume)", VTK_TETRA cells with rock and series.
  const std::string map = writePlanarDip(), vtm = tempPath("planar.vtm");
  const Outcome r = run("build " + map + " -o " + vtm + " --resolution 21x11x9 --volume");
  ASSERT_EQ(r.code, 0) << r.err;
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(vtm.c_str());
  reader->Update();
  auto* blocks = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(blocks, nullptr);
  ASSERT_EQ(blocks->GetNumberOfBlocks(), 4u);
  double surfaces = 0, volumes = 0;
  for (unsigned int b = 0; b < 4; ++b)
  {
    const std::string name = blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    const std::string rock = b < 2 ? name : blocks->GetMetaData(b - 2)->Get(vtkCompositeDataSet::NAME());
    auto* set = vtkDataSet::SafeDownCast(blocks->GetBlock(b));
    ASSERT_NE(set, nullptr) << name;
    auto* volume = vtkDoubleArray::SafeDownCast(set->GetFieldData()->GetAbstractArray("Volume"));
    ASSERT_NE(volume, nullptr) << name;
    auto* rocks = vtkStringArray::SafeDownCast(set->GetCellData()->GetAbstractArray("rock"));
    ASSERT_NE(rocks, nullptr) << name;
    EXPECT_NE(set->GetCellData()->GetAbstractArray("series"), nullptr) << name;
    EXPECT_EQ(rocks->GetValue(0), rock) << name;
    if (b < 2)
    {
      EXPECT_TRUE(vtkPolyData::SafeDownCast(set)) << name;
      surfaces += volume->GetValue(0);
      continue;
    }
    EXPECT_EQ(name, rock + " (volume)");
    auto* grid = vtkUnstructuredGrid::SafeDownCast(set);
    ASSERT_NE(grid, nullptr) << name;
    ASSERT_GT(grid->GetNumberOfCells(), 100) << name;
    int others = 0;
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      others += grid->GetCellType(c) != VTK_TETRA;
    EXPECT_EQ(others, 0) << name << ": cells that are not VTK_TETRA";
    volumes += volume->GetValue(0);
  }
  EXPECT_NEAR(volumes, surfaces, 0.01 * surfaces);
  EXPECT_NEAR(surfaces, 1000.0 * 1000 * 400, 0.005 * 1000.0 * 1000 * 400);
}

TEST(BuildCommand, VolumeInGocadAddsOneTSolidPerRockAfterTheTSurfs)
{
  // Every TETRA refers to its own object's VRTX records, is positively
  // oriented (Z up) and the tetrahedra fill the box.
  const std::string map = writePlanarDip(), ts = tempPath("planar-volume.ts");
  const Outcome r = run("build " + map + " -o " + ts + " --resolution 21x11x9 --volume");
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(slurp(ts));
  std::vector<std::string> objects;
  std::vector<std::array<double, 3>> vertices;
  double total = 0;
  std::size_t tetrahedra = 0, inverted = 0, outOfRange = 0;
  for (std::string line; std::getline(in, line);)
  {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "GOCAD")
    {
      std::string type;
      words >> type;
      objects.push_back(type);
      vertices.clear();
    }
    else if (key == "name:" || line.rfind("name:", 0) == 0)
      objects.back() += " " + line.substr(5);
    else if (key == "VRTX")
    {
      long id;
      std::array<double, 3> p;
      words >> id >> p[0] >> p[1] >> p[2];
      EXPECT_EQ(id, static_cast<long>(vertices.size()) + 1) << line;
      vertices.push_back(p);
    }
    else if (key == "TETRA")
    {
      ASSERT_EQ(objects.back().rfind("TSolid", 0), 0u) << line;
      std::array<long, 4> v;
      words >> v[0] >> v[1] >> v[2] >> v[3];
      ++tetrahedra;
      bool ok = true;
      for (long id : v)
        ok = ok && id >= 1 && id <= static_cast<long>(vertices.size());
      if (!ok)
      {
        ++outOfRange;
        continue;
      }
      const auto& a = vertices[v[0] - 1];
      double e[3][3];
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c)
          e[k][c] = vertices[v[k + 1] - 1][c] - a[c];
      const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
        e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) + e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
      inverted += det <= 0;
      total += det / 6;
    }
  }
  ASSERT_EQ(objects.size(), 4u);
  EXPECT_EQ(objects[0].rfind("TSurf", 0), 0u) << objects[0];
  EXPECT_EQ(objects[1].rfind("TSurf", 0), 0u) << objects[1];
  EXPECT_EQ(objects[2].substr(0, 8), "TSolid A") << objects[2];
  EXPECT_EQ(objects[3].substr(0, 8), "TSolid B") << objects[3];
  EXPECT_GT(tetrahedra, 200u);
  EXPECT_EQ(outOfRange, 0u);
  EXPECT_EQ(inverted, 0u);
  EXPECT_NEAR(total, 1000.0 * 1000 * 400, 0.01 * 1000.0 * 1000 * 400);
}

TEST(BuildCommand, VolumeRefusesObj)
{
  const std::string out = tempPath("never.obj");
  std::remove(out.c_str());
  const Outcome r = run("build " + Fig14 + " -o " + out + " --volume --resolution 21x21x9");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--volume needs a .vtm or .ts"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(out), std::string::npos) << "the message names the file: " << r.err;
  EXPECT_FALSE(exists(out));
}

TEST(BuildCommand, AGridTooLargeForTheMachineIsRefusedBeforeAnyWork)
{
  const std::string out = tempPath("too-large.vtm");
  std::remove(out.c_str());
  // 800 million nodes: tens of gigabytes, more than these machines have.
  const Outcome r = run("build " GEOSKETCH_DATA_DIR "/maps/fig14-complex.json -o " + out + " --resolution 2000x2000x200");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--resolution: a grid of 2000x2000x200 nodes"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("(document)"), std::string::npos) << "an option is not a document: " << r.err;
  EXPECT_NE(r.err.find("GB"), std::string::npos) << "the memory it would need: " << r.err;
  EXPECT_FALSE(exists(out));
  EXPECT_EQ(run("replay " GEOSKETCH_DATA_DIR "/maps/fig14-complex.json --resolution 2000x2000x200").code, 2);
}
