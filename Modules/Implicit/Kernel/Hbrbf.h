// Hermite-Birkhoff radial basis function interpolation in 3D (the map-sketch
// paper, section 7; Pereira et al. 2011): an implicit function that takes
// given values at some points and given gradients at others.
//
//   f(x) = sum_i a_i phi(x - p_i) - sum_j b_j . grad phi(x - q_j) + c0 + c . x
//
// with the kernel phi(r) = r^3 (conditionally positive definite of order 2,
// hence the linear polynomial). Coordinates are normalised to the unit box
// (centre at the origin, the larger side 1) before solving; values are kept
// and gradients scaled accordingly, so value and gradient constraints hold in
// the caller's units. The symmetric indefinite system is solved by LU with
// partial pivoting (Eigen), with an estimate of its reciprocal condition.
//
// Two kinds of extra unknowns make the same system serve a geologic series:
// - unknown offsets u_k: a value constraint may ask f(p) = value + u_k, so
//   points of one surface share a value that the solve chooses (GemPy's
//   "same potential on one interface"); with unit gradient constraints the
//   distance between surfaces then comes out of the data;
// - drift terms: known functions D_d (given at the value constraints, with
//   zero gradient, such as a fault-block indicator) added with a solved
//   coefficient c_d, f(p) + sum_d c_d D_d(p) = value.
// Both enter as extra columns of the polynomial block, with the matching
// side conditions (sum of the weights on each surface = 0, weights
// orthogonal to each drift), so the system stays symmetric. The returned
// interpolant evaluates the RBF and the polynomial only; offsets and drift
// coefficients are read with unknownValue() and driftCoefficient().
#pragma once

#include "Geometry2.h"
#include "LocalCorrection.h"

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <vector>

namespace geosketch
{
struct ValueConstraint
{
  Point3 position = Point3::Zero();
  double value = 0.0;
  int unknown = -1; // >= 0: f(position) = value + u_unknown
};

struct GradientConstraint
{
  Point3 position = Point3::Zero();
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
};

struct Box3
{
  Point3 min = Point3::Zero();
  Point3 max = Point3::Ones();
};

struct HbrbfOptions
{
  /// Constraints closer than this (a fraction of the box's larger side) to an
  /// earlier one of the same kind (same unknown, same drift values) are merged.
  double mergeDistance = 1e-9;
  /// Number of unknown offsets; every one must be used by a value constraint.
  int unknowns = 0;
  /// Drift functions at the value constraints: drifts[d][i] = D_d(p_i), in
  /// the order of the value constraints given.
  std::vector<std::vector<double>> drifts;
  /// Above this many unknowns (about 4,000: a 128 MB system solved in a few
  /// seconds) the dense solve gives way to greedy centre selection: the
  /// system is solved on a spread subset of the constraints (a quarter of
  /// this many), the ones the solution misses most are added, and so on
  /// until every constraint is met to the tolerances below or the subset
  /// reaches greedyLimit unknowns.
  std::size_t denseLimit = 4000;
  /// The largest subset greedy selection solves (8,000 unknowns: a 512 MB
  /// system, some 20 s): dense data (20,000 points picked from seismic and
  /// their surfaces' orientations) need about that many centres to be met
  /// everywhere. At least denseLimit.
  std::size_t greedyLimit = 8000;
  /// Greedy selection: value residual allowed, as a fraction of the box's
  /// larger side (values in units of length, as a series' field is), and
  /// gradient residual allowed (the gradients being unit normals).
  double greedyTolerance = 1e-5;
  double greedyGradientTolerance = 1e-2;
  /// When greedy selection stops at greedyLimit with points still missed,
  /// a local correction (LocalCorrection.h) through every value constraint
  /// is added, its support wide enough for a point to see about this many
  /// others; 0: none (the misses stay, and are reported). (With 24 the
  /// bumps meeting misses of tens of metres turned the field back on itself
  /// in places: the correction's slope grows as its support narrows.)
  std::size_t correctionNeighbours = 48;
  /// Where the field turns against its orientations: after the solve, the
  /// field's slope along the orientations (their gradients, averaged from
  /// the nearest gradient constraints) is checked on a grid of this many
  /// probes along the box's larger side (fewer along the others); where it
  /// is not positive, that averaged gradient is added as a constraint and
  /// the system solved again: at most monotoneRounds times for a dense
  /// solve, once after greedy selection's last round (each solve there
  /// takes seconds). A check adds at most as many gradients as there are
  /// gradient constraints, and 64 to 256 (a spread subset of the turned
  /// probes, where more turned). 0: no check.
  std::size_t monotoneProbes = 0;
  int monotoneRounds = 3;
};

/// What a solve says about itself.
struct HbrbfReport
{
  std::size_t valueConstraints = 0;    // after merging
  std::size_t gradientConstraints = 0; // after merging
  std::size_t valueCentres = 0;        // used as centres (all of them unless greedy)
  std::size_t gradientCentres = 0;
  bool greedy = false;                 // greedy centre selection was used
  std::size_t merged = 0;              // constraints merged into a near-duplicate
  double maxValueResidual = 0.0;       // |f(p) - v| at every value constraint
  // The local correction, when greedy selection left points missed: the
  // largest miss before it, its support radius (caller's units) and the
  // number of points it passes through (0: no correction).
  double maxValueResidualBeforeCorrection = 0.0;
  double correctionRadius = 0.0;
  std::size_t correctionPoints = 0;
  double maxGradientResidual = 0.0;    // |grad f(q) - g| at every gradient constraint
  double reciprocalCondition = 0.0;    // LU estimate of 1 / cond_1 of the system
  // The monotonicity check: probes where the field turned against its
  // orientations (first solve), gradients added for them, solves added,
  // and the probes still turned after the last solve.
  std::size_t turnedProbes = 0;
  std::size_t monotoneGradients = 0;
  int monotoneSolves = 0;
  std::size_t turnedProbesLeft = 0;
};

class Hbrbf
{
public:
  /// An interpolant that is 0 everywhere.
  Hbrbf() = default;

  /// Solves for the interpolant. Constraints closer than `mergeDistance`
  /// (as a fraction of the box's larger side) to an earlier one of the same
  /// kind are merged into it (values and gradients averaged). Throws
  /// std::invalid_argument without constraints and std::runtime_error when
  /// the system is singular (e.g. all value constraints on one line and no
  /// gradient).
  static Hbrbf solve(const std::vector<ValueConstraint>& values,
    const std::vector<GradientConstraint>& gradients, const Box3& box,
    double mergeDistance = 1e-9, HbrbfReport* report = nullptr);

  /// The same with unknown offsets and drift terms (see above). Throws
  /// std::runtime_error when the extra columns are dependent (an offset no
  /// constraint uses, or offsets that the constant term already gives).
  static Hbrbf solve(const std::vector<ValueConstraint>& values,
    const std::vector<GradientConstraint>& gradients, const Box3& box,
    const HbrbfOptions& options, HbrbfReport* report = nullptr);

  /// The solved offset u_k and drift coefficient c_d.
  double unknownValue(int k) const { return UnknownValues.at(static_cast<std::size_t>(k)); }
  double driftCoefficient(int d) const { return DriftCoefficients.at(static_cast<std::size_t>(d)); }

  double value(const Point3& x) const;
  Eigen::Vector3d gradient(const Point3& x) const;
  /// Value and gradient together (one pass over the centres).
  double valueAndGradient(const Point3& x, Eigen::Vector3d& gradient) const;
  /// The same pass, but its value is value()'s and its gradient
  /// gradient()'s, bit for bit (valueAndGradient sums the value in another
  /// order, so its value may differ from value()'s in the last bits): for a
  /// caller that needs both where it used to ask for each.
  double valueAndGradientMatching(const Point3& x, Eigen::Vector3d& gradient) const;

  /// Values (and gradients, when `gradients` is not null) at points[0..count).
  /// Reentrant: callers may split a range across threads.
  void evaluate(const Point3* points, std::size_t count, double* values,
    Eigen::Vector3d* gradients = nullptr) const;

  std::size_t numberOfCentres() const { return VW.size() + BX.size(); }
  /// Whether a local correction was added (greedy selection on dense data).
  bool corrected() const { return Correction != nullptr; }

private:
  Point3 normalise(const Point3& x) const { return (x - Centre) * InverseScale; }

  Point3 Centre = Point3::Zero();
  double InverseScale = 1.0;
  // In normalised coordinates, as arrays (the evaluation loops vectorise):
  std::vector<double> VX, VY, VZ, VW;         // value centres and weights
  std::vector<double> GX, GY, GZ, BX, BY, BZ; // gradient centres and weights
  double Constant = 0.0;
  Eigen::Vector3d Linear = Eigen::Vector3d::Zero();
  std::vector<double> UnknownValues;
  std::vector<double> DriftCoefficients;
  // In normalised coordinates, values in the caller's units (shared: an
  // interpolant is copied freely).
  std::shared_ptr<const LocalCorrection> Correction;
};
}
