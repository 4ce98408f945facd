#include "SeriesSolution.h"

#include <cmath>
#include <limits>

namespace geosketch
{
namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double MinusInfinity = -std::numeric_limits<double>::infinity();
}

std::string seriesLabel(const SeriesOutcome& s)
{
  std::string rocks;
  for (const auto& r : s.rocks)
    rocks += (rocks.empty() ? "" : ", ") + r;
  return "series " + std::to_string(s.id) + " (" + rocks + ")";
}

std::vector<std::optional<double>> legendThicknesses(const MapDocument& document, const SeriesOutcome& series)
{
  std::vector<std::optional<double>> out;
  out.reserve(series.rocks.size());
  for (const auto& rock : series.rocks)
  {
    const RockLegend* legend = document.findRock(rock);
    out.push_back(legend ? legend->thickness : std::nullopt);
  }
  return out;
}

SeriesSolution solveSeries(const std::string& label, const SeriesOutcome& series, const SeriesConstraints& c,
  const std::vector<std::optional<double>>& thickness, const Box3& box, const GeologicModelOptions& modelOptions,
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
    const std::optional<double> below = a > 0 && static_cast<std::size_t>(a - 1) < thickness.size()
      ? thickness[static_cast<std::size_t>(a - 1)] : std::nullopt;
    if (a > first && below && *below > 0)
    {
      chain[a] = chain[a - 1];
      offset[a] = offset[a - 1] + *below;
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
  if (modelOptions.thicknessGradients)
  {
    // Gradients as long as the rocks around them are thin (GradientLengths.h).
    std::vector<Point3> positions;
    std::vector<int> surfaces;
    positions.reserve(values.size()), surfaces.reserve(values.size());
    for (std::size_t i = 0, k = 0; k < c.points.size(); ++k)
      if (c.points[k].surface >= first && c.points[k].surface < n)
        positions.push_back(values[i++].position), surfaces.push_back(c.points[k].surface);
    out.lengths = gradientLengths(positions, surfaces, n, gradients);
    for (std::size_t k = 0; k < gradients.size(); ++k)
      gradients[k].gradient *= out.lengths.factor[k];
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
  options.greedyLimit = modelOptions.greedyLimit;
  options.unknowns = unknowns;
  options.monotoneProbes = modelOptions.monotoneProbes;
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
}
