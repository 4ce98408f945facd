#include "DisplacedSeries.h"

#include "PolylineFilters.h"

#include <algorithm>

namespace geosketch
{
namespace
{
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
}

std::vector<std::vector<int>> displacedSeries(const MapDocument& doc, const MapInterpretation& in,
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
}
