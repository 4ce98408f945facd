// The length of an orientation's gradient, from the thickness of the rocks
// around it.
//
// An orientation gives the beds' normal; the series' field also needs the
// gradient's length there. With unit normals everywhere the field measures
// distance across the beds, and the value difference between two surfaces
// is one number for the whole series: where a rock's thickness varies (a
// horizon picked from seismic rising over a dome while the one above stays
// flat: Claudius' D, 190 to 680 m below C), the field cannot keep unit
// slopes at both surfaces and the one value difference; it flattens within
// the thick parts and, between the data, turns back on itself (basement
// within D). Where the surfaces around an orientation are known as surfaces
// (dense contact points all around it, on both sides of the rocks in
// question), the gradient is instead lengthened by the rock's median
// thickness over its local thickness: the field then counts stratigraphic
// position (its value difference across a rock is the rock's median
// thickness everywhere) and has no reason to flatten.
//
// Per surface of at least `minimumPoints` points: the spacing h is the square
// root of the points' map area per point; the surface's height under a
// position is found from its points within `radiusFactor` h in map
// view, where at least `minimumNeighbours` of them surround the position
// (some in each quadrant around it, spread over an area: the smaller axis of
// their map spread at least a third of the larger; not a contact traced
// along a map, whose points lie along a line): the height there of the
// quadric fitted to them by least squares (their median, with fewer than
// twelve). A rock's local thickness
// under an orientation is the height between its base and top times the
// normal's vertical component (the true thickness of beds of that normal).
// An orientation within a rock takes that rock's ratio; one on a surface
// (within a tenth of the rock's local thickness) the geometric mean of the
// ratios of the rocks above and below (1 for a rock not measured, the
// youngest, the basement). A rock needs `minimumMeasures` local
// thicknesses for a median; lengths are kept within [1/maximumFactor,
// maximumFactor].
#pragma once

#include "Hbrbf.h"

#include <cstddef>
#include <vector>

namespace geosketch
{
struct GradientLengthOptions
{
  std::size_t minimumPoints = 100;
  double radiusFactor = 4.0;
  std::size_t minimumNeighbours = 8;
  std::size_t minimumMeasures = 10;
  double maximumFactor = 4.0;
};

struct GradientLengths
{
  std::vector<double> factor;           // per gradient (1: left as it is)
  std::vector<double> medianThickness;  // per rock (NaN: not measured)
  std::size_t lengthened = 0;           // gradients whose factor is not 1
  double smallest = 1.0, largest = 1.0; // the factors' range
};

/// `points` and `surfaces`: the series' contact points and the age (index)
/// of the surface each lies on (the base of that rock); `rocks`: the number
/// of rocks of the series; `gradients`: its orientations. Plain geometry:
/// the positions as the field sees them (faults restored).
GradientLengths gradientLengths(const std::vector<Point3>& points, const std::vector<int>& surfaces, int rocks,
  const std::vector<GradientConstraint>& gradients, const GradientLengthOptions& options = {});
}
