// A map document read, interpreted and modelled: what `query`, `build` and
// `render` start from.
#pragma once

#include "GeologicModel.h"
#include "MapDocument.h"
#include "MapInterpretation.h"

#include "vtkSmartPointer.h"

#include <array>
#include <string>

class vtkImplicitFunction;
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

/// The rock solids of a model (vtkSeriesCSG), cut when `cut` is not null,
/// with their tetrahedral solids after them when `volume` is set, with a
/// progress bar on a terminal. Throws
/// std::runtime_error when meshing fails.
vtkSmartPointer<vtkMultiBlockDataSet> meshRockSolids(const MapModel& model, const std::array<int, 3>& resolution,
  const std::string& label, vtkImplicitFunction* cut = nullptr, bool volume = false);

/// The rock solids of MAP.json (modelled and meshed at `resolution`) or of a
/// MODEL.vtm written by build: what `view` shows. For a map, `colorsFromMap`
/// receives its path (its legend colours the rocks). Throws DocumentError for
/// an input that cannot be used; returns null (after saying so on stderr)
/// when no series of the map can be modelled.
vtkSmartPointer<vtkMultiBlockDataSet> loadRockSolids(
  const std::string& input, const std::array<int, 3>& resolution, std::string* colorsFromMap);

/// rockAt for many points, in parallel (vtkSMPTools).
void classifyPoints(const GeologicModel& model, const std::vector<Point3>& points, std::vector<int>& rocks);
}
