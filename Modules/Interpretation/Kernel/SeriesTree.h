// The series tree of a map (ContactGraph::series, contacts-graph.md
// "Unconformities and series"), from what the map says of its series: which
// series each one overlies across an unconformity, the smallest stroke of
// the unconformities under it, and its rocks.
//
// - The parent of a series is the deepest of those it overlies (the one
//   with the longest chain of series below it; on a tie the smallest
//   label), so a later unconformity truncating an older one nests.
// - A cycle of "overlies" is a contradiction: reported, and broken where it
//   closes.
// - Series without rocks are left out. Roots are ordered by their first
//   rock, children by their unconformity's stroke, then first rock; ids are
//   given roots first, then breadth-first.
//
// (Internal to the interpretation kernel: not installed.)
#pragma once

#include "ContactGraph.h"

#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace geosketch
{
/// What the map says of its series, labels 0 to size() - 1.
struct SeriesRelations
{
  std::vector<std::set<int>> overlies; // per label, the labels it overlies
  std::vector<int> unconformity;       // per label, the smallest stroke under it (-1: none)
  std::vector<std::set<int>> rocks;    // per label, its rocks (ids into the rock names)
  std::size_t size() const { return overlies.size(); }
};

struct SeriesTree
{
  std::vector<SeriesNode> nodes;        // by id
  std::unordered_map<int, int> publicId; // label -> id (labels without rocks have none)
  std::vector<std::string> errors;
};

/// The tree of the series (rock names by id). Throws std::invalid_argument
/// for relations whose vectors differ in size or name labels or rocks out
/// of range.
SeriesTree buildSeriesTree(const SeriesRelations& relations, const std::vector<std::string>& rockNames);
}
