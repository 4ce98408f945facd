#include "GeologicModeller.h"

#include "DisplacedSeries.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

namespace geosketch
{
namespace
{
/// Ids of functions, unique in the process.
std::uint64_t nextFunctionId()
{
  static std::atomic<std::uint64_t> counter{ 0 };
  return ++counter;
}

bool sameStructure(const Structure& a, const Structure& b)
{
  return a.type == b.type && a.at == b.at && a.trace == b.trace && a.dip == b.dip && a.dipDirection == b.dipDirection &&
    a.strike == b.strike && a.limbDip == b.limbDip && a.hangingWall == b.hangingWall && a.throwValue == b.throwValue &&
    a.throwProfile == b.throwProfile && a.surfacePoints == b.surfacePoints;
}

bool sameFrame(const MapFrame& a, const MapFrame& b)
{
  return a.bounds.xmin == b.bounds.xmin && a.bounds.ymin == b.bounds.ymin && a.bounds.xmax == b.bounds.xmax &&
    a.bounds.ymax == b.bounds.ymax && a.top == b.top && a.bottom == b.bottom;
}

bool sameSeries(const SeriesOutcome& a, const SeriesOutcome& b)
{
  // (The id and the unconformity name the series in messages only: the
  // label, compared with them, carries the id.)
  return a.rocks == b.rocks && a.ordered == b.ordered && a.parent.has_value() == b.parent.has_value() &&
    a.message == b.message;
}

bool sameConstraints(const SeriesConstraints& a, const SeriesConstraints& b)
{
  if (a.points.size() != b.points.size() || a.gradients.size() != b.gradients.size() ||
    a.gradientObserved != b.gradientObserved)
    return false;
  for (std::size_t k = 0; k < a.points.size(); ++k)
    if (a.points[k].position != b.points[k].position || a.points[k].surface != b.points[k].surface ||
      a.points[k].observed != b.points[k].observed)
      return false;
  for (std::size_t k = 0; k < a.gradients.size(); ++k)
    if (a.gradients[k].position != b.gradients[k].position || a.gradients[k].gradient != b.gradients[k].gradient)
      return false;
  return true;
}

/// Drops the entries no build among the last `kept` used.
template <class Entries>
void forget(Entries& entries, long long build, int kept)
{
  entries.erase(std::remove_if(entries.begin(), entries.end(),
                  [&](const auto& e) { return e.usedBy <= build - kept; }),
    entries.end());
}
}

GeologicModeller::GeologicModeller(const GeologicModelOptions& options)
  : Options(options)
{
}

void GeologicModeller::clear()
{
  Faults.clear();
  Series.clear();
}

GeologicModel GeologicModeller::build(const MapDocument& given, const MapInterpretation& in, GeologicModelReport* reportOut)
{
  // The model is made of the structures the interpretation found: the
  // document's, then the symbols recognized from its strokes.
  std::optional<MapDocument> withSymbols;
  if (in.structures.size() > given.structures.size())
  {
    withSymbols = given;
    withSymbols->structures = in.structures;
  }
  const MapDocument& doc = withSymbols ? *withSymbols : given;
  ++Builds;
  Last = {};
  GeologicModelReport report;
  GeologicModel model;
  model.Box = modelBox(doc.map);
  std::vector<int> rank;
  model.Order = geosketch::seriesByAge(in, &rank);
  for (std::size_t s = 0; s < in.series.size(); ++s)
    for (std::size_t a = 0; a < in.series[s].rocks.size(); ++a)
    {
      model.RockNames.push_back(in.series[s].rocks[a]);
      model.RockSeries.push_back(static_cast<int>(s));
      model.RockAge.push_back(static_cast<int>(a));
    }

  // Faults, youngest first, each restored through the younger ones.
  std::vector<FaultModelReport> faultReports;
  for (int k = static_cast<int>(doc.structures.size()) - 1; k >= 0; --k)
  {
    const Structure& st = doc.structures[static_cast<std::size_t>(k)];
    if (!isFault(st.type))
      continue;
    const double throwValue = faultThrow(doc, k);
    FaultEntry* entry = nullptr;
    for (FaultEntry& e : Faults)
      if (e.index == k && e.throwValue == throwValue && e.younger == model.FaultIds && sameStructure(e.structure, st) &&
        sameFrame(e.frame, doc.map))
      {
        entry = &e;
        break;
      }
    if (entry)
      ++Last.faultsKept;
    else
    {
      ++Last.faultsSolved;
      FaultEntry e;
      e.structure = st;
      e.index = k;
      e.frame = doc.map;
      e.throwValue = throwValue;
      e.younger = model.FaultIds;
      e.solution = solveFault(doc, k, throwValue, model.Faults);
      e.id = e.solution.built ? nextFunctionId() : 0;
      Faults.push_back(std::move(e));
      entry = &Faults.back();
    }
    entry->usedBy = Builds;
    if (entry->solution.built)
    {
      model.Faults.push_back(entry->solution.fault);
      model.FaultStructure.push_back(k);
      model.FaultIds.push_back(entry->id);
    }
    else
      report.errors.push_back(entry->solution.report.message + "; the fault is left out of the model");
    faultReports.insert(faultReports.begin(), entry->solution.report);
  }
  report.faults = std::move(faultReports);
  const auto displaced = displacedSeries(doc, in, rank);

  // Series.
  const auto constraints = mapConstraints(doc, in, &report.warnings, Options.contactSpacing);
  int next = 0;
  model.Series.resize(in.series.size());
  for (std::size_t s = 0; s < in.series.size(); ++s)
  {
    GeologicModel::SeriesField& field = model.Series[s];
    field.root = !in.series[s].parent;
    for (std::size_t a = 0; a < in.series[s].rocks.size(); ++a)
      field.rocks.push_back(next++);
    SeriesModelReport sr;
    sr.series = static_cast<int>(s);
    sr.rocks = in.series[s].rocks;
    std::vector<std::uint64_t> faultIds;
    for (std::size_t f = 0; f < model.Faults.size(); ++f)
    {
      const auto& list = displaced[static_cast<std::size_t>(model.FaultStructure[f])];
      if (std::find(list.begin(), list.end(), int(s)) != list.end())
      {
        field.faults.push_back(static_cast<int>(f));
        sr.faults.push_back(model.FaultStructure[f]);
        faultIds.push_back(model.FaultIds[f]);
      }
    }
    const std::string label = seriesLabel(in.series[s]);
    std::vector<std::optional<double>> thickness = legendThicknesses(doc, in.series[s]);
    SeriesEntry* entry = nullptr;
    for (SeriesEntry& e : Series)
      if (e.label == label && e.faults == faultIds && e.thickness == thickness && sameSeries(e.series, in.series[s]) &&
        sameConstraints(e.constraints, constraints[s]))
      {
        entry = &e;
        break;
      }
    if (entry)
      ++Last.seriesKept;
    else
    {
      ++Last.seriesSolved;
      SeriesEntry e;
      e.label = label;
      e.series = in.series[s];
      e.thickness = std::move(thickness);
      e.constraints = constraints[s];
      e.faults = faultIds;
      const Restore restore = [&](const Point3& x) { return model.restoreForSeries(static_cast<int>(s), x); };
      e.solution = solveSeries(label, in.series[s], constraints[s], e.thickness, model.Box, Options, restore, {});
      e.id = e.solution.ok ? nextFunctionId() : 0;
      Series.push_back(std::move(e));
      entry = &Series.back();
    }
    entry->usedBy = Builds;
    const SeriesSolution& solution = entry->solution;
    sr.contactPoints = constraints[s].points.size();
    sr.gradients = constraints[s].gradients.size();
    sr.solve = solution.report;
    if (solution.ok && sr.solve.greedy)
    {
      // (Dense data: what the solve could meet, said with the build.)
      std::ostringstream line;
      line << label << ": " << sr.solve.valueConstraints << " contact points and " << sr.solve.gradientConstraints
           << " orientations are more than one dense solve takes (" << Options.denseLimit
           << " unknowns): solved by greedy centre selection on " << sr.solve.valueCentres << " of the points and "
           << sr.solve.gradientCentres << " of the orientations";
      line << std::setprecision(3);
      if (sr.solve.correctionPoints > 0)
        line << ", missing points by up to " << sr.solve.maxValueResidualBeforeCorrection
             << " m, then corrected locally through all " << sr.solve.correctionPoints << " points (support "
             << sr.solve.correctionRadius << " m)";
      line << "; the largest miss is " << sr.solve.maxValueResidual << " m at a point and "
           << sr.solve.maxGradientResidual << " at an orientation";
      report.warnings.push_back(line.str());
    }
    if (solution.ok && solution.lengths.lengthened > 0)
    {
      std::ostringstream line;
      line << std::setprecision(3) << label << ": " << solution.lengths.lengthened << " of "
           << constraints[s].gradients.size()
           << " orientations' gradients lengthened by the local thickness of the rocks around them (factors "
           << solution.lengths.smallest << " to " << solution.lengths.largest << "; median thickness";
      for (std::size_t a = 0; a < solution.lengths.medianThickness.size(); ++a)
        if (!std::isnan(solution.lengths.medianThickness[a]))
          line << " " << in.series[s].rocks[a] << " " << solution.lengths.medianThickness[a] << " m";
      line << ")";
      report.warnings.push_back(line.str());
    }
    if (solution.ok && solution.report.turnedProbes > 0)
    {
      const HbrbfReport& r = solution.report;
      std::ostringstream line;
      line << label << ": the field turned against its orientations at " << r.turnedProbes << " of its check points; ";
      if (r.monotoneGradients > 0)
        line << r.monotoneGradients << " gradients were added there (of " << r.monotoneSolves
             << " more solves, the one turning least is kept); it now turns at " << r.turnedProbesLeft;
      else
        line << "gradients added there in " << r.monotoneSolves
             << " more solves did not make it turn less (the orientations, carried there, disagree with the "
                "contacts), and the field is kept as it was";
      report.warnings.push_back(line.str());
    }
    sr.surfaceValues = solution.base;
    sr.surfaceFromData = solution.fromData;
    sr.built = solution.ok;
    sr.message = solution.message;
    if (!solution.ok && in.series[s].ordered) // the interpretation warns of unordered ones
      report.errors.push_back(solution.message + "; no solid is built for it");
    field.built = solution.ok;
    field.field = solution.field;
    field.base = solution.base;
    field.id = entry->id;
    report.series.push_back(std::move(sr));
  }
  forget(Faults, Builds, KeptBuilds);
  forget(Series, Builds, KeptBuilds);
  if (reportOut)
    *reportOut = std::move(report);
  return model;
}
}
