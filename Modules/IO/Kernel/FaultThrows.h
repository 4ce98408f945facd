// A fault's throw measured from the horizons on its two walls, where the
// data show it: a fault given by points (GemPy's way) offsets the dense
// horizons picked across it, and its throw, the vertical separation of a
// horizon's two cutoff lines on the fault, often grows with depth (a growth
// fault: Claudius' offsets its top horizon by a few metres and its deepest
// by some 65 m).
//
// Per horizon (the contact observations of one rock): the points within
// `band` of the fault plane and, along the strike, within the stretch where
// the fault's own points are (where the fault is known; the whole trace when
// it has none), both walls fitted at once by least squares with
// z = a + b s + c d + t w (s along the strike, d from the plane, w = 1 on
// the hanging wall): the walls share the horizon's slopes, and the throw is
// the footwall's cutoff (a, at d = 0 and the middle of the stretch) minus
// the hanging wall's (a + t): positive when the hanging wall went down, a
// normal fault. A wall needs `minimumPoints` points spread over a third of
// the stretch. Where the fault is known the band is `stretchShare` of its
// stretch (at least the horizon's point spacing, the square root of its map
// area per point), so that a horizon picked every 30th point is measured
// over the same ground as one picked densely (Claudius' deepest horizon:
// 72, 78, 68 and 97 m with every point, every 4th, 10th and 30th; each wall
// fitted alone over four spacings gave 68, 65, 87 and 188 m); else
// `bandFactor` spacings. A horizon is measured only when the fit's misfit
// (the root mean square of its residual) and the throw's standard error are
// each at most 5% of the model's height: where one set of slopes does not
// fit both walls (GemPy's model 7, folded beside its fault: misfits of 111
// and 165 m in a 1000 m box, errors of 190 and 255 m; Claudius' horizons 6
// to 26 m in 2610 m) or a few picks leave the throw loose, the throw is left
// to the other horizons, or to the drift's inference.
#pragma once

#include "MapDocument.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace geosketch
{
struct HorizonThrow
{
  std::string rock;
  double z = 0.0;        // the hanging wall's cutoff at the middle of the stretch
  double measured = 0.0; // footwall cutoff - hanging-wall cutoff (> 0: normal)
  double band = 0.0;
  double error = 0.0;    // the throw's standard error (the fit's)
  double misfit = 0.0;   // the fit's residual, root mean square
  std::size_t hangingWallPoints = 0, footwallPoints = 0;
};

struct FaultThrowOptions
{
  double stretchShare = 0.5;  // the band, as a share of the fault points' stretch
  double bandFactor = 4.0;    // the band in point spacings, for a fault without points
  std::size_t minimumPoints = 5;
  double maximumError = 0.05;  // the throw's standard error, as a share of the model's height
  double maximumMisfit = 0.05; // the fit's residual (root mean square), as a share of the model's height
};

/// The throws of the fault through `centre` with normal `normal` (either
/// sense: the upward one points into the hanging wall), measured on every
/// horizon of the document's contact observations that has enough points on
/// both walls, by increasing z. `faultPoints` (may be empty) give the stretch
/// along the strike where the fault is known.
std::vector<HorizonThrow> measureFaultThrows(const MapDocument& document, const Point3& centre,
  const Eigen::Vector3d& normal, const std::vector<Point3>& faultPoints, const FaultThrowOptions& options = {});

/// A fault plane's frame: its unit normal turned up (into the hanging
/// wall) and its unit strike, horizontal, (-n_y, n_x, 0). Nothing for a
/// normal that is not finite or a horizontal plane (no walls side by side).
struct FaultFrame
{
  Eigen::Vector3d normal, strike;
};
std::optional<FaultFrame> faultFrame(const Eigen::Vector3d& normal);

/// The stretch [first, second] of `points` along `strike`, from `centre`
/// (points must not be empty).
std::pair<double, double> stretchAlong(const std::vector<Point3>& points, const Point3& centre, const Eigen::Vector3d& strike);

/// A horizon's point spacing: the square root of its map area (the box of
/// its points) per point.
double horizonSpacing(const std::vector<Point3>& points);

/// One horizon's throw across the fault over the stretch [lo, hi] of the
/// strike (coordinates along `strike` from `centre`), from its points within
/// `band` of the plane through `centre` with normal `n` (the upward normal,
/// into the hanging wall): the fit above, or nothing when a wall has too few
/// points or the fit is too loose for a model `height` high.
std::optional<HorizonThrow> measureHorizonThrow(const std::string& rock, const std::vector<Point3>& points,
  const Point3& centre, const Eigen::Vector3d& n, const Eigen::Vector3d& strike, double lo, double hi, double band,
  double height, const FaultThrowOptions& options = {});
}
