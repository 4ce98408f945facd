#include "MapDocumentIO.h"
#include "MapInterpretation.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

using namespace geosketch;

TEST(MapInterpretation, WorkedExampleSmoke)
{
  const std::string dir = GEOSKETCH_SHARED_DIR "/examples/";
  MapDocument doc = readMapDocument(dir + "unconformity.json");
  MapInterpretation result = interpretMap(doc);
  std::cout << interpretationReport(result).dump(1) << std::endl;
}
