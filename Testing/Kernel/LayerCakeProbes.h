// Helpers of the layer-cake tests: sections written as JSON in a line or two.
#pragma once

#include "LayerCakeModel.h"
#include "LayerSolids.h"
#include "SectionDocument.h"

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
/// points (same coordinates) are merged: every edge used once each way.
inline bool closedAndOriented(const LayerBlockSolid& solid)
{
  std::map<std::tuple<double, double, double>, int> ids;
  std::vector<int> id(solid.points.size());
  for (std::size_t i = 0; i < solid.points.size(); ++i)
  {
    const auto key = std::make_tuple(solid.points[i].x(), solid.points[i].y(), solid.points[i].z());
    id[i] = ids.emplace(key, static_cast<int>(ids.size())).first->second;
  }
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : solid.triangles)
    for (int i = 0; i < 3; ++i)
      ++edges[{ id[t[i]], id[t[(i + 1) % 3]] }];
  for (const auto& [edge, count] : edges)
  {
    const auto back = edges.find({ edge.second, edge.first });
    if (count != 1 || back == edges.end() || back->second != 1)
      return false;
  }
  return !edges.empty();
}
}
