// libFuzzer target: the geologic model of small maps (constraints from the
// contacts graph and structures, series and fault HBRBFs, CSG) and the rock
// at a few points.
//
// Inputs that are not map documents, or larger than the limits below, are
// skipped (a large solve is slow, not wrong). GeologicModel::build never
// throws for bad geology (a series or fault it cannot build is reported), so
// any exception, sanitizer report or crash is a finding; so is a rock index
// out of range.
#include "DocumentError.h"
#include "GeologicModel.h"
#include "MapDocumentIO.h"
#include "MapInterpretation.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace
{
constexpr std::size_t MaximumStrokes = 12;
constexpr std::size_t MaximumPoints = 200;
constexpr std::size_t MaximumStructures = 8;
constexpr std::size_t MaximumObservations = 60;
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
  if (doc.strokes.size() > MaximumStrokes || doc.structures.size() > MaximumStructures ||
    doc.contactObservations.size() + doc.orientationObservations.size() > MaximumObservations)
    return 0;
  for (const auto& stroke : doc.strokes)
    if (stroke.points.size() > MaximumPoints)
      return 0;
  for (const auto& st : doc.structures)
    if (st.trace.size() > MaximumPoints)
      return 0;

  const geosketch::MapInterpretation interpretation = geosketch::interpretMap(doc);
  geosketch::GeologicModelOptions options;
  options.contactSpacing = 0.05 * doc.map.bounds.diagonal(); // fewer samples: faster runs
  geosketch::GeologicModelReport report;
  const geosketch::GeologicModel model = geosketch::GeologicModel::build(doc, interpretation, &report, options);
  const auto& box = model.box();
  const int rocks = static_cast<int>(model.rockNames().size());
  for (int k = 0; k < 27; ++k)
  {
    const geosketch::Point3 t((k % 3) / 2.0, (k / 3 % 3) / 2.0, (k / 9) / 2.0);
    const geosketch::Point3 p = box.min + t.cwiseProduct(box.max - box.min);
    const int r = model.rockAt(p);
    if (r >= rocks || r < geosketch::GeologicModel::Undecided)
      std::abort();
  }
  return 0;
}
