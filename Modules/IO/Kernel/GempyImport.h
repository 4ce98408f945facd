// GemPy's tables to a `geosketch-map/1` document (cli.md `import gempy`):
// `surface_points.csv` (X,Y,Z,surface) and `orientations.csv`
// (X,Y,Z,azimuth,dip,polarity,surface, or X,Y,Z,G_x,G_y,G_z,surface).
//
// - The column (oldest first, series separated by '/') becomes the
//   document's `column`; the basement is the oldest rock of the oldest
//   series and the map's base rock. Each younger series overlies the one
//   before it.
// - Points of a rock become contact observations (the base of that rock),
//   orientations become orientation observations (the pole vector as GemPy
//   computes it, as dip 0-180 and dip direction).
// - Each fault surface becomes a fault structure: its plane (the points'
//   centroid and the mean pole of its orientations, or the least-squares
//   plane of its points when it has no orientation) traced on the map top.
//   Its throw is inferred from the data on both sides (inferFaultThrows);
//   a negative inference makes it a reverse fault.
// - A surface of many points also gets orientations from its own local
//   planes (SurfaceOrientations.h), each fault's walls fitted apart;
//   `warnings` says what was added.
#pragma once

#include "MapDocument.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
struct GempyImportOptions
{
  std::string column;              // "rock1,rock2/rock3"
  std::vector<std::string> faults; // surfaces that are faults
  std::string basement = "basement";
  std::optional<std::array<double, 6>> bounds; // xmin,ymin,zmin,xmax,ymax,zmax
};

/// Throws DocumentError naming the file and line for unusable tables, and
/// for a surface in neither the column nor the faults.
MapDocument importGempy(const std::string& surfacePointsPath, const std::string& orientationsPath,
  const GempyImportOptions& options, std::vector<std::string>* warnings = nullptr);

/// Splits a --column value into series of rocks; throws std::invalid_argument
/// for an empty series or a rock named twice.
std::vector<std::vector<std::string>> parseColumnOption(const std::string& column);

/// Infers the throw (and so the type) of every fault without a throw from
/// the document's data; reports what it did in `warnings`.
void inferThrows(MapDocument& document, std::vector<std::string>* warnings);
}
