// libFuzzer target: the layer-cake workflow on small section sketches: the
// operations (with their rules), the section's constrained Delaunay
// triangulation, the 1-to-4 refinement, the conformal maps and the extruded
// blocks, and the layer at a few points.
//
// Inputs that are not section documents, or larger than the limits below,
// are skipped. The workflow never throws for a stroke that breaks a rule (it
// is rejected), so any exception, sanitizer report or crash is a finding; so
// are blocks that do not fill the section's box (their volumes must add up
// to width x height x depth) and a layer index out of range.
#include "DocumentError.h"
#include "LayerCakeModel.h"
#include "LayerSolids.h"
#include "LayerTexturing.h"
#include "SectionDocument.h"
#include "SectionMesh.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace
{
constexpr std::size_t MaximumStrokes = 12;
constexpr std::size_t MaximumPoints = 200;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  geosketch::SectionDocument doc;
  try
  {
    doc = geosketch::parseSectionDocument(text, "fuzz.json");
  }
  catch (const geosketch::DocumentError&)
  {
    return 0;
  }
  if (doc.strokes.size() > MaximumStrokes)
    return 0;
  for (const auto& stroke : doc.strokes)
  {
    if (stroke.points.size() > MaximumPoints)
      return 0;
    for (const auto& g : stroke.guides)
      if (g.size() > MaximumPoints)
        return 0;
  }
  const geosketch::LayerCakeModel model = geosketch::buildLayerCake(doc);
  geosketch::SectionMeshOptions options;
  options.edgeLength = std::hypot(doc.section.width, doc.section.height) / 15.0; // fewer triangles: faster runs
  const geosketch::SectionMesh mesh = geosketch::refineOneToFour(geosketch::meshSection(model, options));
  const geosketch::SectionTexture texture = geosketch::textureSection(model, mesh);
  const auto solids = geosketch::extrudeBlocks(mesh, texture, doc.section.depth, doc.section.height);
  double volume = 0;
  for (const auto& s : solids)
    volume += geosketch::enclosedVolume(s);
  const double box = doc.section.width * doc.section.height * doc.section.depth;
  if (!(std::abs(volume - box) <= 1e-6 * box))
    std::abort();
  for (int k = 0; k < 9; ++k)
  {
    const geosketch::Point2 p(doc.section.width * (k % 3) / 2.0, doc.section.height * (k / 3) / 2.0);
    const int layer = geosketch::layerAt(model, p);
    if (layer < 0 || layer >= model.layerCount())
      std::abort();
  }
  return 0;
}
