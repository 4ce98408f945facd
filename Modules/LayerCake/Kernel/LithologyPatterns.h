// Generated rock patterns (../shared/spec/lithology.md): tileable images of
// dark line work on the rock's colour, drawn after the FGDC lithology
// patterns (FGDC-STD-013-2006, series 600 and 700) with anti-aliased dots,
// dashes, circles and marks. One tile spans `size` pixels in both directions.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace geosketch
{
struct PatternImage
{
  int size = 0;
  /// RGB, row by row from the bottom row (v = 0) up, as vtkImageData keeps it.
  std::vector<std::uint8_t> rgb;
  std::array<std::uint8_t, 3> at(int x, int y) const
  {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * size + x);
    return { rgb[i], rgb[i + 1], rgb[i + 2] };
  }
};

/// The tile of a pattern on a background colour (0..1 RGB). Throws
/// std::invalid_argument for an unknown name (the message lists the known
/// ones) or a size under 16.
PatternImage lithologyPattern(const std::string& name, const std::array<double, 3>& color, int size = 128);

/// The colour a layer takes when its document gives none: a light tone fitting
/// its pattern (sandstone yellow, shale grey-green, ...), or a palette entry by
/// index when it has no pattern either.
std::array<double, 3> defaultLayerColor(const std::string* pattern, int index);
}
