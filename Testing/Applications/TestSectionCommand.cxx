// `geosketch section` as a user runs it: the report of a sketch's strokes
// and layers, the layer at points, the model as .vtm, .gltf and .obj (with
// its .mtl and pattern images), a picture; bad input is exit 2 with the file
// and the place, and leaves no file behind.
#include "CliRun.h"

#include "vtkCleanPolyData.h"
#include "vtkCompositeDataSet.h"
#include "vtkFeatureEdges.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkXMLMultiBlockDataReader.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <filesystem>

using namespace geosketch::clitest;

namespace
{
const std::string Faults = GEOSKETCH_DATA_DIR "/sections/fig08-multiple-faults.json";
const std::string Blind = GEOSKETCH_DATA_DIR "/sections/fig04-blind-thrust.json";

std::string slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int count(const std::string& text, const std::string& what)
{
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1))
    ++n;
  return n;
}

const char* Sketch = R"({"format": "geosketch-section/1",
  "section": {"width": 1000, "height": 400, "depth": 600},
  "layers": [{"pattern": "sandstone"}, {"pattern": "shale", "opacity": 0.5}, {}],
  "strokes": [
    {"op": "boundary", "points": [[0, 100], [1000, 100]]},
    {"op": "boundary", "points": [[0, 140], [1000, 140]]},
    {"op": "boundary", "points": [[0, 50], [1000, 300]]},
    {"op": "fault", "points": [[400, 400], [600, 0]], "force": [[700, 300], [760, 300]]},
    {"op": "texture", "layer": 9, "guides": [[[0, 10], [1000, 10]]]}]})";
}

TEST(SectionCommand, ReportsEachStrokeAndTheBlocksOfEachLayer)
{
  const std::string doc = writeTemp("sketch.json", Sketch);
  const Outcome r = run("section " + doc + " --report");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  ASSERT_EQ(report["strokes"].size(), 5u);
  EXPECT_EQ(report["strokes"][0]["op"], "boundary");
  EXPECT_EQ(report["strokes"][0]["accepted"], true);
  EXPECT_FALSE(report["strokes"][0].contains("rule"));
  EXPECT_EQ(report["strokes"][2]["accepted"], false);
  EXPECT_EQ(report["strokes"][2]["rule"], "boundaries-cross");
  EXPECT_EQ(report["strokes"][3]["op"], "fault");
  EXPECT_EQ(report["strokes"][4]["rule"], "no-such-layer");
  // The 53.7 drop separates the 40 thick layer 1: two blocks.
  ASSERT_EQ(report["layers"].size(), 3u);
  EXPECT_EQ(report["layers"][0]["blocks"], 1);
  EXPECT_EQ(report["layers"][1]["blocks"], 2);
  EXPECT_EQ(report["layers"][2]["blocks"], 1);
  // Rejected strokes are warnings on stderr, with their rule.
  EXPECT_NE(r.err.find("stroke 2 (boundary) rejected: boundaries-cross"), std::string::npos) << r.err;
}

TEST(SectionCommand, QueryGivesTheLayerAtEachPoint)
{
  const std::string doc = writeTemp("sketch.json", Sketch);
  const std::string points = writeTemp("points.txt", "100 50\n100 120  # in layer 1\n\n900 120\n900 60\n-5 10\n500 401\n");
  const Outcome r = run("section " + doc + " --query < " + points);
  ASSERT_EQ(r.code, 0) << r.err;
  // At x = 900 the hanging wall is 53.67 lower: 120 is above both boundaries there.
  EXPECT_EQ(r.out, "0\n1\n2\n1\n-\n-\n");
  const std::string bad = writeTemp("bad.txt", "1 2\n3 x\n");
  const Outcome b = run("section " + doc + " --query < " + bad);
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("line 2"), std::string::npos) << b.err;
}

TEST(SectionCommand, WritesAMultiblockOfClosedTexturedBlocks)
{
  const std::string vtm = tempPath("faults.vtm");
  ASSERT_EQ(run("section " + Faults + " -o " + vtm).code, 0);
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(vtm.c_str());
  reader->Update();
  auto* model = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(model, nullptr);
  auto* layers = vtkMultiBlockDataSet::SafeDownCast(model->GetBlock(0));
  ASSERT_NE(layers, nullptr);
  EXPECT_EQ(layers->GetNumberOfBlocks(), 6u); // the lowest layer is split in two
  EXPECT_STREQ(layers->GetMetaData(0u)->Get(vtkCompositeDataSet::NAME()), "layer0-0");
  EXPECT_STREQ(layers->GetMetaData(1u)->Get(vtkCompositeDataSet::NAME()), "layer0-1");
  EXPECT_STREQ(layers->GetMetaData(5u)->Get(vtkCompositeDataSet::NAME()), "layer4");
  for (unsigned int b = 0; b < layers->GetNumberOfBlocks(); ++b)
  {
    auto* poly = vtkPolyData::SafeDownCast(layers->GetBlock(b));
    ASSERT_NE(poly, nullptr);
    ASSERT_NE(poly->GetPointData()->GetTCoords(), nullptr);
    EXPECT_STREQ(poly->GetPointData()->GetTCoords()->GetName(), "TCoords");
    vtkNew<vtkCleanPolyData> merge;
    merge->SetInputData(poly);
    merge->SetTolerance(0);
    vtkNew<vtkFeatureEdges> edges;
    edges->SetInputConnection(merge->GetOutputPort());
    edges->BoundaryEdgesOn();
    edges->NonManifoldEdgesOn();
    edges->FeatureEdgesOff();
    edges->ManifoldEdgesOff();
    edges->Update();
    EXPECT_EQ(edges->GetOutput()->GetNumberOfCells(), 0) << "block " << b;
    double bounds[6];
    poly->GetBounds(bounds);
    EXPECT_GE(bounds[0], 0);
    EXPECT_LE(bounds[1], 1200);
  }
  EXPECT_NE(model->GetBlock(2), nullptr); // the fault traces
}

TEST(SectionCommand, WritesObjWithMaterialsAndPatternImages)
{
  const std::string obj = tempPath("blind.obj");
  const Outcome r = run("section " + Blind + " -o " + obj);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string o = slurp(obj);
  EXPECT_NE(o.find("mtllib " + std::filesystem::path(obj).stem().string() + ".mtl\n"), std::string::npos);
  for (const char* name : { "\no layer0\n", "\no layer1\n", "\no layer2\n", "\no layer3\n" })
    EXPECT_NE(o.find(name), std::string::npos) << name;
  EXPECT_GT(count(o, "\nvt "), 1000);
  EXPECT_GT(count(o, "\nf "), 1000);
  const std::filesystem::path folder = std::filesystem::path(obj).parent_path();
  const std::string stem = std::filesystem::path(obj).stem().string();
  const std::string mtl = slurp((folder / (stem + ".mtl")).string());
  EXPECT_EQ(count(mtl, "newmtl "), 4);
  // Three layers have patterns (the top one only a colour).
  EXPECT_EQ(count(mtl, "map_Kd "), 3);
  for (int k = 0; k < 3; ++k)
  {
    const std::string png = slurp((folder / (stem + "-layer" + std::to_string(k) + ".png")).string());
    ASSERT_GT(png.size(), 100u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
  }
}

TEST(SectionCommand, WritesGltfWithEmbeddedTextures)
{
  const std::string gltf = tempPath("blind.gltf");
  ASSERT_EQ(run("section " + Blind + " -o " + gltf).code, 0);
  const nlohmann::json g = nlohmann::json::parse(slurp(gltf));
  EXPECT_EQ(g["asset"]["version"], "2.0");
  ASSERT_EQ(g["meshes"].size(), 4u);
  EXPECT_EQ(g["nodes"][0]["name"], "layer0");
  EXPECT_EQ(g["images"].size(), 3u);
  EXPECT_EQ(g["samplers"][0]["wrapS"], 10497);
  const auto& primitive = g["meshes"][0]["primitives"][0];
  EXPECT_TRUE(primitive["attributes"].contains("TEXCOORD_0"));
  const std::string uri = g["buffers"][0]["uri"];
  EXPECT_EQ(uri.rfind("data:application/octet-stream;base64,", 0), 0u);
  // The buffer's length matches its base64 text.
  const std::size_t text = uri.size() - std::string("data:application/octet-stream;base64,").size();
  EXPECT_EQ(g["buffers"][0]["byteLength"].get<std::size_t>(), text / 4 * 3 - (uri.back() == '=') - (uri[uri.size() - 2] == '='));
  // Positions carry their bounds, as glTF requires: the top layer reaches the section's top.
  const auto& top = g["meshes"][3]["primitives"][0];
  const auto& position = g["accessors"][top["attributes"]["POSITION"].get<int>()];
  EXPECT_EQ(position["min"].size(), 3u);
  EXPECT_NEAR(position["max"][1].get<double>(), 400, 1e-3);
}

TEST(SectionCommand, DrawsAPicture)
{
  // Fig. 8's section from the front: two normal faults drop a graben
  // between them (and a third fault inside it), each layer in its colour
  // (its pattern's ground), the fault traces and the two drawn arrows red.
  const std::string png = tempPath("faults.png");
  const Outcome r = run("section " + Faults + " --png " + png + " --size 320x200 --view front");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(png.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], 320);
  ASSERT_EQ(dims[1], 200);
  auto at = [&](int x, int y) // (y from the top)
  {
    std::array<double, 3> c{};
    for (int k = 0; k < 3; ++k)
      c[static_cast<std::size_t>(k)] = image->GetScalarComponentAsDouble(x, dims[1] - 1 - y, 0, k) / 255.0;
    return c;
  };
  // The layers' colours, bottom-up (the document's).
  const std::vector<std::array<double, 3>> layers = { { 0x9a / 255.0, 0xa6 / 255.0, 0x9a / 255.0 },
    { 0xe3 / 255.0, 0xb0 / 255.0, 0x7e / 255.0 }, { 0xe8 / 255.0, 0xcf / 255.0, 0x8a / 255.0 },
    { 0xb7 / 255.0, 0xbf / 255.0, 0xa4 / 255.0 }, { 0xf0 / 255.0, 0xef / 255.0, 0xe4 / 255.0 } };
  auto layerOf = [&](const std::array<double, 3>& c)
  {
    int best = -1;
    double nearest = 0.035;
    for (std::size_t k = 0; k < layers.size(); ++k)
    {
      const double d = std::sqrt(std::pow(c[0] - layers[k][0], 2) + std::pow(c[1] - layers[k][1], 2) + std::pow(c[2] - layers[k][2], 2));
      if (d < nearest)
        nearest = d, best = static_cast<int>(k);
    }
    return best;
  };
  std::vector<int> seen(layers.size(), 0);
  int red = 0, left = dims[0], right = -1;
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x)
    {
      const auto c = at(x, y);
      if (const int k = layerOf(c); k >= 0)
      {
        ++seen[static_cast<std::size_t>(k)];
        left = std::min(left, x), right = std::max(right, x);
      }
      red += c[0] > 0.6 && c[1] < 0.35 && c[2] < 0.35;
    }
  for (std::size_t k = 0; k < layers.size(); ++k)
    EXPECT_GT(seen[k], 150) << "layer " << k;
  EXPECT_GT(red, 150) << "the fault traces and the drawings";
  // The front view fills the picture's width with the section.
  EXPECT_LT(left, dims[0] / 20);
  EXPECT_GT(right, dims[0] - dims[0] / 20);
  // The graben: down the middle column the top layer (chalk) reaches
  // lower than down a column of the footwall on the left.
  auto chalkDepth = [&](int x)
  {
    int lowest = -1;
    for (int y = 0; y < dims[1]; ++y)
      if (layerOf(at(x, y)) == 4)
        lowest = y;
    return lowest;
  };
  EXPECT_GT(chalkDepth(dims[0] / 2 - 12), chalkDepth(dims[0] / 10) + 3);
}

TEST(SectionCommand, APictureWithoutADisplayIsExit1AndWritesNothing)
{
  const std::string png = tempPath("headless.png"), vtm = tempPath("headless.vtm");
  const Outcome r = run("section " + Faults + " --png " + png + " -o " + vtm, "env -u DISPLAY ");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("X display"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(png));
  EXPECT_FALSE(exists(vtm));
  // The document is still checked first: bad input is exit 2 with or without a display.
  const std::string broken = writeTemp("headless-broken.json", "{}");
  EXPECT_EQ(run("section " + broken + " --png " + png, "env -u DISPLAY ").code, 2);
}

TEST(SectionCommand, BadInputIsExit2AndLeavesNoFile)
{
  const std::string out = tempPath("never.vtm");
  const std::string broken = writeTemp("broken.json",
    R"({"format": "geosketch-section/1", "section": {"width": 1000, "height": 400, "depth": 600},
        "layers": [{"pattern": "marble"}], "strokes": []})");
  Outcome r = run("section " + broken + " -o " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/layers/0/pattern"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(out));
  r = run("section " + writeTemp("nojson.json", "{\"format\": ") + " --report");
  EXPECT_EQ(r.code, 2);
  r = run("section " + Faults + " -o " + tempPath("model.stl"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(".vtm, .gltf or .obj"), std::string::npos);
  r = run("section " + Faults);
  EXPECT_EQ(r.code, 2);
  r = run("section " + Faults + " --png " + tempPath("p.png") + " --size 10x10");
  EXPECT_EQ(r.code, 2);
  r = run("section " + Faults + " --view side --report");
  EXPECT_EQ(r.code, 2);
  // An unwritable place: an error, nothing half-written.
  r = run("section " + Faults + " -o /nonexistent-folder/model.obj");
  EXPECT_EQ(r.code, 1);
  EXPECT_FALSE(exists("/nonexistent-folder/model.obj"));
}
