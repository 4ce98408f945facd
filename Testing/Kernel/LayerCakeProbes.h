// Helpers of the layer-cake tests: sections written as JSON in a line or two.
#pragma once

#include "LayerCakeModel.h"
#include "LayerSolids.h"
#include "SectionDocument.h"
#include "SolidProbes.h"

#include <map>
#include <string>
#include <tuple>

namespace geosketch::testing
{
/// A 1000 x 400 section, 600 deep, with the given strokes (a JSON array's inside).
inline SectionDocument sectionWith(const std::string& strokes, const std::string& layers = "")
{
  return parseSectionDocument(R"({"format": "geosketch-section/1",
    "section": {"width": 1000, "height": 400, "depth": 600},
    "layers": [)" + layers + R"(], "strokes": [)" + strokes + "]}",
    "test.json");
}

/// Whether a solid is closed and consistently oriented once its repeated
/// points (same coordinates) are merged: SolidProbes' badEdges of the
/// merged mesh is 0.
inline bool closedAndOriented(const LayerBlockSolid& solid)
{
  std::map<std::tuple<double, double, double>, std::int64_t> ids;
  TriangleMesh merged;
  std::vector<std::int64_t> id(solid.points.size());
  for (std::size_t i = 0; i < solid.points.size(); ++i)
  {
    const auto key = std::make_tuple(solid.points[i].x(), solid.points[i].y(), solid.points[i].z());
    const auto [it, added] = ids.emplace(key, static_cast<std::int64_t>(ids.size()));
    if (added)
      merged.points.push_back(solid.points[i]);
    id[i] = it->second;
  }
  for (const auto& t : solid.triangles)
    merged.triangles.push_back({ id[t[0]], id[t[1]], id[t[2]] });
  return !solid.triangles.empty() && badEdges(merged) == 0;
}
}
