#include "Hbrbf.h"

#include <Eigen/LU>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace geosketch
{
namespace
{
// phi(r) = r^3; grad phi(x) = 3 r x; Hessian = 3 (r I + x x^T / r), 0 at r = 0.
inline double phi(const Eigen::Vector3d& x)
{
  const double r = x.norm();
  return r * r * r;
}

inline Eigen::Vector3d gradPhi(const Eigen::Vector3d& x)
{
  return 3.0 * x.norm() * x;
}

inline Eigen::Matrix3d hessPhi(const Eigen::Vector3d& x)
{
  const double r = x.norm();
  if (r == 0.0)
    return Eigen::Matrix3d::Zero();
  return 3.0 * (r * Eigen::Matrix3d::Identity() + (x * x.transpose()) / r);
}

/// Merges constraints closer than `distance` to an earlier one (cell hashing).
template <typename C, typename Compatible, typename Accumulate>
std::vector<C> mergeNear(const std::vector<C>& input, double distance, std::size_t& merged,
  Compatible&& compatible, Accumulate&& accumulate)
{
  std::vector<C> out;
  std::vector<int> counts;
  if (!(distance > 0))
  {
    out = input;
    return out;
  }
  struct Key
  {
    long long x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct Hash
  {
    std::size_t operator()(const Key& k) const
    {
      return std::hash<long long>()(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
    }
  };
  std::unordered_multimap<Key, std::size_t, Hash> cells;
  auto keyOf = [&](const Point3& p)
  {
    return Key{ static_cast<long long>(std::floor(p.x() / distance)),
      static_cast<long long>(std::floor(p.y() / distance)),
      static_cast<long long>(std::floor(p.z() / distance)) };
  };
  for (const C& c : input)
  {
    const Key k = keyOf(c.position);
    std::size_t found = out.size();
    for (long long dx = -1; dx <= 1 && found == out.size(); ++dx)
      for (long long dy = -1; dy <= 1 && found == out.size(); ++dy)
        for (long long dz = -1; dz <= 1 && found == out.size(); ++dz)
        {
          auto range = cells.equal_range(Key{ k.x + dx, k.y + dy, k.z + dz });
          for (auto it = range.first; it != range.second; ++it)
            if ((out[it->second].position - c.position).norm() < distance &&
              compatible(out[it->second], c))
            {
              found = it->second;
              break;
            }
        }
    if (found < out.size())
    {
      accumulate(out[found], c, counts[found]);
      ++counts[found];
      ++merged;
    }
    else
    {
      cells.emplace(k, out.size());
      out.push_back(c);
      counts.push_back(1);
    }
  }
  return out;
}
}

Hbrbf Hbrbf::solve(const std::vector<ValueConstraint>& values,
  const std::vector<GradientConstraint>& gradients, const Box3& box, double mergeDistance,
  HbrbfReport* report)
{
  HbrbfOptions options;
  options.mergeDistance = mergeDistance;
  return solve(values, gradients, box, options, report);
}

Hbrbf Hbrbf::solve(const std::vector<ValueConstraint>& valuesIn,
  const std::vector<GradientConstraint>& gradientsIn, const Box3& box,
  const HbrbfOptions& options, HbrbfReport* report)
{
  const double mergeDistance = options.mergeDistance;
  const std::size_t nUnknowns = static_cast<std::size_t>(std::max(options.unknowns, 0));
  const std::size_t nDrifts = options.drifts.size();
  for (const auto& d : options.drifts)
    if (d.size() != valuesIn.size())
      throw std::invalid_argument("HBRBF: a drift needs one value per value constraint");
  for (const auto& v : valuesIn)
    if (v.unknown >= static_cast<int>(nUnknowns))
      throw std::invalid_argument("HBRBF: a value constraint names an unknown offset out of range");
  if (valuesIn.empty() && gradientsIn.empty())
    throw std::invalid_argument("HBRBF: no constraints");
  Hbrbf h;
  h.Centre = 0.5 * (box.min + box.max);
  const double scale = (box.max - box.min).maxCoeff();
  if (!(scale > 0) || !std::isfinite(scale))
    throw std::invalid_argument("HBRBF: the normalisation box is empty");
  h.InverseScale = 1.0 / scale;

  // Normalise: positions to the unit box; gradients scale with the length unit.
  struct Value
  {
    Point3 position;
    double value;
    int unknown;
    std::size_t origin; // index in valuesIn (for the drift values)
  };
  std::vector<Value> values;
  for (std::size_t i = 0; i < valuesIn.size(); ++i)
    values.push_back({ h.normalise(valuesIn[i].position), valuesIn[i].value, valuesIn[i].unknown, i });
  std::vector<GradientConstraint> gradients;
  for (const auto& g : gradientsIn)
    gradients.push_back({ h.normalise(g.position), g.gradient * scale });
  std::size_t merged = 0;
  values = mergeNear(values, mergeDistance, merged,
    [&](const Value& a, const Value& b)
    {
      if (a.unknown != b.unknown)
        return false;
      for (const auto& d : options.drifts)
        if (d[a.origin] != d[b.origin])
          return false;
      return true;
    },
    [](Value& into, const Value& c, int n) { into.value = (into.value * n + c.value) / (n + 1); });
  gradients = mergeNear(gradients, mergeDistance, merged,
    [](const GradientConstraint&, const GradientConstraint&) { return true; },
    [](GradientConstraint& into, const GradientConstraint& c, int n)
    { into.gradient = (into.gradient * n + c.gradient) / (n + 1); });

  const std::size_t n = values.size(), m = gradients.size();
  const std::size_t extra = 4 + nUnknowns + nDrifts; // polynomial, offsets, drifts
  const std::size_t size = n + 3 * m + extra;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(size, size);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
  const std::size_t poly = n + 3 * m;
  for (std::size_t k = 0; k < n; ++k)
  {
    const Point3& p = values[k].position;
    for (std::size_t i = 0; i < n; ++i)
      A(k, i) = phi(p - values[i].position);
    for (std::size_t j = 0; j < m; ++j)
      A.block<1, 3>(k, n + 3 * j) = -gradPhi(p - gradients[j].position).transpose();
    A(k, poly) = 1.0;
    A.block<1, 3>(k, poly + 1) = p.transpose();
    if (values[k].unknown >= 0)
      A(k, poly + 4 + static_cast<std::size_t>(values[k].unknown)) = -1.0;
    for (std::size_t d = 0; d < nDrifts; ++d)
      A(k, poly + 4 + nUnknowns + d) = options.drifts[d][values[k].origin];
    rhs(k) = values[k].value;
  }
  for (std::size_t l = 0; l < m; ++l)
  {
    const Point3& q = gradients[l].position;
    const std::size_t row = n + 3 * l;
    for (std::size_t i = 0; i < n; ++i)
      A.block<3, 1>(row, i) = gradPhi(q - values[i].position);
    for (std::size_t j = 0; j < m; ++j)
      A.block<3, 3>(row, n + 3 * j) = -hessPhi(q - gradients[j].position);
    A.block<3, 3>(row, poly + 1) = Eigen::Matrix3d::Identity();
    rhs.segment<3>(row) = gradients[l].gradient;
  }
  // Side conditions (orthogonality to the linear polynomials): the transpose.
  A.block(poly, 0, extra, poly) = A.block(0, poly, poly, extra).transpose();

  // The kernel is conditionally positive definite: the system is regular
  // exactly when the polynomial block has full rank (the linear trend is
  // determined), e.g. not when all value points lie in one plane and no
  // gradient is given.
  {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr4(A.block(0, poly, poly, 4));
    qr4.setThreshold(1e-10);
    if (qr4.rank() < 4)
      throw std::runtime_error("HBRBF: the constraints do not determine a linear trend (the value "
                               "points are collinear or coplanar and no gradient is given)");
    if (extra > 4)
    {
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A.block(0, poly, poly, extra));
      qr.setThreshold(1e-10);
      if (qr.rank() < static_cast<Eigen::Index>(extra))
        throw std::runtime_error("HBRBF: the unknown surface values or drift terms are not "
                                 "determined by the constraints (a surface without points, or "
                                 "no surface with a known value)");
    }
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  const double rcond = lu.rcond();
  if (!(rcond > 1e3 * std::numeric_limits<double>::epsilon()))
    throw std::runtime_error("HBRBF: the interpolation system is singular (reciprocal condition " +
      std::to_string(rcond) + "); the constraints do not determine a function");
  const Eigen::VectorXd x = lu.solve(rhs);

  for (const auto& v : values)
    h.ValueCentres.push_back(v.position);
  for (std::size_t i = 0; i < n; ++i)
    h.ValueWeights.push_back(x(i));
  for (std::size_t j = 0; j < m; ++j)
  {
    h.GradientCentres.push_back(gradients[j].position);
    h.GradientWeights.push_back(x.segment<3>(n + 3 * j));
  }
  h.Constant = x(poly);
  h.Linear = x.segment<3>(poly + 1);
  for (std::size_t k = 0; k < nUnknowns; ++k)
    h.UnknownValues.push_back(x(poly + 4 + k));
  for (std::size_t d = 0; d < nDrifts; ++d)
    h.DriftCoefficients.push_back(x(poly + 4 + nUnknowns + d));

  if (report)
  {
    report->valueConstraints = n;
    report->gradientConstraints = m;
    report->merged = merged;
    report->reciprocalCondition = rcond;
    report->maxValueResidual = 0.0;
    report->maxGradientResidual = 0.0;
    // Residuals in the caller's units, at the merged constraints.
    for (const auto& v : values)
    {
      const Point3 p = h.Centre + v.position * scale;
      double target = v.value;
      if (v.unknown >= 0)
        target += h.UnknownValues[static_cast<std::size_t>(v.unknown)];
      for (std::size_t d = 0; d < nDrifts; ++d)
        target -= h.DriftCoefficients[d] * options.drifts[d][v.origin];
      report->maxValueResidual = std::max(report->maxValueResidual, std::abs(h.value(p) - target));
    }
    for (const auto& g : gradients)
    {
      const Point3 q = h.Centre + g.position * scale;
      report->maxGradientResidual =
        std::max(report->maxGradientResidual, (h.gradient(q) - g.gradient / scale).norm());
    }
  }
  return h;
}

double Hbrbf::valueAndGradient(const Point3& xIn, Eigen::Vector3d& gradient) const
{
  const Point3 x = normalise(xIn);
  double f = Constant + Linear.dot(x);
  Eigen::Vector3d g = Linear;
  for (std::size_t i = 0; i < ValueCentres.size(); ++i)
  {
    const Eigen::Vector3d d = x - ValueCentres[i];
    const double r = d.norm();
    f += ValueWeights[i] * r * r * r;
    g += ValueWeights[i] * 3.0 * r * d;
  }
  for (std::size_t j = 0; j < GradientCentres.size(); ++j)
  {
    const Eigen::Vector3d d = x - GradientCentres[j];
    const double r = d.norm();
    const Eigen::Vector3d& b = GradientWeights[j];
    const double bd = b.dot(d);
    f -= 3.0 * r * bd;
    // -H(d) b = -3 (r b + d (d.b) / r)
    if (r > 0)
      g -= 3.0 * (r * b + d * (bd / r));
  }
  gradient = g * InverseScale;
  return f;
}

double Hbrbf::value(const Point3& xIn) const
{
  const Point3 x = normalise(xIn);
  double f = Constant + Linear.dot(x);
  for (std::size_t i = 0; i < ValueCentres.size(); ++i)
  {
    const double r = (x - ValueCentres[i]).norm();
    f += ValueWeights[i] * r * r * r;
  }
  for (std::size_t j = 0; j < GradientCentres.size(); ++j)
  {
    const Eigen::Vector3d d = x - GradientCentres[j];
    f -= 3.0 * d.norm() * GradientWeights[j].dot(d);
  }
  return f;
}

Eigen::Vector3d Hbrbf::gradient(const Point3& x) const
{
  Eigen::Vector3d g;
  valueAndGradient(x, g);
  return g;
}

void Hbrbf::evaluate(
  const Point3* points, std::size_t count, double* values, Eigen::Vector3d* gradients) const
{
  for (std::size_t k = 0; k < count; ++k)
  {
    if (gradients)
      values[k] = valueAndGradient(points[k], gradients[k]);
    else
      values[k] = value(points[k]);
  }
}
}
