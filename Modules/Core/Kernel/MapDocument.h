// The `geosketch-map/1` document (../shared/spec/map-sketch.md) as plain types.
#pragma once

#include "Geometry2.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
enum class Pen
{
  Contact,
  Symbol,
  Base,
  Angle,
  Cut
};

/// Which side of a curve's drawing direction.
enum class Side
{
  Unspecified,
  Left,
  Right
};

const char* penName(Pen pen);
const char* sideName(Side side);

struct MapFrame
{
  Box2 bounds;
  double top = 0.0;
  double bottom = 0.0;
  std::string baseRock = "A";
};

struct RockLegend
{
  std::string name;
  std::optional<std::string> color;   // "#rrggbb"
  std::optional<std::string> pattern; // a lithology name
  std::optional<double> thickness;    // true stratigraphic thickness
};

struct Stroke
{
  Pen pen = Pen::Contact;
  Polyline2 points;
  std::vector<double> time; // empty or one per point, non-decreasing
  std::optional<double> zoom;
  std::optional<std::string> rock; // contacts only
  Side side = Side::Unspecified;   // contacts only
  std::optional<long long> group;  // symbol grouping
};

enum class StructureType
{
  DipStrike,
  Anticline,
  Syncline,
  Dome,
  Basin,
  NormalFault,
  ReverseFault
};

const char* structureTypeName(StructureType type);
bool isFault(StructureType type);

struct Structure
{
  StructureType type = StructureType::DipStrike;
  Point2 at = Point2::Zero();      // dip-strike, dome, basin
  Polyline2 trace;                 // folds and faults
  double dip = 0.0;                // dip-strike and faults
  double dipDirection = 0.0;       // dip-strike (azimuth, degrees)
  std::optional<double> strike;    // dip-strike when given by strike
  double limbDip = 30.0;           // folds, dome, basin
  Side hangingWall = Side::Unspecified; // faults
  std::optional<double> throwValue;     // faults
  // Faults whose throw changes with depth (a growth fault, inferred from
  // horizons on both walls): (z, throw) by increasing z, the throw at a
  // hanging-wall point interpolated linearly in its z and constant beyond
  // the ends (`throw_profile`; see map-sketch.md and implicit-model.md).
  std::vector<std::array<double, 2>> throwProfile;
  // Faults known by points on their surface (picked from seismic, as
  // GemPy's tables give a fault): the fault's surface follows them (their
  // least-squares fit), and is the plane of `trace` and `dip` only away from them
  // (`surface_points`; see documents.md and implicit-model.md).
  std::vector<Point3> surfacePoints;
};

struct ColumnSeries
{
  std::string series;
  std::vector<std::string> rocks; // oldest first
  std::optional<std::string> overlies;
};

struct ContactObservation
{
  Point3 position = Point3::Zero();
  std::string rock;
};

struct OrientationObservation
{
  Point3 position = Point3::Zero();
  double dip = 0.0;
  double dipDirection = 0.0;
  std::string rock;
};

/// A `cut` stroke of a document: its index in `MapDocument::strokes` (for
/// messages: JSON pointer `/strokes/<stroke>/points`) and its points.
struct CutLine
{
  std::size_t stroke = 0;
  Polyline2 points;
};

struct MapDocument
{
  MapFrame map;
  std::vector<RockLegend> rocks;
  std::vector<Stroke> strokes;
  std::vector<Structure> structures;
  std::vector<ColumnSeries> column;
  std::vector<ContactObservation> contactObservations;
  std::vector<OrientationObservation> orientationObservations;

  /// The default throw of a fault: 10% of the model's height.
  double defaultThrow() const { return 0.1 * (map.top - map.bottom); }
  const RockLegend* findRock(const std::string& name) const;
  /// The cutting line the document asks for: its last `cut` stroke (a later
  /// cut replaces an earlier one, as drawing a new cutting line does), or
  /// nothing when it has no `cut` stroke. The points are as stored; the
  /// reader has checked that they hold two distinct points, a document built
  /// in code may not have (PolylineCut checks, documentCut names the stroke).
  std::optional<CutLine> cutLine() const;
};
}
