// The age order of the rocks inside each series, from the structures
// (../shared/spec/map-sketch.md "What the orientation data mean"):
// younger beds lie in the dip direction; anticline and dome have the oldest
// rocks in the core, syncline and basin the youngest.
#pragma once

#include "ContactGraph.h"
#include "MapDocument.h"

#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
/// One observation: `older` lies stratigraphically below `younger`.
struct AgeConstraint
{
  std::string older;
  std::string younger;
  int series = -1;
  int structure = -1; // index in the document's structures
};

/// Reads the relative ages that each structure implies across the contacts
/// next to it: for a dip-strike, the first rock change along the horizontal
/// ray in the dip direction (younger) and against it (older); for folds, rays
/// perpendicular to the axial trace from samples along it; for domes and
/// basins, rays in 16 directions from the centre. Only conformable contacts
/// inside one series count; rays stop at unconformities and the map edge.
/// Structures outside the map add nothing and are reported in `warnings`,
/// by their `names` when given (one per structure), else as "structure k".
std::vector<AgeConstraint> ageConstraints(const ContactGraph& graph, const std::vector<Structure>& structures,
  std::vector<std::string>* warnings = nullptr, const std::vector<std::string>* names = nullptr);

/// The order of one series.
struct SeriesAgeOrder
{
  bool ordered = false;
  std::vector<std::string> rocks; // oldest first when ordered
  std::string message;            // why it is unordered, or disagreements
  bool contradictory = false;     // the structures contradict each other
};

/// Orders the rocks of a series from the constraints. When the rocks'
/// conformable contacts form a simple sequence (a path A-B-C-...), every
/// constraint votes for one of its two directions and the majority wins.
/// Otherwise the constraints are sorted topologically and the order must be
/// unique. A series of one rock is ordered trivially.
SeriesAgeOrder orderSeries(const std::vector<std::string>& rocks,
  const std::vector<std::pair<std::string, std::string>>& neighbours,
  const std::vector<AgeConstraint>& constraints);
}
