#include "GeologicModel.h"

#include "DisplacedSeries.h"
#include "FaultSolution.h"
#include "GeologicModeller.h"
#include "SeriesSolution.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace geosketch
{
Box3 modelBox(const MapFrame& map)
{
  return { Point3(map.bounds.xmin, map.bounds.ymin, map.bottom),
    Point3(map.bounds.xmax, map.bounds.ymax, map.top) };
}

GeologicModel GeologicModel::build(const MapDocument& doc, const MapInterpretation& in,
  GeologicModelReport* reportOut, const GeologicModelOptions& options)
{
  GeologicModeller modeller(options);
  return modeller.build(doc, in, reportOut);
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

void GeologicModel::faultsInBlock(const Point3& x, std::uint64_t mask, double* values) const
{
  Point3 p = x;
  for (std::size_t f = 0; f < Faults.size(); ++f)
  {
    const FaultDisplacement& fault = Faults[f];
    if (!inBlock(mask, f) || f + 1 == Faults.size())
    {
      values[f] = fault.surface().value(p); // (no gradient needed: restoreAs leaves p)
      continue;
    }
    Eigen::Vector3d g;
    values[f] = fault.surface().valueAndGradientMatching(p, g);
    p = fault.restoreHangingWall(p, g);
  }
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
  const auto displaced = displacedSeries(doc, in, rank);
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
      legendThicknesses(doc, in.series[s]), box, options, [](const Point3& x) { return x; }, drifts);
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
