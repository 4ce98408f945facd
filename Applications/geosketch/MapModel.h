// A map document read once and put through the map pipeline: strokes ->
// contacts graph (vtkContactGraphFilter) -> geologic model on a grid
// (vtkGeologicModelFilter) -> rock solids (vtkSeriesCSG). What `build`,
// `render` and `view` start from.
#pragma once

#include "MapDocument.h"
#include "MapModeller.h"

#include "vtkSmartPointer.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

class vtkContactGraphFilter;
class vtkGeologicModelFilter;
class vtkImplicitFunction;
class vtkMultiBlockDataSet;
class vtkPolyData;
class vtkSeriesCSG;

namespace geosketch::cli
{
struct MapModel
{
  MapDocument document;
  /// The pipeline, by ports.
  vtkSmartPointer<vtkPolyData> strokes;
  vtkSmartPointer<vtkContactGraphFilter> contacts;
  vtkSmartPointer<vtkGeologicModelFilter> model;
  vtkSmartPointer<vtkSeriesCSG> solids;
  /// What the model stage made (document, interpretation, model, report).
  std::shared_ptr<const geosketch::MapModel> map;
  bool anythingBuilt() const;
};

/// Reads MAP.json and runs it through the contacts graph and the model (on
/// a grid of `resolution`, which meshRockSolids may change); prints the
/// warnings and the series and faults that could not be built to stderr.
/// Throws DocumentError for an unusable document.
MapModel loadMapModel(const std::string& path, const std::array<int, 3>& resolution = { 2, 2, 2 });
/// The same for a document already read from `path` (with the warnings
/// reading it gave).
MapModel loadMapModel(const std::string& path, MapDocument document, const std::vector<std::string>& warnings,
  const std::array<int, 3>& resolution = { 2, 2, 2 });

/// "NXxNYxNZ" (each in [2, 2000]) from --resolution; DocumentError otherwise.
std::array<int, 3> parseResolution(const std::string& text);

/// The rock solids of the model on a grid of `resolution` (vtkSeriesCSG),
/// cut when `cut` is not null, with their tetrahedral solids after them when
/// `volume` is set, with a progress bar on a terminal. Throws
/// std::runtime_error when meshing fails.
vtkSmartPointer<vtkMultiBlockDataSet> meshRockSolids(MapModel& model, const std::array<int, 3>& resolution,
  const std::string& label, vtkImplicitFunction* cut = nullptr, bool volume = false);

/// The rock solids of a MODEL.vtm written by build (each block carries its
/// rock's colour). Throws DocumentError for a file that cannot be opened or
/// is not a multiblock of rock solids.
vtkSmartPointer<vtkMultiBlockDataSet> readRockSolidsFile(const std::string& path);
}
