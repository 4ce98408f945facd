// One series of a geologic model solved from its constraints: the series'
// HBRBF and the value of the base of each of its rocks (GeologicModel.h).
// The surfaces' values are unknowns chained by the legend's thicknesses;
// field data are restored through the series' faults first. Pure: the same
// inputs give the same solution, which is what lets a model be built again
// solving only the series whose inputs changed (GeologicModeller.h).
#pragma once

#include "GeologicModel.h"
#include "GradientLengths.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
/// Carries a present-day point back through the faults that displace a series.
using Restore = std::function<Point3(const Point3&)>;
/// A drift term of the solve (a fault-block indicator), given at a point.
using Drift = std::function<double(const Point3&)>;

struct SeriesSolution
{
  bool ok = false;
  std::string message;        // why it was not built
  Hbrbf field;
  std::vector<double> base;   // v_a per rock (-inf for the oldest rock of a root series)
  std::vector<bool> fromData; // false: v_a filled in (no contact of that rock)
  HbrbfReport report;
  std::vector<double> drift;  // the drifts' coefficients
  GradientLengths lengths;    // the orientations' gradients lengthened by the rocks' thickness
};

/// "series 3 (A, B, C)": how messages name a series.
std::string seriesLabel(const SeriesOutcome& series);

/// The legend's thickness of each rock of the series (nothing where the
/// legend gives none), the input solveSeries reads the legend through.
std::vector<std::optional<double>> legendThicknesses(const MapDocument& document, const SeriesOutcome& series);

/// Solves one series. `thickness[a]` is the true thickness of rock a (from
/// the legend): where it is known the base of rock a + 1 lies that far
/// above the base of rock a. Observed (field) positions are carried back
/// through `restore` before they constrain the series; `drifts` add solved
/// drift terms (inferFaultThrows). Never throws: a series that cannot be
/// built says why in `message`.
SeriesSolution solveSeries(const std::string& label, const SeriesOutcome& series, const SeriesConstraints& constraints,
  const std::vector<std::optional<double>>& thickness, const Box3& box, const GeologicModelOptions& options,
  const Restore& restore, const std::vector<Drift>& drifts);
}
