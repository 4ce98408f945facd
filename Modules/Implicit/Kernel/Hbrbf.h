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
#pragma once

#include "Geometry2.h"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace geosketch
{
struct ValueConstraint
{
  Point3 position = Point3::Zero();
  double value = 0.0;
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

/// What a solve says about itself.
struct HbrbfReport
{
  std::size_t valueConstraints = 0;    // after merging
  std::size_t gradientConstraints = 0; // after merging
  std::size_t merged = 0;              // constraints merged into a near-duplicate
  double maxValueResidual = 0.0;       // |f(p) - v| at the value constraints
  double maxGradientResidual = 0.0;    // |grad f(q) - g| at the gradient constraints
  double reciprocalCondition = 0.0;    // LU estimate of 1 / cond_1 of the system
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

  double value(const Point3& x) const;
  Eigen::Vector3d gradient(const Point3& x) const;
  /// Value and gradient together (one pass over the centres).
  double valueAndGradient(const Point3& x, Eigen::Vector3d& gradient) const;

  /// Values (and gradients, when `gradients` is not null) at points[0..count).
  /// Reentrant: callers may split a range across threads.
  void evaluate(const Point3* points, std::size_t count, double* values,
    Eigen::Vector3d* gradients = nullptr) const;

  std::size_t numberOfCentres() const { return ValueCentres.size() + GradientCentres.size(); }

private:
  Point3 normalise(const Point3& x) const { return (x - Centre) * InverseScale; }

  Point3 Centre = Point3::Zero();
  double InverseScale = 1.0;
  // In normalised coordinates:
  std::vector<Point3> ValueCentres;
  std::vector<double> ValueWeights;
  std::vector<Point3> GradientCentres;
  std::vector<Eigen::Vector3d> GradientWeights;
  double Constant = 0.0;
  Eigen::Vector3d Linear = Eigen::Vector3d::Zero();
};
}
