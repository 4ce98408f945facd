// How far along its strike a fault known by points (GemPy's way) runs. A
// fault's picks often stop short of the model (Claudius' cover its southern
// kilometre of five), and a fault ends somewhere: its throw dies out at a
// tip. Beyond its last point the fault's plane is followed in windows along
// the strike, each as long as the band its throw was measured in (half its
// points' stretch; at least a hundredth of the map along the strike), and
// the horizons it offsets (those its measured throw moves) are fitted there
// as they were at the fault (FaultThrows.h). The
// fault runs on through a window where none of them contradicts it, and
// ends at the first window where one of them is offset the other way (the
// hanging wall higher than the footwall, for a normal fault) by more than
// twice the standard error of that offset: a normal fault does not raise
// its hanging wall. Where the horizons have nothing to say (no window is
// measured: too few picks near the plane), the fault runs on to the map's
// edge, as GemPy takes it.
#pragma once

#include "FaultThrows.h"
#include "MapDocument.h"

#include <Eigen/Core>

#include <set>
#include <string>
#include <vector>

namespace geosketch
{
struct FaultEnd
{
  bool ends = false;     // the fault ends before the map's edge on this side
  double strike = 0.0;   // where: along the strike, from the centre
  double beyond = 0.0;   // how far beyond the fault's last point
  HorizonThrow contradiction; // the horizon that ends it, measured over the window past the end
};

struct FaultExtent
{
  Eigen::Vector3d strike = Eigen::Vector3d::Zero(); // the unit strike the ends are measured along
  FaultEnd before, after; // toward -strike and toward +strike from the fault's points
};

/// The fault's ends along the strike (see above). `normal` is the plane's
/// normal (either sense), `sense` +1 for a normal fault and -1 for a reverse
/// one, `offsetRocks` the horizons whose measured throw the fault takes. A
/// fault without points, or without offset horizons, runs to the edges.
FaultExtent measureFaultExtent(const MapDocument& document, const Point3& centre, const Eigen::Vector3d& normal,
  const std::vector<Point3>& faultPoints, const std::set<std::string>& offsetRocks, double sense,
  const FaultThrowOptions& options = {});
}
