// Grouping of symbol strokes (map-sketch.md "Symbol strokes"): consecutive
// `symbol` and `base` strokes form one symbol; a group ends at a stroke of
// another pen, after a pause of more than 1.0 s following a `symbol` stroke,
// or where an explicit integer `group` changes. `angle` strokes right after a
// group are its handwritten dip.
#pragma once

#include "MapDocument.h"

#include <vector>

namespace geosketch
{
struct SymbolGroup
{
  std::vector<int> strokes;      // symbol and base strokes, drawing order
  std::vector<int> angleStrokes; // the angle strokes that follow
};

std::vector<SymbolGroup> groupSymbolStrokes(const std::vector<Stroke>& strokes);
}
