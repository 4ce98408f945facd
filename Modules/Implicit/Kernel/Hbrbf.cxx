#include "Hbrbf.h"

#include <Eigen/Cholesky>
#include <Eigen/Householder>
#include <Eigen/LU>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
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

/// Solves the symmetric saddle system [[A, P], [P^T, 0]] [w; c] = [b; 0]
/// (A: n x n, P: n x e of full column rank) by the null-space method: with
/// P = QR, w = Q2 y for Q2 the last n - e columns of Q (so P^T w = 0), and
/// Q2^T A Q2 is positive definite because the kernel is conditionally
/// positive definite of order 2 and P holds the linear polynomial. Cholesky
/// of it costs half the flops of an LU of the whole system. When the reduced
/// matrix is not numerically positive definite, LU with partial pivoting of
/// the whole system decides. `rcond` is the reciprocal condition estimate of
/// the matrix factorised.
Eigen::VectorXd solveSaddle(const Eigen::MatrixXd& M, const Eigen::VectorXd& rhs, std::size_t nIn,
  std::size_t eIn, double& rcond)
{
  const Eigen::Index n = static_cast<Eigen::Index>(nIn), e = static_cast<Eigen::Index>(eIn);
  if (n > e)
  {
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(M.block(0, n, n, e));
    const auto Q = qr.householderQ();
    Eigen::MatrixXd B = M.topLeftCorner(n, n);
    B.applyOnTheLeft(Q.adjoint());
    B.applyOnTheRight(Q);
    const Eigen::LLT<Eigen::MatrixXd> llt(B.bottomRightCorner(n - e, n - e));
    if (llt.info() == Eigen::Success)
    {
      Eigen::VectorXd qb = rhs.head(n);
      qb.applyOnTheLeft(Q.adjoint());
      Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
      w.tail(n - e) = llt.solve(qb.tail(n - e));
      w.applyOnTheLeft(Q);
      // R c = Q1^T (b - A w)
      Eigen::VectorXd t = rhs.head(n) - M.topLeftCorner(n, n) * w;
      t.applyOnTheLeft(Q.adjoint());
      Eigen::VectorXd x(n + e);
      x.head(n) = w;
      x.tail(e) = qr.matrixQR().topLeftCorner(e, e).triangularView<Eigen::Upper>().solve(t.head(e));
      rcond = llt.rcond();
      return x;
    }
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
  rcond = lu.rcond();
  return lu.solve(rhs);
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
      // (Unsigned: the products wrap, as a hash may.)
      const auto u = [](long long v) { return static_cast<std::uint64_t>(v); };
      return static_cast<std::size_t>(u(k.x) * 73856093u ^ u(k.y) * 19349663u ^ u(k.z) * 83492791u);
    }
  };
  std::unordered_multimap<Key, std::size_t, Hash> cells;
  auto keyOf = [&](const Point3& p)
  {
    // A cell index kept within 2^60 (a point that far out in cells shares
    // its cell with others there, and the distance decides): converted and
    // stepped to its neighbours without overflow.
    const auto cell = [&](double v)
    {
      constexpr double limit = 1152921504606846976.0; // 2^60
      return static_cast<long long>(std::clamp(std::floor(v / distance), -limit, limit));
    };
    return Key{ cell(p.x()), cell(p.y()), cell(p.z()) };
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

namespace
{
struct MonotoneProbe
{
  Point3 position;          // normalised coordinates
  Eigen::Vector3d gradient; // the orientations' there (normalised units)
};

// A grid of about `perSide` probes along the box's larger side (normalised
// coordinates), each with the orientations' gradient there: the
// inverse-square-distance mean of its eight nearest gradient constraints,
// kept only where they agree (the mean at least half their mean length;
// not at a fold's hinge, where opposite limbs cancel).
std::vector<MonotoneProbe> monotoneProbeGrid(const Point3& lo, const Point3& hi, std::size_t perSide,
  const std::vector<GradientConstraint>& gradients)
{
  const double step = 1.0 / static_cast<double>(perSide);
  int counts[3];
  for (int a = 0; a < 3; ++a)
    counts[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / step - 1e-9)));
  const std::size_t k = std::min<std::size_t>(8, gradients.size());
  std::vector<MonotoneProbe> probes;
  std::vector<std::pair<double, std::size_t>> nearest(gradients.size());
  for (int iz = 0; iz < counts[2]; ++iz)
    for (int iy = 0; iy < counts[1]; ++iy)
      for (int ix = 0; ix < counts[0]; ++ix)
      {
        const Point3 p(lo.x() + (ix + 0.5) * (hi.x() - lo.x()) / counts[0],
          lo.y() + (iy + 0.5) * (hi.y() - lo.y()) / counts[1], lo.z() + (iz + 0.5) * (hi.z() - lo.z()) / counts[2]);
        for (std::size_t j = 0; j < gradients.size(); ++j)
          nearest[j] = { (gradients[j].position - p).squaredNorm(), j };
        std::nth_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(k - 1), nearest.end());
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        double weights = 0.0, length = 0.0;
        for (std::size_t j = 0; j < k; ++j)
        {
          const double w = 1.0 / std::max(nearest[j].first, 1e-24);
          const Eigen::Vector3d& g = gradients[nearest[j].second].gradient;
          mean += w * g, weights += w, length += w * g.norm();
        }
        if (weights > 0 && mean.norm() >= 0.5 * length && length > 0)
          probes.push_back({ p, mean / weights });
      }
  return probes;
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

  // The dense system on a subset of the constraints (all of them when small).
  auto solveSubset = [&](const std::vector<std::size_t>& vi, const std::vector<std::size_t>& gi)
  {
    const std::size_t sn = vi.size(), sm = gi.size();
    const std::size_t size = sn + 3 * sm + extra;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(size, size);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
    const std::size_t poly = sn + 3 * sm;
    for (std::size_t k = 0; k < sn; ++k)
    {
      const Value& vk = values[vi[k]];
      const Point3& p = vk.position;
      for (std::size_t i = 0; i < sn; ++i)
        A(k, i) = phi(p - values[vi[i]].position);
      for (std::size_t j = 0; j < sm; ++j)
        A.block<1, 3>(k, sn + 3 * j) = -gradPhi(p - gradients[gi[j]].position).transpose();
      A(k, poly) = 1.0;
      A.block<1, 3>(k, poly + 1) = p.transpose();
      if (vk.unknown >= 0)
        A(k, poly + 4 + static_cast<std::size_t>(vk.unknown)) = -1.0;
      for (std::size_t d = 0; d < nDrifts; ++d)
        A(k, poly + 4 + nUnknowns + d) = options.drifts[d][vk.origin];
      rhs(k) = vk.value;
    }
    for (std::size_t l = 0; l < sm; ++l)
    {
      const Point3& q = gradients[gi[l]].position;
      const std::size_t row = sn + 3 * l;
      for (std::size_t i = 0; i < sn; ++i)
        A.block<3, 1>(row, i) = gradPhi(q - values[vi[i]].position);
      for (std::size_t j = 0; j < sm; ++j)
        A.block<3, 3>(row, sn + 3 * j) = -hessPhi(q - gradients[gi[j]].position);
      A.block<3, 3>(row, poly + 1) = Eigen::Matrix3d::Identity();
      rhs.segment<3>(row) = gradients[gi[l]].gradient;
    }
    // Side conditions (orthogonality to the polynomial, offsets and drifts): the transpose.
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
    const auto singular = [&](double r)
    {
      std::ostringstream s;
      s << "HBRBF: the interpolation system is singular (reciprocal condition " << r
        << "): the constraints contradict each other or do not determine a function";
      return std::runtime_error(s.str());
    };
    double rcond = 0.0;
    const Eigen::VectorXd x = solveSaddle(A, rhs, poly, extra, rcond);
    // r^3 systems grow ill-conditioned with the number of points (the
    // estimate falls below 1e-13 near 3,000 constraints) and still solve to
    // 1e-10; a singular one (the same point on two surfaces) falls to the
    // rounding level, or its solution does not satisfy the system.
    if (!(rcond > 10 * std::numeric_limits<double>::epsilon()))
      throw singular(rcond);
    if (!x.allFinite() || !((A * x - rhs).norm() <= 1e-8 * std::max(1.0, rhs.norm())))
      throw singular(rcond);

    h.VX.clear(), h.VY.clear(), h.VZ.clear(), h.VW.clear();
    h.GX.clear(), h.GY.clear(), h.GZ.clear(), h.BX.clear(), h.BY.clear(), h.BZ.clear();
    h.UnknownValues.clear();
    h.DriftCoefficients.clear();
    for (std::size_t i = 0; i < sn; ++i)
    {
      const Point3& c = values[vi[i]].position;
      h.VX.push_back(c.x()), h.VY.push_back(c.y()), h.VZ.push_back(c.z());
      h.VW.push_back(x(i));
    }
    for (std::size_t j = 0; j < sm; ++j)
    {
      const Point3& c = gradients[gi[j]].position;
      h.GX.push_back(c.x()), h.GY.push_back(c.y()), h.GZ.push_back(c.z());
      h.BX.push_back(x(sn + 3 * j)), h.BY.push_back(x(sn + 3 * j + 1)), h.BZ.push_back(x(sn + 3 * j + 2));
    }
    h.Constant = x(poly);
    h.Linear = x.segment<3>(poly + 1);
    for (std::size_t k = 0; k < nUnknowns; ++k)
      h.UnknownValues.push_back(x(poly + 4 + k));
    for (std::size_t d = 0; d < nDrifts; ++d)
      h.DriftCoefficients.push_back(x(poly + 4 + nUnknowns + d));
    return rcond;
  };

  // Residuals in the caller's units (gradients per unit length).
  // What the value constraint asks minus what the solution gives.
  auto signedResidual = [&](const Value& v)
  {
    double target = v.value;
    if (v.unknown >= 0)
      target += h.UnknownValues[static_cast<std::size_t>(v.unknown)];
    for (std::size_t d = 0; d < nDrifts; ++d)
      target -= h.DriftCoefficients[d] * options.drifts[d][v.origin];
    return target - h.value(h.Centre + v.position * scale);
  };
  auto valueResidual = [&](const Value& v) { return std::abs(signedResidual(v)); };
  auto gradientResidual = [&](const GradientConstraint& g)
  { return (h.gradient(h.Centre + g.position * scale) - g.gradient / scale).norm(); };

  std::vector<std::size_t> vi, gi;
  double rcond = 0.0;
  bool greedy = false;

  // Where the field turns against its orientations (older rocks above
  // younger between or beyond the data: nothing in the constraints forbids
  // it), the orientations' gradient there becomes a constraint: an active
  // set for the condition that the field's slope along the orientations be
  // positive, checked on a grid of probes, `rounds` times at most. A check
  // adds at most as many gradients as the data gave, and 64 to 256: where
  // more probes turned, a spread subset of them (every k-th in grid order),
  // the others staying probes for the next check. Of the solves, the one
  // that turns at the fewest probes is kept: where the orientations'
  // gradient, carried to a probe, is not the bedding's there (one limb's
  // dips carried across a hinge the contacts show), the added gradients
  // make the field turn more, and the first solve stands. So orientations
  // that contradict the contacts cost at most `rounds` solves, each at
  // most 768 unknowns larger, and never a worse field.
  std::size_t turnedProbes = 0, monotoneGradients = 0, turnedLeft = 0;
  int monotoneSolves = 0;
  std::vector<MonotoneProbe> probes;
  if (options.monotoneProbes > 0 && m > 0 && options.monotoneRounds > 0)
    probes = monotoneProbeGrid(h.normalise(box.min), h.normalise(box.max), options.monotoneProbes, gradients);
  const std::size_t perCheck = std::clamp<std::size_t>(m, 64, 256);
  auto findTurned = [&]()
  {
    std::vector<std::size_t> turned;
    for (std::size_t i = 0; i < probes.size(); ++i)
    {
      const Eigen::Vector3d g = h.gradient(h.Centre + probes[i].position * scale) * scale;
      if (!(g.dot(probes[i].gradient) > 0.0))
        turned.push_back(i);
    }
    return turned;
  };
  auto checkMonotone = [&](int rounds)
  {
    if (probes.empty())
      return;
    struct Kept
    {
      Hbrbf field;
      double rcond;
      std::size_t subsetGradients, gradients, added;
    };
    std::optional<Kept> best;
    std::size_t bestTurned = 0;
    for (int round = 0;; ++round)
    {
      const std::vector<std::size_t> turned = findTurned();
      if (round == 0)
        turnedProbes = turned.size();
      if (!best || turned.size() < bestTurned)
      {
        best = Kept{ h, rcond, gi.size(), gradients.size(), monotoneGradients };
        bestTurned = turned.size();
      }
      if (turned.empty() || round == rounds)
        break;
      const std::size_t take = std::min(turned.size(), perCheck);
      std::vector<char> added(probes.size(), 0);
      for (std::size_t k = 0; k < take; ++k)
        added[turned[k * turned.size() / take]] = 1;
      std::vector<MonotoneProbe> kept;
      kept.reserve(probes.size() - take);
      for (std::size_t i = 0; i < probes.size(); ++i)
        if (added[i])
        {
          gradients.push_back({ probes[i].position, probes[i].gradient });
          gi.push_back(gradients.size() - 1);
        }
        else
          kept.push_back(probes[i]);
      probes.swap(kept);
      monotoneGradients += take;
      ++monotoneSolves;
      try
      {
        rcond = solveSubset(vi, gi);
      }
      catch (const std::runtime_error&)
      {
        break; // a probe's gradient the system cannot take: the best so far stands
      }
    }
    h = std::move(best->field);
    rcond = best->rcond;
    gi.resize(best->subsetGradients);
    gradients.resize(best->gradients);
    monotoneGradients = best->added;
    turnedLeft = bestTurned;
  };
  const std::size_t limit = std::max<std::size_t>(options.denseLimit, 64);
  const std::size_t greedyLimit = std::max(limit, options.greedyLimit);
  if (n + 3 * m + extra <= limit)
  {
    for (std::size_t i = 0; i < n; ++i)
      vi.push_back(i);
    for (std::size_t j = 0; j < m; ++j)
      gi.push_back(j);
    rcond = solveSubset(vi, gi);
    checkMonotone(options.monotoneRounds);
  }
  else
  {
    // Greedy centre selection (Carr et al. 2001): solve on a spread subset,
    // add the constraints the solution misses most, repeat until every
    // constraint is met to the tolerance or the subset reaches greedyLimit.
    greedy = true;
    std::vector<char> chosen(n, 0), chosenG(m, 0);
    auto takeValue = [&](std::size_t i)
    {
      if (!chosen[i])
      {
        chosen[i] = 1;
        vi.push_back(i);
      }
    };
    // Every offset and drift needs its points in the subset.
    for (std::size_t k = 0; k < nUnknowns; ++k)
      for (std::size_t i = 0; i < n; ++i)
        if (values[i].unknown == static_cast<int>(k))
        {
          takeValue(i);
          break;
        }
    for (std::size_t d = 0; d < nDrifts; ++d)
    {
      for (std::size_t i = 0; i < n; ++i)
        if (options.drifts[d][values[i].origin] != 0.0)
        {
          takeValue(i);
          break;
        }
      for (std::size_t i = 0; i < n; ++i)
        if (options.drifts[d][values[i].origin] == 0.0)
        {
          takeValue(i);
          break;
        }
    }
    // A spread start: every k-th constraint of each kind (fixed, so solves repeat).
    const std::size_t start = limit / 4;
    const std::size_t gStart = std::min(m, start / 6);
    for (std::size_t j = 0; j < gStart; ++j)
    {
      const std::size_t g = j * m / gStart;
      chosenG[g] = 1;
      gi.push_back(g);
    }
    const std::size_t vStart = std::min(n, start - 3 * gi.size());
    for (std::size_t i = 0; i < vStart; ++i)
      takeValue(i * n / vStart);
    const double valueTolerance = options.greedyTolerance * scale;
    const double gradientTolerance = options.greedyGradientTolerance;
    while (true)
    {
      rcond = solveSubset(vi, gi);
      // The worst misses, measured against their tolerance.
      std::vector<std::pair<double, std::size_t>> misses; // (residual / tolerance, index; >= n: gradient)
      for (std::size_t i = 0; i < n; ++i)
        if (!chosen[i])
        {
          const double r = valueResidual(values[i]) / valueTolerance;
          if (r > 1.0)
            misses.emplace_back(r, i);
        }
      for (std::size_t j = 0; j < m; ++j)
        if (!chosenG[j])
        {
          const double r = gradientResidual(gradients[j]) / gradientTolerance;
          if (r > 1.0)
            misses.emplace_back(r, n + j);
        }
      const std::size_t size = vi.size() + 3 * gi.size() + extra;
      if (misses.empty() || size >= greedyLimit)
      {
        // The field's shape, once the subset is complete: where it turned
        // against its orientations, solved once more with their gradients.
        checkMonotone(1);
        break;
      }
      const std::size_t room = greedyLimit - size;
      std::size_t add = std::min({ misses.size(), std::max<std::size_t>(64, size / 2), room });
      std::partial_sort(misses.begin(), misses.begin() + static_cast<std::ptrdiff_t>(add), misses.end(),
        [](const auto& a, const auto& b) { return a.first > b.first; });
      std::size_t used = 0;
      for (std::size_t k = 0; k < add && used < room; ++k)
      {
        const std::size_t idx = misses[k].second;
        if (idx < n)
        {
          takeValue(idx);
          used += 1;
        }
        else if (used + 3 <= room)
        {
          chosenG[idx - n] = 1;
          gi.push_back(idx - n);
          used += 3;
        }
      }
      if (used == 0)
        break;
    }
  }

  // Dense data the greedy subset still misses: a local correction through
  // every value constraint (the subset's own, met already, included so
  // that it keeps them), added to the global field.
  double beforeCorrection = 0.0;
  if (greedy && options.correctionNeighbours > 0)
  {
    const double valueTolerance = options.greedyTolerance * scale;
    std::vector<double> residuals(n);
    bool missed = false;
    for (std::size_t i = 0; i < n; ++i)
    {
      residuals[i] = signedResidual(values[i]);
      beforeCorrection = std::max(beforeCorrection, std::abs(residuals[i]));
      missed = missed || std::abs(residuals[i]) > valueTolerance;
    }
    if (missed)
    {
      std::vector<Point3> positions(n);
      for (std::size_t i = 0; i < n; ++i)
        positions[i] = values[i].position;
      const double radius = LocalCorrection::supportRadius(positions, options.correctionNeighbours);
      if (radius > 0)
        try
        {
          h.Correction = std::make_shared<const LocalCorrection>(LocalCorrection::fit(positions, residuals, radius));
        }
        catch (const std::runtime_error&)
        {
          h.Correction.reset(); // (the greedy field, its misses reported)
        }
    }
  }

  if (report)
  {
    report->maxValueResidualBeforeCorrection = beforeCorrection;
    report->correctionRadius = h.Correction ? h.Correction->radius() * scale : 0.0;
    report->correctionPoints = h.Correction ? h.Correction->size() : 0;
    report->valueConstraints = n;
    report->gradientConstraints = m;
    report->valueCentres = vi.size();
    report->gradientCentres = gi.size();
    report->greedy = greedy;
    report->merged = merged;
    report->reciprocalCondition = rcond;
    report->turnedProbes = turnedProbes;
    report->monotoneGradients = monotoneGradients;
    report->monotoneSolves = monotoneSolves;
    report->turnedProbesLeft = turnedLeft;
    report->maxValueResidual = 0.0;
    report->maxGradientResidual = 0.0;
    // Residuals at every (merged) constraint, chosen as a centre or not
    // (the data's: not at the gradients the monotonicity check added).
    for (const auto& v : values)
      report->maxValueResidual = std::max(report->maxValueResidual, valueResidual(v));
    for (std::size_t j = 0; j < m; ++j)
      report->maxGradientResidual = std::max(report->maxGradientResidual, gradientResidual(gradients[j]));
  }
  return h;
}

// The loops below run over plain arrays (structure of arrays) without
// branches, so the compiler vectorises them (with -fno-math-errno for sqrt;
// `omp simd` lets the sums run in one accumulator per lane).
// On x86-64 with GCC each is also compiled for AVX-512 (eight lanes) and for
// AVX2 with FMA (four), and the loader picks the widest the processor has
// (SSE2's two lanes otherwise). The square root is most of the work: on
// these machines (AMD EPYC) the AVX-512 clone evaluates twice as fast as the
// AVX2 one (BenchHbrbf's Evaluate/1000: 7.4 -> 3.4 ms).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define GEOSKETCH_EVALUATION_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define GEOSKETCH_EVALUATION_CLONES
#endif

GEOSKETCH_EVALUATION_CLONES
double Hbrbf::valueAndGradient(const Point3& xIn, Eigen::Vector3d& gradient) const
{
  const Point3 x = normalise(xIn);
  const double px = x.x(), py = x.y(), pz = x.z();
  double f = Constant + Linear.dot(x);
  double gx = Linear.x(), gy = Linear.y(), gz = Linear.z();
  const std::size_t nv = VW.size(), ng = BX.size();
  const double *vx = VX.data(), *vy = VY.data(), *vz = VZ.data(), *vw = VW.data();
#pragma omp simd reduction(+ : f, gx, gy, gz)
  for (std::size_t i = 0; i < nv; ++i)
  {
    const double dx = px - vx[i], dy = py - vy[i], dz = pz - vz[i];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double wr = vw[i] * r;
    f += wr * r * r;
    gx += 3.0 * wr * dx;
    gy += 3.0 * wr * dy;
    gz += 3.0 * wr * dz;
  }
  const double *cx = GX.data(), *cy = GY.data(), *cz = GZ.data();
  const double *bx = BX.data(), *by = BY.data(), *bz = BZ.data();
#pragma omp simd reduction(- : f, gx, gy, gz)
  for (std::size_t j = 0; j < ng; ++j)
  {
    const double dx = px - cx[j], dy = py - cy[j], dz = pz - cz[j];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double r = std::sqrt(r2);
    const double bd = bx[j] * dx + by[j] * dy + bz[j] * dz;
    f -= 3.0 * r * bd;
    // -H(d) b = -3 (r b + d (d.b) / r); 0 at r = 0 (where d.b = 0 too).
    const double q = bd / std::max(r, std::numeric_limits<double>::min());
    gx -= 3.0 * (r * bx[j] + dx * q);
    gy -= 3.0 * (r * by[j] + dy * q);
    gz -= 3.0 * (r * bz[j] + dz * q);
  }
  if (Correction)
  {
    Eigen::Vector3d gc;
    f += Correction->valueAndGradient(x, gc);
    gx += gc.x(), gy += gc.y(), gz += gc.z();
  }
  gradient = Eigen::Vector3d(gx, gy, gz) * InverseScale;
  return f;
}

GEOSKETCH_EVALUATION_CLONES
double Hbrbf::value(const Point3& xIn) const
{
  const Point3 x = normalise(xIn);
  const double px = x.x(), py = x.y(), pz = x.z();
  double f = Constant + Linear.dot(x);
  const std::size_t nv = VW.size(), ng = BX.size();
  const double *vx = VX.data(), *vy = VY.data(), *vz = VZ.data(), *vw = VW.data();
  double fv = 0.0;
#pragma omp simd reduction(+ : fv)
  for (std::size_t i = 0; i < nv; ++i)
  {
    const double dx = px - vx[i], dy = py - vy[i], dz = pz - vz[i];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    fv += vw[i] * r * r * r;
  }
  const double *cx = GX.data(), *cy = GY.data(), *cz = GZ.data();
  const double *bx = BX.data(), *by = BY.data(), *bz = BZ.data();
  double fg = 0.0;
#pragma omp simd reduction(+ : fg)
  for (std::size_t j = 0; j < ng; ++j)
  {
    const double dx = px - cx[j], dy = py - cy[j], dz = pz - cz[j];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    fg += r * (bx[j] * dx + by[j] * dy + bz[j] * dz);
  }
  const double global = f + fv - 3.0 * fg;
  return Correction ? global + Correction->value(x) : global;
}

// The gradient alone: valueAndGradient's loops without the value (the
// gradient's sums are the same, so is the result, bit for bit).
GEOSKETCH_EVALUATION_CLONES
Eigen::Vector3d Hbrbf::gradient(const Point3& xIn) const
{
  const Point3 x = normalise(xIn);
  const double px = x.x(), py = x.y(), pz = x.z();
  double gx = Linear.x(), gy = Linear.y(), gz = Linear.z();
  const std::size_t nv = VW.size(), ng = BX.size();
  const double *vx = VX.data(), *vy = VY.data(), *vz = VZ.data(), *vw = VW.data();
#pragma omp simd reduction(+ : gx, gy, gz)
  for (std::size_t i = 0; i < nv; ++i)
  {
    const double dx = px - vx[i], dy = py - vy[i], dz = pz - vz[i];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double wr = vw[i] * r;
    gx += 3.0 * wr * dx;
    gy += 3.0 * wr * dy;
    gz += 3.0 * wr * dz;
  }
  const double *cx = GX.data(), *cy = GY.data(), *cz = GZ.data();
  const double *bx = BX.data(), *by = BY.data(), *bz = BZ.data();
#pragma omp simd reduction(- : gx, gy, gz)
  for (std::size_t j = 0; j < ng; ++j)
  {
    const double dx = px - cx[j], dy = py - cy[j], dz = pz - cz[j];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double r = std::sqrt(r2);
    const double bd = bx[j] * dx + by[j] * dy + bz[j] * dz;
    const double q = bd / std::max(r, std::numeric_limits<double>::min());
    gx -= 3.0 * (r * bx[j] + dx * q);
    gy -= 3.0 * (r * by[j] + dy * q);
    gz -= 3.0 * (r * bz[j] + dz * q);
  }
  if (Correction)
  {
    Eigen::Vector3d gc;
    Correction->valueAndGradient(x, gc);
    gx += gc.x(), gy += gc.y(), gz += gc.z();
  }
  return Eigen::Vector3d(gx, gy, gz) * InverseScale;
}

// value()'s sums and gradient()'s, side by side in one loop per kind of
// centre (the square root shared).
GEOSKETCH_EVALUATION_CLONES
double Hbrbf::valueAndGradientMatching(const Point3& xIn, Eigen::Vector3d& gradient) const
{
  const Point3 x = normalise(xIn);
  const double px = x.x(), py = x.y(), pz = x.z();
  double f = Constant + Linear.dot(x);
  double gx = Linear.x(), gy = Linear.y(), gz = Linear.z();
  const std::size_t nv = VW.size(), ng = BX.size();
  const double *vx = VX.data(), *vy = VY.data(), *vz = VZ.data(), *vw = VW.data();
  double fv = 0.0;
#pragma omp simd reduction(+ : fv, gx, gy, gz)
  for (std::size_t i = 0; i < nv; ++i)
  {
    const double dx = px - vx[i], dy = py - vy[i], dz = pz - vz[i];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    fv += vw[i] * r * r * r;
    const double wr = vw[i] * r;
    gx += 3.0 * wr * dx;
    gy += 3.0 * wr * dy;
    gz += 3.0 * wr * dz;
  }
  const double *cx = GX.data(), *cy = GY.data(), *cz = GZ.data();
  const double *bx = BX.data(), *by = BY.data(), *bz = BZ.data();
  double fg = 0.0;
#pragma omp simd reduction(+ : fg) reduction(- : gx, gy, gz)
  for (std::size_t j = 0; j < ng; ++j)
  {
    const double dx = px - cx[j], dy = py - cy[j], dz = pz - cz[j];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double bd = bx[j] * dx + by[j] * dy + bz[j] * dz;
    fg += r * (bx[j] * dx + by[j] * dy + bz[j] * dz);
    const double q = bd / std::max(r, std::numeric_limits<double>::min());
    gx -= 3.0 * (r * bx[j] + dx * q);
    gy -= 3.0 * (r * by[j] + dy * q);
    gz -= 3.0 * (r * bz[j] + dz * q);
  }
  const double global = f + fv - 3.0 * fg;
  if (!Correction)
  {
    gradient = Eigen::Vector3d(gx, gy, gz) * InverseScale;
    return global;
  }
  Eigen::Vector3d gc;
  const double fc = Correction->valueAndGradient(x, gc);
  gx += gc.x(), gy += gc.y(), gz += gc.z();
  gradient = Eigen::Vector3d(gx, gy, gz) * InverseScale;
  return global + fc;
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
