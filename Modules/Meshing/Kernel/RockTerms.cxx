#include "RockTerms.h"

#include <stdexcept>
#include <string>

namespace geosketch
{
std::uint64_t termDependence(const GeologicModel& model, const RockTerm& t)
{
  if (t.kind == RockTerm::Fault)
    return (std::uint64_t(1) << t.index) - 1; // the younger faults
  if (t.kind == RockTerm::Series)
    return model.faultsDisplacingSeries(t.index);
  return 0;
}

std::vector<std::vector<RockTerm>> rockTerms(const GeologicModel& model, bool cut)
{
  const Box3& box = model.box();
  const std::size_t seriesCount = model.numberOfSeries(), faultCount = model.faults().size();
  const auto& order = model.seriesByAge();
  std::vector<int> rank(seriesCount, 0);
  for (std::size_t r = 0; r < order.size(); ++r)
    rank[static_cast<std::size_t>(order[r])] = static_cast<int>(r);
  const int rocks = static_cast<int>(model.rockNames().size());
  // The oldest series is the youngest of the roots (a contacts graph of
  // unconnected parts has several): GeologicModel::rockAt, which looks from
  // the youngest series down, stops at it, so the rocks of an older root are
  // nowhere, and have no solid.
  int oldest = -1;
  for (auto it = order.rbegin(); it != order.rend() && oldest < 0; ++it)
    if (model.seriesIsOldest(*it))
      oldest = *it;
  std::vector<std::vector<RockTerm>> out(static_cast<std::size_t>(rocks));
  for (int r = 0; r < rocks; ++r)
  {
    const int s = model.seriesOfRock(r), a = model.ageOfRock(r);
    if (!model.seriesBuilt(s) || (model.seriesIsOldest(s) && s != oldest))
      continue;
    auto& terms = out[static_cast<std::size_t>(r)];
    int inSeries = 0;
    for (int q = 0; q < rocks; ++q)
      inSeries += model.seriesOfRock(q) == s;
    if (a > 0 || !model.seriesIsOldest(s))
      terms.push_back({ RockTerm::Series, s, 1.0, model.surfaceValue(s, a) });
    if (a + 1 < inSeries)
      terms.push_back({ RockTerm::Series, s, -1.0, model.surfaceValue(s, a + 1) });
    for (std::size_t t = 0; t < seriesCount; ++t)
      if (rank[t] > rank[static_cast<std::size_t>(s)] && model.seriesBuilt(static_cast<int>(t)) &&
        !model.seriesIsOldest(static_cast<int>(t)))
        terms.push_back({ RockTerm::Series, static_cast<int>(t), -1.0, model.surfaceValue(static_cast<int>(t), 0) });
    for (int axis = 0; axis < 3; ++axis)
    {
      terms.push_back({ RockTerm::Coordinate, axis, 1.0, box.min(axis) });
      terms.push_back({ RockTerm::Coordinate, axis, -1.0, box.max(axis) });
    }
    if (cut)
      terms.push_back({ RockTerm::Cut, 0, -1.0, 0.0 });
    // (An exact clause holds the rock's terms but the box's, and a side of
    // every fault: CsgTetrahedra takes 64 literals.)
    if (terms.size() - 6 + faultCount > 64)
      throw std::invalid_argument("rock solids: at most 64 terms per fault block; rock " +
        model.rockNames()[static_cast<std::size_t>(r)] + " has " + std::to_string(terms.size() - 6 + faultCount));
  }
  return out;
}
}
