#include "GeologicModel.h"

#include "FaultSurface.h"
#include "PolylineFilters.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>

namespace geosketch
{
namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double MinusInfinity = -std::numeric_limits<double>::infinity();

std::string seriesLabel(const SeriesOutcome& s)
{
  std::string rocks;
  for (const auto& r : s.rocks)
    rocks += (rocks.empty() ? "" : ", ") + r;
  return "series " + std::to_string(s.id) + " (" + rocks + ")";
}

std::string faultLabel(const Structure& st, int index)
{
  return std::string(structureTypeName(st.type)) + " (structure " + std::to_string(index) + ")";
}

using Restore = std::function<Point3(const Point3&)>;
using Drift = std::function<double(const Point3&)>;

struct SeriesSolution
{
  bool ok = false;
  std::string message;
  Hbrbf field;
  std::vector<double> base;
  std::vector<bool> fromData;
  HbrbfReport report;
  std::vector<double> drift; // coefficients of the drifts
};

/// Solves one series: unknown surface values chained by the legend's
/// thicknesses (see GeologicModel.h), the positions restored first.
SeriesSolution solveSeries(const std::string& label, const SeriesOutcome& series,
  const SeriesConstraints& c, const MapDocument& doc, const Box3& box, const GeologicModelOptions& modelOptions,
  const Restore& restore, const std::vector<Drift>& drifts)
{
  SeriesSolution out;
  const int n = static_cast<int>(series.rocks.size());
  const bool root = !series.parent;
  const int first = root ? 1 : 0; // the oldest surface that exists
  out.base.assign(static_cast<std::size_t>(n), NaN);
  out.fromData.assign(static_cast<std::size_t>(n), false);
  if (root)
    out.base[0] = MinusInfinity;
  if (!series.ordered)
  {
    out.message = label + " is not ordered" + (series.message.empty() ? "" : ": " + series.message);
    return out;
  }
  if (root && n == 1)
  {
    out.ok = true; // one rock fills the series: nothing to interpolate
    return out;
  }
  // Chains of surfaces linked by known thicknesses: chain[a], offset[a].
  std::vector<int> chain(static_cast<std::size_t>(n), -1);
  std::vector<double> offset(static_cast<std::size_t>(n), 0.0);
  int chains = 0;
  for (int a = first; a < n; ++a)
  {
    const RockLegend* below = a > 0 ? doc.findRock(series.rocks[static_cast<std::size_t>(a - 1)]) : nullptr;
    if (a > first && below && below->thickness && *below->thickness > 0)
    {
      chain[a] = chain[a - 1];
      offset[a] = offset[a - 1] + *below->thickness;
    }
    else
      chain[a] = chains++;
  }
  std::vector<int> pointsOn(static_cast<std::size_t>(n), 0);
  for (const auto& p : c.points)
    if (p.surface >= first && p.surface < n)
      ++pointsOn[static_cast<std::size_t>(p.surface)];
  std::vector<char> chainHasData(static_cast<std::size_t>(chains), 0);
  for (int a = first; a < n; ++a)
    if (pointsOn[a])
      chainHasData[chain[a]] = 1;
  int gauge = -1, unknowns = 0;
  std::vector<int> unknownOf(static_cast<std::size_t>(chains), -1);
  for (int k = 0; k < chains; ++k)
    if (chainHasData[k])
    {
      if (gauge < 0)
        gauge = k;
      else
        unknownOf[k] = unknowns++;
    }
  if (gauge < 0)
  {
    out.message = label + " has no contact: its surfaces cannot be placed";
    return out;
  }
  std::vector<ValueConstraint> values;
  std::vector<bool> observed;
  values.reserve(c.points.size());
  for (const auto& p : c.points)
    if (p.surface >= first && p.surface < n)
    {
      values.push_back({ p.observed ? restore(p.position) : p.position, offset[p.surface],
        unknownOf[chain[p.surface]] });
      observed.push_back(p.observed);
    }
  std::vector<GradientConstraint> gradients;
  gradients.reserve(c.gradients.size());
  for (std::size_t k = 0; k < c.gradients.size(); ++k)
  {
    const auto& g = c.gradients[k];
    gradients.push_back({ c.gradientObserved[k] ? restore(g.position) : g.position, g.gradient });
  }
  if (gradients.empty())
  {
    // Without gradients only known, distinct values fix the function.
    bool distinct = false;
    for (const auto& v : values)
      distinct = distinct || (v.value != values.front().value);
    if (unknowns > 0 || !distinct)
    {
      out.message = label +
        " has contacts but no orientation: add a dip-strike, a fold or an orientation "
        "measured in one of its rocks";
      return out;
    }
  }
  HbrbfOptions options;
  options.mergeDistance = modelOptions.mergeDistance;
  options.denseLimit = modelOptions.denseLimit;
  options.unknowns = unknowns;
  for (const auto& d : drifts)
  {
    std::vector<double> column;
    column.reserve(values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
      column.push_back(observed[i] ? d(values[i].position) : 0.0); // the sketch is pre-fault
    options.drifts.push_back(std::move(column));
  }
  try
  {
    out.field = Hbrbf::solve(values, gradients, box, options, &out.report);
  }
  catch (const std::exception& e)
  {
    std::string why = e.what();
    if (why.rfind("HBRBF: ", 0) == 0)
      why = why.substr(7);
    out.message = label + ": " + why;
    return out;
  }
  for (std::size_t d = 0; d < drifts.size(); ++d)
    out.drift.push_back(out.field.driftCoefficient(static_cast<int>(d)));
  for (int a = first; a < n; ++a)
    if (chainHasData[chain[a]])
    {
      const int u = unknownOf[chain[a]];
      out.base[a] = offset[a] + (u >= 0 ? out.field.unknownValue(u) : 0.0);
      out.fromData[a] = pointsOn[a] > 0;
    }
  // The age order read from the field must agree with the interpretation.
  int previous = -1;
  for (int a = first; a < n; ++a)
  {
    if (std::isnan(out.base[a]))
      continue;
    if (previous >= 0 && !(out.base[a] > out.base[previous]))
    {
      out.message = label + ": the field puts the base of " + series.rocks[a] + " (value " +
        std::to_string(out.base[a]) + ") at or below the base of " + series.rocks[previous] +
        " (" + std::to_string(out.base[previous]) + "), though " + series.rocks[a] +
        " is younger: the contacts and the orientations disagree";
      return out;
    }
    previous = a;
  }
  // Surfaces without data: between known neighbours, half-way; beyond the
  // youngest known one, one mean thickness further.
  std::vector<int> known;
  for (int a = first; a < n; ++a)
    if (!std::isnan(out.base[a]))
      known.push_back(a);
  double meanThickness = 0.0;
  if (known.size() >= 2)
    meanThickness = (out.base[known.back()] - out.base[known.front()]) / (known.back() - known.front());
  else
    meanThickness = 0.1 * (box.max.z() - box.min.z());
  for (int a = first; a < n; ++a)
  {
    if (!std::isnan(out.base[a]))
      continue;
    int lo = -1, hi = -1;
    for (int k : known)
    {
      if (k < a)
        lo = k;
      if (k > a && hi < 0)
        hi = k;
    }
    if (lo >= 0 && hi >= 0)
      out.base[a] = out.base[lo] + (out.base[hi] - out.base[lo]) * double(a - lo) / double(hi - lo);
    else if (lo >= 0)
      out.base[a] = out.base[lo] + meanThickness * (a - lo);
    else
      out.base[a] = out.base[hi] - meanThickness * (hi - a);
  }
  out.ok = true;
  return out;
}

/// The series whose map regions a fault trace crosses.
std::vector<int> seriesCrossed(const Structure& st, const MapInterpretation& in, double spacing)
{
  std::vector<int> crossed;
  if (!in.graph)
    return crossed;
  for (const auto& p : resampleEquidistant(st.trace, spacing))
    if (const auto loc = in.graph->locate(p))
      for (std::size_t s = 0; s < in.series.size(); ++s)
        if (in.series[s].id == loc->series &&
          std::find(crossed.begin(), crossed.end(), int(s)) == crossed.end())
          crossed.push_back(static_cast<int>(s));
  return crossed;
}

/// Which series each fault displaces (see GeologicModel.h).
std::vector<std::vector<int>> seriesDisplaced(const MapDocument& doc, const MapInterpretation& in,
  const std::vector<int>& rank)
{
  const bool sketched = in.graph && !in.graph->contacts().empty();
  std::vector<std::vector<int>> out(doc.structures.size());
  for (std::size_t k = 0; k < doc.structures.size(); ++k)
  {
    if (!isFault(doc.structures[k].type))
      continue;
    int youngest = static_cast<int>(in.series.size()) - 1;
    if (sketched)
    {
      youngest = -1;
      for (int s : seriesCrossed(doc.structures[k], in, 0.005 * doc.map.bounds.diagonal()))
        youngest = std::max(youngest, rank[static_cast<std::size_t>(s)]);
    }
    for (std::size_t s = 0; s < in.series.size(); ++s)
      if (rank[s] <= youngest)
        out[k].push_back(static_cast<int>(s));
  }
  return out;
}

Box3 modelBox(const MapFrame& map)
{
  return { Point3(map.bounds.xmin, map.bounds.ymin, map.bottom),
    Point3(map.bounds.xmax, map.bounds.ymax, map.top) };
}

/// The faults of the document, youngest first, each restored through the
/// younger ones; throws[k] overrides the throw of structure k when set.
struct BuiltFaults
{
  std::vector<FaultDisplacement> faults; // youngest first
  std::vector<int> structureOf;          // structure index of each
  std::vector<FaultModelReport> reports; // in document order
};

BuiltFaults buildFaults(const MapDocument& doc, const std::vector<std::optional<double>>& throws,
  std::vector<std::string>& errors)
{
  BuiltFaults out;
  const Box3 box = modelBox(doc.map);
  const double spacing = doc.map.bounds.diagonal() / 20.0;
  for (int k = static_cast<int>(doc.structures.size()) - 1; k >= 0; --k)
  {
    const Structure& st = doc.structures[static_cast<std::size_t>(k)];
    if (!isFault(st.type))
      continue;
    FaultModelReport report;
    report.structure = k;
    report.throwValue = throws[static_cast<std::size_t>(k)] ? *throws[static_cast<std::size_t>(k)]
                                                            : (st.throwValue ? *st.throwValue : doc.defaultThrow());
    try
    {
      FaultConstraints c = faultConstraints(st, doc.map, spacing, k);
      for (const auto& younger : out.faults)
      {
        for (auto& v : c.values)
          v.position = younger.restore(v.position);
        for (auto& g : c.gradients)
          g.position = younger.restore(g.position);
      }
      Hbrbf surface = Hbrbf::solve(c.values, c.gradients, box, 1e-9, &report.solve);
      out.faults.emplace_back(st, doc.map, std::move(surface), report.throwValue);
      out.structureOf.push_back(k);
      report.built = true;
    }
    catch (const std::exception& e)
    {
      std::string why = e.what();
      if (why.rfind("HBRBF: ", 0) == 0)
        why = faultLabel(st, k) + ": " + why.substr(7);
      report.message = why;
      errors.push_back(why + "; the fault is left out of the model");
    }
    out.reports.insert(out.reports.begin(), report);
  }
  return out;
}
}

GeologicModel GeologicModel::build(const MapDocument& doc, const MapInterpretation& in,
  GeologicModelReport* reportOut, const GeologicModelOptions& options)
{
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

  // Faults, youngest first.
  BuiltFaults faults = buildFaults(doc, std::vector<std::optional<double>>(doc.structures.size()), report.errors);
  model.Faults = std::move(faults.faults);
  model.FaultStructure = faults.structureOf;
  report.faults = std::move(faults.reports);
  const auto displaced = seriesDisplaced(doc, in, rank);

  // Series.
  const auto constraints = mapConstraints(doc, in, &report.warnings, options.contactSpacing);
  int next = 0;
  model.Series.resize(in.series.size());
  for (std::size_t s = 0; s < in.series.size(); ++s)
  {
    SeriesField& field = model.Series[s];
    field.root = !in.series[s].parent;
    for (std::size_t a = 0; a < in.series[s].rocks.size(); ++a)
      field.rocks.push_back(next++);
    SeriesModelReport sr;
    sr.series = static_cast<int>(s);
    sr.rocks = in.series[s].rocks;
    for (std::size_t f = 0; f < model.Faults.size(); ++f)
    {
      const auto& list = displaced[static_cast<std::size_t>(faults.structureOf[f])];
      if (std::find(list.begin(), list.end(), int(s)) != list.end())
      {
        field.faults.push_back(static_cast<int>(f));
        sr.faults.push_back(faults.structureOf[f]);
      }
    }
    const Restore restore = [&](const Point3& x) { return model.restoreForSeries(static_cast<int>(s), x); };
    SeriesSolution solution = solveSeries(seriesLabel(in.series[s]), in.series[s], constraints[s], doc,
      model.Box, options, restore, {});
    sr.contactPoints = constraints[s].points.size();
    sr.gradients = constraints[s].gradients.size();
    sr.solve = solution.report;
    sr.surfaceValues = solution.base;
    sr.surfaceFromData = solution.fromData;
    sr.built = solution.ok;
    sr.message = solution.message;
    if (!solution.ok && in.series[s].ordered) // the interpretation warns of unordered ones
      report.errors.push_back(solution.message + "; no solid is built for it");
    field.built = solution.ok;
    field.field = std::move(solution.field);
    field.base = std::move(solution.base);
    report.series.push_back(std::move(sr));
  }
  if (reportOut)
    *reportOut = std::move(report);
  return model;
}

int GeologicModel::rockIndex(const std::string& name) const
{
  auto it = std::find(RockNames.begin(), RockNames.end(), name);
  return it == RockNames.end() ? -1 : static_cast<int>(it - RockNames.begin());
}

Point3 GeologicModel::restoreForSeries(int s, const Point3& x) const
{
  Point3 p = x;
  for (int f : Series.at(static_cast<std::size_t>(s)).faults)
    p = Faults[static_cast<std::size_t>(f)].restore(p);
  return p;
}

double GeologicModel::faultValue(int structure, const Point3& x) const
{
  Point3 p = x;
  for (std::size_t f = 0; f < Faults.size(); ++f)
  {
    if (FaultStructure[f] == structure)
      return Faults[f].surface().value(p);
    p = Faults[f].restore(p); // a younger fault
  }
  return std::numeric_limits<double>::quiet_NaN();
}

Eigen::Vector3d GeologicModel::faultGradient(int structure, const Point3& x) const
{
  Point3 p = x;
  for (std::size_t f = 0; f < Faults.size(); ++f)
  {
    if (FaultStructure[f] == structure)
      return Faults[f].surface().gradient(p);
    p = Faults[f].restore(p);
  }
  return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
}

std::uint64_t GeologicModel::blockOf(const Point3& x) const
{
  std::uint64_t mask = 0;
  Point3 p = x;
  for (std::size_t f = 0; f < Faults.size() && f < 64; ++f)
  {
    if (Faults[f].surface().value(p) > 0)
      mask |= std::uint64_t(1) << f;
    p = Faults[f].restore(p);
  }
  return mask;
}

namespace
{
bool inBlock(std::uint64_t mask, std::size_t f)
{
  return f < 64 && ((mask >> f) & 1);
}
}

double GeologicModel::seriesValueInBlock(int s, const Point3& x, std::uint64_t mask) const
{
  const SeriesField& series = Series.at(static_cast<std::size_t>(s));
  Point3 p = x;
  for (int f : series.faults)
    p = Faults[static_cast<std::size_t>(f)].restoreAs(p, inBlock(mask, static_cast<std::size_t>(f)));
  return series.field.value(p);
}

Eigen::Vector3d GeologicModel::seriesGradientInBlock(int s, const Point3& x, std::uint64_t mask) const
{
  const SeriesField& series = Series.at(static_cast<std::size_t>(s));
  Point3 p = x;
  for (int f : series.faults)
    p = Faults[static_cast<std::size_t>(f)].restoreAs(p, inBlock(mask, static_cast<std::size_t>(f)));
  return series.field.gradient(p);
}

double GeologicModel::faultValueInBlock(int f, const Point3& x, std::uint64_t mask) const
{
  Point3 p = x;
  for (int g = 0; g < f; ++g)
    p = Faults[static_cast<std::size_t>(g)].restoreAs(p, inBlock(mask, static_cast<std::size_t>(g)));
  return Faults.at(static_cast<std::size_t>(f)).surface().value(p);
}

Eigen::Vector3d GeologicModel::faultGradientInBlock(int f, const Point3& x, std::uint64_t mask) const
{
  Point3 p = x;
  for (int g = 0; g < f; ++g)
    p = Faults[static_cast<std::size_t>(g)].restoreAs(p, inBlock(mask, static_cast<std::size_t>(g)));
  return Faults.at(static_cast<std::size_t>(f)).surface().gradient(p);
}

double GeologicModel::seriesInBlock(int s, const Point3& x, std::uint64_t mask, Eigen::Vector3d* gradient) const
{
  const SeriesField& series = Series.at(static_cast<std::size_t>(s));
  Point3 p = x;
  for (int f : series.faults)
    p = Faults[static_cast<std::size_t>(f)].restoreAs(p, inBlock(mask, static_cast<std::size_t>(f)));
  return gradient ? series.field.valueAndGradient(p, *gradient) : series.field.value(p);
}

double GeologicModel::faultInBlock(int f, const Point3& x, std::uint64_t mask, Eigen::Vector3d* gradient) const
{
  Point3 p = x;
  for (int g = 0; g < f; ++g)
    p = Faults[static_cast<std::size_t>(g)].restoreAs(p, inBlock(mask, static_cast<std::size_t>(g)));
  const Hbrbf& surface = Faults.at(static_cast<std::size_t>(f)).surface();
  return gradient ? surface.valueAndGradient(p, *gradient) : surface.value(p);
}

std::uint64_t GeologicModel::faultsDisplacingSeries(int s) const
{
  std::uint64_t mask = 0;
  for (int f : Series.at(static_cast<std::size_t>(s)).faults)
    mask |= std::uint64_t(1) << f;
  return mask;
}

bool GeologicModel::seriesBuilt(int s) const
{
  return Series.at(static_cast<std::size_t>(s)).built;
}

double GeologicModel::seriesValue(int s, const Point3& x) const
{
  return Series.at(static_cast<std::size_t>(s)).field.value(restoreForSeries(s, x));
}

Eigen::Vector3d GeologicModel::seriesGradient(int s, const Point3& x) const
{
  return Series.at(static_cast<std::size_t>(s)).field.gradient(restoreForSeries(s, x));
}

double GeologicModel::surfaceValue(int s, int age) const
{
  return Series.at(static_cast<std::size_t>(s)).base.at(static_cast<std::size_t>(age));
}

int GeologicModel::rockInSeries(const SeriesField& s, double f) const
{
  int age = 0;
  for (std::size_t a = 1; a < s.base.size(); ++a)
    if (f >= s.base[a])
      age = static_cast<int>(a);
  return s.rocks[static_cast<std::size_t>(age)];
}

int GeologicModel::rockAt(const Point3& x) const
{
  const double tol = 1e-9 * (Box.max - Box.min).maxCoeff();
  if ((x.array() < Box.min.array() - tol).any() || (x.array() > Box.max.array() + tol).any())
    return Outside;
  for (auto it = Order.rbegin(); it != Order.rend(); ++it)
  {
    const int s = *it;
    const SeriesField& series = Series[static_cast<std::size_t>(s)];
    if (series.root)
    {
      if (!series.built)
        return Undecided;
      if (series.base.size() == 1)
        return series.rocks.front();
      return rockInSeries(series, seriesValue(s, x));
    }
    if (!series.built)
      continue;
    const double f = seriesValue(s, x);
    if (f >= series.base.front())
      return rockInSeries(series, f);
  }
  return Undecided;
}

void GeologicModel::classify(const Point3* points, std::size_t count, int* rocks) const
{
  for (std::size_t k = 0; k < count; ++k)
    rocks[k] = rockAt(points[k]);
}

std::vector<ThrowEstimate> inferFaultThrows(
  const MapDocument& doc, const MapInterpretation& in, const GeologicModelOptions& options)
{
  std::vector<std::string> errors;
  // The fault surfaces without displacement (throw 0): the drift replaces it.
  BuiltFaults faults = buildFaults(doc, std::vector<std::optional<double>>(doc.structures.size(), 0.0), errors);
  std::vector<int> rank;
  seriesByAge(in, &rank);
  const auto displaced = seriesDisplaced(doc, in, rank);
  const auto constraints = mapConstraints(doc, in, nullptr, options.contactSpacing);
  const Box3 box = modelBox(doc.map);
  std::vector<ThrowEstimate> out;
  std::vector<double> weighted(faults.faults.size(), 0.0);
  std::vector<std::size_t> hanging(faults.faults.size(), 0), foot(faults.faults.size(), 0);
  for (std::size_t s = 0; s < in.series.size(); ++s)
  {
    std::vector<int> mine;
    std::vector<Drift> drifts;
    for (std::size_t f = 0; f < faults.faults.size(); ++f)
    {
      const auto& list = displaced[static_cast<std::size_t>(faults.structureOf[f])];
      if (std::find(list.begin(), list.end(), int(s)) == list.end())
        continue;
      const FaultDisplacement& fault = faults.faults[f];
      std::size_t hw = 0, fw = 0;
      for (const auto& p : constraints[s].points)
        if (p.observed)
          (fault.surface().value(p.position) > 0 ? hw : fw)++;
      if (hw == 0 || fw == 0)
        continue; // no data on one side: nothing to infer from this series
      mine.push_back(static_cast<int>(f));
      drifts.push_back([&fault](const Point3& x)
        { return fault.surface().value(x) > 0 ? fault.taper(x) : 0.0; });
    }
    if (mine.empty())
      continue;
    const SeriesSolution solution = solveSeries(seriesLabel(in.series[s]), in.series[s], constraints[s],
      doc, box, options, [](const Point3& x) { return x; }, drifts);
    if (!solution.ok)
      continue;
    for (std::size_t d = 0; d < mine.size(); ++d)
    {
      const std::size_t f = static_cast<std::size_t>(mine[d]);
      const FaultDisplacement& fault = faults.faults[f];
      // The field's rate of change along the restoration, on the hanging wall.
      double rate = 0.0;
      std::size_t count = 0, fw = 0;
      for (const auto& p : constraints[s].points)
      {
        if (!p.observed)
          continue;
        const Eigen::Vector3d r = fault.unitRestoration(p.position);
        if (r.isZero())
        {
          ++fw;
          continue;
        }
        rate += solution.field.gradient(p.position).dot(r);
        ++count;
      }
      if (count == 0 || !(std::abs(rate) > 0))
        continue;
      rate /= double(count);
      weighted[f] += double(count) * solution.drift[d] / rate;
      hanging[f] += count;
      foot[f] += fw;
    }
  }
  for (int k = 0; k < static_cast<int>(doc.structures.size()); ++k)
  {
    if (!isFault(doc.structures[static_cast<std::size_t>(k)].type))
      continue;
    ThrowEstimate e;
    e.structure = k;
    for (std::size_t f = 0; f < faults.faults.size(); ++f)
      if (faults.structureOf[f] == k && hanging[f] > 0)
      {
        e.estimated = true;
        e.signedThrow = weighted[f] / double(hanging[f]);
        e.hangingWallPoints = hanging[f];
        e.footwallPoints = foot[f];
      }
    out.push_back(e);
  }
  return out;
}

ContactHonour honouredContacts(const GeologicModel& model, const MapDocument& doc, double step)
{
  ContactHonour out;
  for (const auto& o : doc.contactObservations)
  {
    const int rock = model.rockIndex(o.rock);
    if (rock < 0)
      continue;
    if (model.rockAt(o.position) == GeologicModel::Outside)
    {
      ++out.outside;
      continue;
    }
    ++out.observations;
    // Stratigraphically above: along the series' gradient (up for upright
    // beds, down on an overturned limb).
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    const int s = model.seriesOfRock(rock);
    if (model.seriesBuilt(s))
    {
      const Eigen::Vector3d g = model.seriesGradient(s, o.position);
      if (g.norm() > 0)
        up = g.normalized();
    }
    // Points on the side of the box stay in it.
    const auto inBox = [&](const Point3& p) { return Point3(p.cwiseMax(model.box().min).cwiseMin(model.box().max)); };
    const int above = model.rockAt(inBox(o.position + step * up));
    const int below = model.rockAt(inBox(o.position - step * up));
    if (above != rock || below < 0)
      continue;
    const int series = model.seriesOfRock(rock), age = model.ageOfRock(rock);
    bool ok = false;
    if (age > 0)
      ok = model.seriesOfRock(below) == series && model.ageOfRock(below) == age - 1;
    else
    {
      const auto& order = model.seriesByAge();
      const auto rankOf = [&](int s) { return std::find(order.begin(), order.end(), s) - order.begin(); };
      ok = rankOf(model.seriesOfRock(below)) < rankOf(series);
    }
    if (ok)
      ++out.honoured;
  }
  return out;
}
}
