// The constraints of each series' implicit function, read from a map (the
// map-sketch paper, section 7, and ../shared/spec/map-sketch.md):
// - contact points: the accepted contact curves, resampled on the map surface,
//   each on the base of the younger of the two rocks it separates (between
//   series, the rock of the younger series), plus the contact observations;
// - gradients: the bedding normal of every dip-strike and orientation
//   observation (unit length, pointing to the younger side: up for upright
//   beds, so younger beds crop out in the dip direction); the two limbs of
//   anticlines and synclines (limb_dip away from, resp. toward, the axial
//   trace); radial limbs around domes and basins.
// Every point goes to the series of the rock it is measured in; which value
// each surface takes is decided when the series is solved (GeologicModel).
//
// The sketch (contacts drawn on the map, symbols and structures) describes
// the rocks before the faults moved them, as in the paper: faults act on the
// sketched geology afterwards. Field data (observations) are measured where
// the rocks are now, so they are marked `observed` and are carried back
// through the faults before they constrain a series.
#pragma once

#include "Hbrbf.h"
#include "MapDocument.h"
#include "MapInterpretation.h"

#include <string>
#include <vector>

namespace geosketch
{
/// A point on the base of the rock of age `surface` in its series.
struct SurfacePoint
{
  Point3 position = Point3::Zero();
  int surface = 0;
  bool observed = false; // a present-day position (field data)
};

struct SeriesConstraints
{
  int series = 0; // index into MapInterpretation::series
  std::vector<SurfacePoint> points;
  std::vector<GradientConstraint> gradients;
  std::vector<std::string> gradientSources; // "structure 3", "orientation 12", ...
  std::vector<bool> gradientObserved;       // present-day positions (field data)
};

/// The unit normal of bedding with this dip and dip direction (azimuth,
/// degrees clockwise from north): (sin d sin a, sin d cos a, cos d). Dips
/// above 90 degrees are overturned beds (the normal points down).
Eigen::Vector3d beddingNormal(double dipDegrees, double dipDirectionDegrees);

/// The constraints of every series of the interpretation (one entry per
/// series, in the order of `interpretation.series`). Contacts and
/// observations of unordered series are left out (their surfaces are not
/// known). `spacing` is the distance between contact samples (map units;
/// 0 picks 1% of the map diagonal). Data that name an unknown rock or fall
/// outside the map are skipped with a warning naming them.
std::vector<SeriesConstraints> mapConstraints(const MapDocument& document,
  const MapInterpretation& interpretation, std::vector<std::string>* warnings = nullptr,
  double spacing = 0.0);
}

namespace geosketch
{
/// The series from oldest to youngest: a series after the one it overlies,
/// siblings (series overlying the same one) in the order of their ids. The
/// result holds indices into `interpretation.series`; rank[i] is the
/// position of series i in it.
std::vector<int> seriesByAge(const MapInterpretation& interpretation, std::vector<int>* rank = nullptr);
}
