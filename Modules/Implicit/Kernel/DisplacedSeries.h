// Which series a fault displaces (GeologicModel.h): the youngest series its
// trace crosses on the map and every older one (every series when the map
// has no contacts).
#pragma once

#include "MapDocument.h"
#include "MapInterpretation.h"

#include <vector>

namespace geosketch
{
/// Per structure (empty for those that are not faults), the series it
/// displaces, as indices into `interpretation.series`; rank[s] is the place
/// of series s in the age order (seriesByAge).
std::vector<std::vector<int>> displacedSeries(const MapDocument& document, const MapInterpretation& interpretation,
  const std::vector<int>& rank);
}
