// Every input the fuzzers ever crashed on stays a test: each file of
// Testing/Data/FuzzCrashes is read and, when it parses, interpreted and (when
// small enough for FuzzModel) modelled as FuzzModel models it (a map), or
// built, meshed, textured and extruded (a section); the only acceptable failure
// is a DocumentError. (The fuzz build runs them too, with CGAL's assertions;
// the sanitizer build runs this test.)
#include "DocumentError.h"
#include "GeologicModel.h"
#include "LayerCakeModel.h"
#include "LayerSolids.h"
#include "LayerTexturing.h"
#include "MapDocumentIO.h"
#include "MapInterpretation.h"
#include "SectionDocument.h"
#include "SectionMesh.h"
#include "TextFile.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

using namespace geosketch;

TEST(FuzzRegressions, EveryKeptInputIsHandled)
{
  const std::filesystem::path dir = GEOSKETCH_TESTING_DATA_DIR "/FuzzCrashes";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
  {
    if (!entry.is_regular_file() || entry.path().filename().string()[0] == '.')
      continue;
    ++files;
    const std::string text = readTextFile(entry.path().string());
    SCOPED_TRACE(entry.path().string());
    try
    {
      const MapDocument doc = parseMapDocument(text, entry.path().string());
      const MapInterpretation result = interpretMap(doc);
      EXPECT_FALSE(interpretationReport(result).dump().empty());
      bool small = doc.strokes.size() <= 12 && doc.structures.size() <= 8 &&
        doc.contactObservations.size() + doc.orientationObservations.size() <= 60;
      for (const auto& stroke : doc.strokes)
        small = small && stroke.points.size() <= 200;
      if (small)
      {
        GeologicModelOptions options;
        options.contactSpacing = 0.05 * doc.map.bounds.diagonal(); // (FuzzModel's)
        const GeologicModel model = GeologicModel::build(doc, result, nullptr, options);
        const Point3 centre = 0.5 * (model.box().min + model.box().max);
        const int rock = model.rockAt(centre);
        EXPECT_LT(rock, static_cast<int>(model.rockNames().size()));
      }
    }
    catch (const DocumentError& e)
    {
      EXPECT_FALSE(std::string(e.what()).empty());
    }
    try
    {
      const SectionDocument doc = parseSectionDocument(text, entry.path().string());
      const LayerCakeModel model = buildLayerCake(doc);
      const SectionMesh mesh = refineOneToFour(meshSection(model));
      const SectionTexture texture = textureSection(model, mesh);
      double volume = 0;
      for (const LayerBlockSolid& s : extrudeBlocks(mesh, texture, doc.section.depth, doc.section.height))
        volume += enclosedVolume(s);
      const double box = doc.section.width * doc.section.height * doc.section.depth;
      EXPECT_NEAR(volume, box, 1e-6 * box);
    }
    catch (const DocumentError& e)
    {
      EXPECT_FALSE(std::string(e.what()).empty());
    }
  }
  RecordProperty("files", files);
}
