// libFuzzer target: map interpretation (the CGAL contacts graph, series tree,
// age order) and its report.
//
// Inputs that are not map documents, or that hold more than MaximumStrokes
// strokes or a stroke of more than MaximumPoints points, are skipped. Any
// exception (std::logic_error, a CGAL assertion, nlohmann::json errors from
// dump()), a sanitizer report or a crash is a finding: interpretMap never
// throws for rule violations.
#include "DocumentError.h"
#include "MapDocumentIO.h"
#include "MapInterpretation.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace
{
constexpr std::size_t MaximumStrokes = 40;
constexpr std::size_t MaximumPoints = 400;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  geosketch::MapDocument doc;
  try
  {
    doc = geosketch::parseMapDocument(text, "fuzz.json");
  }
  catch (const geosketch::DocumentError&)
  {
    return 0;
  }
  if (doc.strokes.size() > MaximumStrokes)
    return 0;
  for (const auto& stroke : doc.strokes)
    if (stroke.points.size() > MaximumPoints)
      return 0;

  const geosketch::MapInterpretation interpretation = geosketch::interpretMap(doc);
  const std::string report = geosketch::interpretationReport(interpretation).dump();
  (void)report;
  return 0;
}
