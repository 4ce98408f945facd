// A map document read, interpreted and modelled: what `query`, `build` and
// `render` start from.
#pragma once

#include "GeologicModel.h"
#include "MapDocument.h"
#include "MapInterpretation.h"

#include <string>

namespace geosketch::cli
{
struct MapModel
{
  MapDocument document;
  MapInterpretation interpretation;
  GeologicModelReport report;
  GeologicModel model;
  bool anythingBuilt() const;
};

/// Reads, interprets and models MAP.json; prints the warnings and the
/// series and faults that could not be built to stderr. Throws
/// DocumentError for an unusable document.
MapModel loadMapModel(const std::string& path);

/// rockAt for many points, in parallel (vtkSMPTools).
void classifyPoints(const GeologicModel& model, const std::vector<Point3>& points, std::vector<int>& rocks);
}
