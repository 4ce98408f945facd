// The series of a contacts graph's regions (ContactGraph.h): which contacts
// are unconformities, the series label of every region (the regions
// connected without crossing an unconformity or leaving the map share
// one), how many regions of each rock every label has (for the rule
// rock-in-two-series), and the series tree built from them (SeriesTree.h),
// kept until the next change.
//
// Labels are internal and change whenever the regions are labelled again;
// the tree's ids are the public series numbers.
//
// (Internal to the interpretation kernel: not installed.)
#pragma once

#include "ContactArrangement.h"
#include "SeriesTree.h"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace geosketch
{
namespace contacts
{
class SeriesLabels
{
public:
  /// No labels (a graph being made).
  SeriesLabels() = default;
  /// One label, 0, with one region of rock `baseRock` (a map that is only
  /// its base rock).
  explicit SeriesLabels(int baseRock);

  bool isUnconformity(int stroke) const { return Unconformities.count(stroke) > 0; }
  /// Marks contact `stroke` an unconformity; whether it was not one yet.
  bool markUnconformity(int stroke) { return Unconformities.insert(stroke).second; }
  void unmarkUnconformity(int stroke) { Unconformities.erase(stroke); }

  /// Labels every map face of the arrangement with its series (faces
  /// connected without crossing an unconformity, or leaving the map, share
  /// a label) and counts the rocks of every label again.
  void relabel(Arrangement& arrangement);
  /// Counts `change` more regions of `rock` in series `label`.
  void countRegion(int rock, int label, int change) { RockSeries[rock][label] += change; }
  /// A rock found in more than one series, if any (only `rock` when >= 0).
  std::optional<int> rockInTwoSeries(int rock) const;

  /// The series tree of the arrangement's faces (built on the first call
  /// after a change, then kept).
  const SeriesTree& tree(const Arrangement& arrangement, const std::vector<std::string>& rockNames) const;
  /// The public id of a label (-1: a series without rocks).
  int publicSeries(const Arrangement& arrangement, const std::vector<std::string>& rockNames, int label) const;
  /// Forgets the tree (the regions or their rocks changed).
  void invalidate() { CacheValid = false; }

private:
  std::set<int> Unconformities; // stroke indices
  int Labels = 0;
  // rock -> (series label -> number of faces)
  std::unordered_map<int, std::map<int, int>> RockSeries;
  mutable bool CacheValid = false;
  mutable SeriesTree Cache;
};
}
}
