// The `draw` strokes (../shared/spec/section-sketch.md) projected onto the
// block along their view: the block's faces are planes (its top is the
// section's top edge, y = height, extruded), so a ray along the view meets
// the face at the stroke's point. View coordinates: `top` (x, z) onto
// y = height, `front` (x, y) onto z = depth (the face a viewer in front of
// the section sees), `side` (z, y) onto x = width. Each drawing is clipped
// to its face and lifted off it by 1/1000 of the block's diagonal so it is
// never hidden in the face.
#pragma once

#include "LayerCakeModel.h"

#include <array>
#include <vector>

namespace geosketch
{
struct DrawnLine
{
  int stroke = 0;
  std::vector<Point3> points;
  std::array<double, 3> color{ 0, 0, 0 };
  double width = 1.0;
};

/// The drawings' pieces on the block, in stroke order (a stroke that leaves
/// its face gives one line per piece inside it).
std::vector<DrawnLine> projectDrawings(const LayerCakeModel& model);
}
