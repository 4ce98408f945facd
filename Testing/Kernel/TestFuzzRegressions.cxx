// Every input the fuzzers ever crashed on stays a test: each file of
// Testing/Data/FuzzCrashes is read and, when it parses, interpreted (a map) or
// built, meshed, textured and extruded (a section); the only acceptable failure
// is a DocumentError. (The fuzz build runs them too, with CGAL's assertions.)
#include "DocumentError.h"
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
