// The colour of a rock: its legend colour ("#rrggbb"), or for a rock
// without one a colour of a fixed qualitative palette (map-sketch.md
// "rocks": Tableau 10), chosen by the rock's position in the model.
#pragma once

#include "MapDocument.h"

#include <array>
#include <optional>
#include <string>

namespace geosketch
{
using Rgb = std::array<double, 3>; // 0..1

/// "#rrggbb" as RGB, or nothing when the text is not such a colour.
std::optional<Rgb> parseHexColor(const std::string& text);

/// The legend colour of `rock`, else palette entry `index` (mod 10).
Rgb rockColor(const MapDocument& document, const std::string& rock, int index);
}
