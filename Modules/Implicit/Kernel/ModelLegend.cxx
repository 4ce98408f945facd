#include "ModelLegend.h"

namespace geosketch
{
std::vector<LegendRock> modelLegend(const MapDocument& document, const MapInterpretation& interpretation,
  const GeologicModel& model)
{
  const auto& names = model.rockNames();
  std::vector<LegendRock> out(names.size());
  int next = 0;
  std::vector<int> rank(names.size(), 0);
  for (int s : model.seriesByAge())
    for (int r = 0; r < static_cast<int>(names.size()); ++r)
      if (model.seriesOfRock(r) == s)
        rank[static_cast<std::size_t>(r)] = next++;
  for (std::size_t r = 0; r < names.size(); ++r)
  {
    LegendRock& rock = out[r];
    rock.name = names[r];
    const int s = model.seriesOfRock(static_cast<int>(r));
    rock.series = static_cast<std::size_t>(s) < interpretation.series.size() ? interpretation.series[static_cast<std::size_t>(s)].id : s;
    rock.age = model.ageOfRock(static_cast<int>(r));
    rock.ageRank = rank[r];
    rock.color = rockColor(document, rock.name, static_cast<int>(r));
    if (const RockLegend* legend = document.findRock(rock.name))
      rock.pattern = legend->pattern.value_or(std::string());
  }
  return out;
}
}
