// A map document read, interpreted and modelled: what `query`, `build` and
// `render` start from.
#pragma once

#include "GeologicModel.h"
#include "MapDocument.h"
#include "MapInterpretation.h"

#include "vtkSmartPointer.h"

#include <array>
#include <string>

class vtkMultiBlockDataSet;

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

/// "NXxNYxNZ" (each in [2, 2000]) from --resolution; DocumentError otherwise.
std::array<int, 3> parseResolution(const std::string& text);

/// The rock solids of a model (vtkSeriesCSG), with a progress bar on a
/// terminal. Throws std::runtime_error when meshing fails.
vtkSmartPointer<vtkMultiBlockDataSet> meshRockSolids(const MapModel& model, const std::array<int, 3>& resolution,
  const std::string& label);

/// rockAt for many points, in parallel (vtkSMPTools).
void classifyPoints(const GeologicModel& model, const std::vector<Point3>& points, std::vector<int>& rocks);
}
