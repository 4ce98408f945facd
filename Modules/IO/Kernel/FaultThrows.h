// A fault's throw measured from the horizons on its two walls, where the
// data show it: a fault given by points (GemPy's way) offsets the dense
// horizons picked across it, and its throw, the vertical separation of a
// horizon's two cutoff lines on the fault, often grows with depth (a growth
// fault: Claudius' offsets its top horizon by a few metres and its deepest
// by some 65 m).
//
// Per horizon (the contact observations of one rock) and per wall: the
// points within `band` of the fault plane on that wall and, along the
// strike, within the stretch where the fault's own points are (where the
// fault is known; the whole trace when it has none), fitted by least squares
// with z = a + b s + c d (s along the strike, d from the plane): the cutoff
// line is that fit at d = 0, and the throw the footwall's cutoff minus the
// hanging wall's at the middle of the stretch (positive: the hanging wall
// down, a normal fault). A wall needs `minimumPoints` points spread over a
// third of the stretch. The band is `bandFactor` times the horizon's point
// spacing (the square root of its map area per point), so that a horizon
// is measured as close to the fault as its picks allow.
#pragma once

#include "MapDocument.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace geosketch
{
struct HorizonThrow
{
  std::string rock;
  double z = 0.0;        // the hanging wall's cutoff at the middle of the stretch
  double measured = 0.0; // footwall cutoff - hanging-wall cutoff (> 0: normal)
  double band = 0.0;
  std::size_t hangingWallPoints = 0, footwallPoints = 0;
};

struct FaultThrowOptions
{
  double bandFactor = 4.0;
  std::size_t minimumPoints = 8;
};

/// The throws of the fault through `centre` with normal `normal` (either
/// sense: the upward one points into the hanging wall), measured on every
/// horizon of the document's contact observations that has enough points on
/// both walls, by increasing z. `faultPoints` (may be empty) give the stretch
/// along the strike where the fault is known.
std::vector<HorizonThrow> measureFaultThrows(const MapDocument& document, const Point3& centre,
  const Eigen::Vector3d& normal, const std::vector<Point3>& faultPoints, const FaultThrowOptions& options = {});
}
