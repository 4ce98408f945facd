// The legend of a map's model: every rock of the model once, with what
// every picture, file and pipeline stage shows of it, decided here once:
// its colour (the document's legend colour, else entry `index` of the fixed
// palette, index being the rock's place in the model), its pattern, its
// series and its place in the age order of the whole model.
#pragma once

#include "MapModeller.h"
#include "RockColors.h"

#include <string>
#include <vector>

namespace geosketch
{
struct LegendRock
{
  std::string name;
  int series = 0;   // the interpret report's series id
  int age = 0;      // 0 = oldest in its series
  int ageRank = 0;  // place in the age order of the whole model (oldest 0): series by age, oldest rock first
  Rgb color{ { 0.0, 0.0, 0.0 } };
  std::string pattern; // a lithology name, or "" when the legend gives none
};

/// One entry per rock of the model, in the model's rock order
/// (GeologicModel::rockNames()).
std::vector<LegendRock> modelLegend(const MapDocument& document, const MapInterpretation& interpretation,
  const GeologicModel& model);
}
