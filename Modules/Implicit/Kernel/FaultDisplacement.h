// The displacement field of one fault (map-sketch.md "What the orientation
// data mean"; the map-sketch paper, section 7): the fault's own HBRBF tells
// the side of a point (positive on the hanging wall); the hanging wall moves
// down the dip (normal fault) or up it (reverse fault) by the throw, measured
// vertically. The throw is full along the trace and tapers smoothly to zero
// over the last quarter of the trace toward an end that lies inside the map
// (a fault tip); beyond such an end nothing moves. An end on the map's edge
// does not taper: the fault goes on outside the map.
//
// `restore` undoes the fault: it moves a present-day point of the hanging
// wall back to where it was before the fault moved. A series displaced by
// the fault is interpolated and evaluated in restored coordinates, so its
// surfaces are offset across the fault by exactly the throw.
#pragma once

#include "Hbrbf.h"
#include "MapDocument.h"

namespace geosketch
{
/// Whether a trace's end is a fault tip: inside the map, away from its edge
/// (by a thousandth of its diagonal). The throw tapers toward a tip.
bool isFaultTip(const Point2& end, const Box2& map);

class FaultDisplacement
{
public:
  FaultDisplacement() = default;
  /// `surface` is the fault's HBRBF (solveFaultSurface), `throwValue` >= 0.
  /// With a `profile` ((z, throw) by increasing z, Structure::throwProfile)
  /// the throw at a point is the profile's at its z instead.
  FaultDisplacement(const Structure& fault, const MapFrame& map, Hbrbf surface, double throwValue,
    std::vector<std::array<double, 2>> profile = {});

  /// The fault's function (> 0 on the hanging wall).
  const Hbrbf& surface() const { return Surface; }
  /// The throw (the largest of the profile's, when there is one).
  double throwValue() const { return Throw; }
  /// The throw at depth z (throwValue() without a profile).
  double throwAt(double z) const;
  /// +1 for a normal fault (hanging wall down), -1 for a reverse fault.
  double sense() const { return Sense; }

  /// 1 along the trace, tapering to 0 toward a trace end inside the map.
  double taper(const Point3& x) const;
  /// The vector that carries a hanging-wall point back by one unit of
  /// throw (vertical component +1 for a normal fault), at x; zero on the
  /// footwall.
  Eigen::Vector3d unitRestoration(const Point3& x) const;
  /// The same as if x were on the hanging wall, whichever side it is on
  /// (the hanging wall's motion continued across the fault).
  Eigen::Vector3d hangingWallRestoration(const Point3& x) const;
  /// The pre-fault position of x.
  Point3 restore(const Point3& x) const;
  /// The pre-fault position of x taken as a point of the given side: the
  /// geometry of one fault block continued beyond the fault (for meshing
  /// each block with sharp fault faces).
  Point3 restoreAs(const Point3& x, bool hangingWall) const;
  /// restoreAs(x, true) for a caller that has the fault's gradient at x
  /// already (surface().gradient(x), as it is: the same point, bit for bit).
  Point3 restoreHangingWall(const Point3& x, const Eigen::Vector3d& gradient) const;

private:
  /// The restoration per unit throw at x, for the fault's gradient g there.
  Eigen::Vector3d restorationAlong(const Point3& x, const Eigen::Vector3d& g) const;

  Hbrbf Surface;
  Polyline2 Trace;
  std::vector<double> Arc; // arc length at each trace vertex
  double Length = 0.0;
  std::vector<std::array<double, 2>> Profile;
  bool TaperStart = false, TaperEnd = false;
  double Throw = 0.0;
  double Sense = 1.0;
};
}
