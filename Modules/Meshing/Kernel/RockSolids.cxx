#include "RockSolids.h"

#include "NarrowBandSampling.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace geosketch
{
double enclosedVolume(const TriangleMesh& m)
{
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.points[static_cast<std::size_t>(t[0])].dot(
           m.points[static_cast<std::size_t>(t[1])].cross(m.points[static_cast<std::size_t>(t[2])])) /
      6.0;
  return v;
}

namespace
{
/// One term of a rock's CSG field: sign * (value - offset), where value is a
/// series function, a fault function or a coordinate.
struct Term
{
  enum Kind
  {
    Series,
    Fault,
    Coordinate
  } kind;
  int index;  // series, fault (into faults()) or axis
  double sign;
  double offset;
};

/// The functions of one block sampled on a sub-grid.
struct BlockSamples
{
  std::uint64_t mask = 0;
  int lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 }; // node range [lo, hi] of the full grid
  std::vector<std::vector<double>> series;        // per series (empty when not built)
  std::vector<std::vector<double>> faults;        // per fault
};

struct FullGrid
{
  Point3 origin;
  Point3 spacing;
  int n[3];
  Point3 node(int i, int j, int k) const
  {
    return origin + Point3(i * spacing.x(), j * spacing.y(), k * spacing.z());
  }
};

Point3 clampToBox(const Point3& p, const Box3& box)
{
  return p.cwiseMax(box.min).cwiseMin(box.max);
}
}

std::vector<RockSolid> rockSolids(const GeologicModel& model, const RockSolidsOptions& options, const ParallelFor& parallel,
  RockSolidsReport* report)
{
  RockSolidsReport evaluated;
  if (options.nx < 2 || options.ny < 2 || options.nz < 2)
    throw std::invalid_argument("rock solids: the resolution needs at least 2 points along each axis");
  if (model.faults().size() > 64)
    throw std::invalid_argument("rock solids: more than 64 faults");
  const Box3& box = model.box();
  FullGrid grid;
  const int res[3] = { options.nx, options.ny, options.nz };
  for (int a = 0; a < 3; ++a)
  {
    grid.spacing(a) = (box.max(a) - box.min(a)) / (res[a] - 1);
    grid.n[a] = res[a] + 2; // one node outside the box on each side
  }
  grid.origin = box.min - grid.spacing;
  const std::size_t nodes = static_cast<std::size_t>(grid.n[0]) * grid.n[1] * grid.n[2];
  auto nodeIndex = [&](int i, int j, int k)
  { return static_cast<std::size_t>(i) + grid.n[0] * (static_cast<std::size_t>(j) + grid.n[1] * static_cast<std::size_t>(k)); };

  // The block of every node (of the nearest point of the box).
  std::vector<std::uint64_t> mask(nodes, 0);
  if (!model.faults().empty())
    parallel(nodes,
      [&](std::size_t b, std::size_t e)
      {
        for (std::size_t p = b; p < e; ++p)
        {
          const int i = static_cast<int>(p % grid.n[0]);
          const int j = static_cast<int>((p / grid.n[0]) % grid.n[1]);
          const int k = static_cast<int>(p / (static_cast<std::size_t>(grid.n[0]) * grid.n[1]));
          mask[p] = model.blockOf(clampToBox(grid.node(i, j, k), box));
        }
      });
  std::map<std::uint64_t, BlockSamples> blocks;
  for (int k = 0; k < grid.n[2]; ++k)
    for (int j = 0; j < grid.n[1]; ++j)
      for (int i = 0; i < grid.n[0]; ++i)
      {
        const std::uint64_t m = mask[nodeIndex(i, j, k)];
        auto [it, fresh] = blocks.try_emplace(m);
        BlockSamples& b = it->second;
        const int c[3] = { i, j, k };
        for (int a = 0; a < 3; ++a)
        {
          b.lo[a] = fresh ? c[a] : std::min(b.lo[a], c[a]);
          b.hi[a] = fresh ? c[a] : std::max(b.hi[a], c[a]);
        }
        b.mask = m;
      }

  // The rocks and their terms (the block's fault sides are added per block).
  const auto& order = model.seriesByAge();
  std::vector<int> rank(model.numberOfSeries(), 0);
  for (std::size_t r = 0; r < order.size(); ++r)
    rank[static_cast<std::size_t>(order[r])] = static_cast<int>(r);
  const int rocks = static_cast<int>(model.rockNames().size());
  std::vector<std::vector<Term>> rockTerms(static_cast<std::size_t>(rocks));
  std::vector<char> rockBuilt(static_cast<std::size_t>(rocks), 0);
  for (int r = 0; r < rocks; ++r)
  {
    const int s = model.seriesOfRock(r), a = model.ageOfRock(r);
    if (!model.seriesBuilt(s))
      continue;
    rockBuilt[static_cast<std::size_t>(r)] = 1;
    auto& terms = rockTerms[static_cast<std::size_t>(r)];
    int count = 0;
    for (int q = 0; q < rocks; ++q)
      count += model.seriesOfRock(q) == s;
    if (a > 0 || !model.seriesIsOldest(s))
      terms.push_back({ Term::Series, s, 1.0, model.surfaceValue(s, a) });
    if (a + 1 < count)
      terms.push_back({ Term::Series, s, -1.0, model.surfaceValue(s, a + 1) });
    for (std::size_t t = 0; t < model.numberOfSeries(); ++t)
      if (rank[t] > rank[static_cast<std::size_t>(s)] && model.seriesBuilt(static_cast<int>(t)) &&
        !model.seriesIsOldest(static_cast<int>(t)))
        terms.push_back({ Term::Series, static_cast<int>(t), -1.0, model.surfaceValue(static_cast<int>(t), 0) });
    for (int axis = 0; axis < 3; ++axis)
    {
      terms.push_back({ Term::Coordinate, axis, 1.0, box.min(axis) });
      terms.push_back({ Term::Coordinate, axis, -1.0, box.max(axis) });
    }
  }

  std::vector<RockSolid> solids(static_cast<std::size_t>(rocks));
  for (int r = 0; r < rocks; ++r)
  {
    solids[static_cast<std::size_t>(r)].rock = r;
    solids[static_cast<std::size_t>(r)].series = model.seriesOfRock(r);
  }
  const double hmin = grid.spacing.minCoeff();
  const std::size_t faultCount = model.faults().size();

  for (auto& entry : blocks)
  {
    // (Named variables, not a structured binding: lambdas below capture them.)
    const std::uint64_t m = entry.first;
    BlockSamples& block = entry.second;
    // The block's sub-grid, two nodes wider than the nodes that lie in it.
    int lo[3], hi[3], dims[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::max(0, block.lo[a] - 2);
      hi[a] = std::min(grid.n[a] - 1, block.hi[a] + 2);
      dims[a] = hi[a] - lo[a] + 1;
    }
    if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
      continue;
    const std::size_t count = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
    auto subPoint = [&](std::size_t p)
    {
      const int i = static_cast<int>(p % dims[0]);
      const int j = static_cast<int>((p / dims[0]) % dims[1]);
      const int k = static_cast<int>(p / (static_cast<std::size_t>(dims[0]) * dims[1]));
      return grid.node(lo[0] + i, lo[1] + j, lo[2] + k);
    };
    GridGeometry sub;
    sub.origin = grid.node(lo[0], lo[1], lo[2]);
    sub.spacing = grid.spacing;
    sub.nx = dims[0], sub.ny = dims[1], sub.nz = dims[2];
    // Exact near the surfaces, interpolated far from them.
    NarrowBandOptions band;
    band.step = options.coarseStep;
    NarrowBandStatistics statistics;
    block.series.assign(model.numberOfSeries(), {});
    for (std::size_t s = 0; s < model.numberOfSeries(); ++s)
    {
      if (!model.seriesBuilt(static_cast<int>(s)))
        continue;
      std::vector<double> isoValues;
      int count = 0;
      for (int q = 0; q < rocks; ++q)
        count += model.seriesOfRock(q) == static_cast<int>(s);
      for (int a = 0; a < count; ++a)
        if (std::isfinite(model.surfaceValue(static_cast<int>(s), a)))
          isoValues.push_back(model.surfaceValue(static_cast<int>(s), a));
      const int series = static_cast<int>(s);
      block.series[s] = sampleNarrowBand(
        [&](const Point3& x, Eigen::Vector3d& g)
        {
          g = model.seriesGradientInBlock(series, x, m);
          return model.seriesValueInBlock(series, x, m);
        },
        sub, isoValues, band, parallel, &statistics);
      evaluated.exact += statistics.evaluations;
      evaluated.interpolated += statistics.interpolated;
    }
    block.faults.assign(faultCount, {});
    for (std::size_t f = 0; f < faultCount; ++f)
    {
      const int fault = static_cast<int>(f);
      block.faults[f] = sampleNarrowBand(
        [&](const Point3& x, Eigen::Vector3d& g)
        {
          g = model.faultGradientInBlock(fault, x, m);
          return model.faultValueInBlock(fault, x, m);
        },
        sub, { 0.0 }, band, parallel, &statistics);
      evaluated.exact += statistics.evaluations;
      evaluated.interpolated += statistics.interpolated;
    }

    // The rock at every node of the block (from the samples, as rockAt
    // decides), and so the range of nodes each rock occupies here.
    std::vector<int> label(count, -1);
    parallel(count,
      [&](std::size_t b, std::size_t e)
      {
        for (std::size_t p = b; p < e; ++p)
        {
          const int i = static_cast<int>(p % dims[0]);
          const int j = static_cast<int>((p / dims[0]) % dims[1]);
          const int k = static_cast<int>(p / (static_cast<std::size_t>(dims[0]) * dims[1]));
          if (mask[nodeIndex(lo[0] + i, lo[1] + j, lo[2] + k)] != m)
            continue;
          for (auto it = order.rbegin(); it != order.rend(); ++it)
          {
            const int s = *it;
            if (!model.seriesBuilt(s))
            {
              if (model.seriesIsOldest(s))
                break;
              continue;
            }
            const double f = block.series[static_cast<std::size_t>(s)][p];
            if (!model.seriesIsOldest(s) && f < model.surfaceValue(s, 0))
              continue;
            // The series' rock whose base is the highest at or below f.
            int chosen = -1;
            for (int q = 0, a = 0; q < rocks; ++q)
              if (model.seriesOfRock(q) == s)
              {
                if (a == 0 || f >= model.surfaceValue(s, a))
                  chosen = q;
                ++a;
              }
            label[p] = chosen;
            break;
          }
        }
      });
    std::vector<std::array<int, 6>> range(static_cast<std::size_t>(rocks), { dims[0], dims[1], dims[2], -1, -1, -1 });
    for (std::size_t p = 0; p < count; ++p)
      if (label[p] >= 0)
      {
        auto& box6 = range[static_cast<std::size_t>(label[p])];
        const int c[3] = { static_cast<int>(p % dims[0]), static_cast<int>((p / dims[0]) % dims[1]),
          static_cast<int>(p / (static_cast<std::size_t>(dims[0]) * dims[1])) };
        for (int a = 0; a < 3; ++a)
        {
          box6[static_cast<std::size_t>(a)] = std::min(box6[static_cast<std::size_t>(a)], c[a]);
          box6[static_cast<std::size_t>(a + 3)] = std::max(box6[static_cast<std::size_t>(a + 3)], c[a]);
        }
      }

    for (int r = 0; r < rocks; ++r)
    {
      if (!rockBuilt[static_cast<std::size_t>(r)] || range[static_cast<std::size_t>(r)][3] < 0)
        continue; // not built, or not in this block
      std::vector<Term> terms = rockTerms[static_cast<std::size_t>(r)];
      for (std::size_t f = 0; f < faultCount; ++f)
        terms.push_back({ Term::Fault, static_cast<int>(f), ((m >> f) & 1) ? 1.0 : -1.0, 0.0 });
      // The CSG field on the nodes around the rock (two more on every side).
      int rlo[3], rdims[3];
      for (int a = 0; a < 3; ++a)
      {
        rlo[a] = std::max(0, range[static_cast<std::size_t>(r)][static_cast<std::size_t>(a)] - 2);
        const int rhi = std::min(dims[a] - 1, range[static_cast<std::size_t>(r)][static_cast<std::size_t>(a + 3)] + 2);
        rdims[a] = rhi - rlo[a] + 1;
      }
      if (rdims[0] < 2 || rdims[1] < 2 || rdims[2] < 2)
        continue;
      GridGeometry near;
      near.origin = sub.point(rlo[0], rlo[1], rlo[2]);
      near.spacing = sub.spacing;
      near.nx = rdims[0], near.ny = rdims[1], near.nz = rdims[2];
      const std::size_t nearCount = near.size();
      std::vector<double> phi(nearCount);
      parallel(nearCount,
        [&](std::size_t b, std::size_t e)
        {
          for (std::size_t q = b; q < e; ++q)
          {
            const int i = rlo[0] + static_cast<int>(q % rdims[0]);
            const int j = rlo[1] + static_cast<int>((q / rdims[0]) % rdims[1]);
            const int k = rlo[2] + static_cast<int>(q / (static_cast<std::size_t>(rdims[0]) * rdims[1]));
            const std::size_t p = static_cast<std::size_t>(i) + dims[0] * (static_cast<std::size_t>(j) + dims[1] * static_cast<std::size_t>(k));
            const Point3 x = subPoint(p);
            double v = std::numeric_limits<double>::infinity();
            for (const Term& t : terms)
            {
              const double value = t.kind == Term::Series ? block.series[static_cast<std::size_t>(t.index)][p]
                : t.kind == Term::Fault                    ? block.faults[static_cast<std::size_t>(t.index)][p]
                                                           : x(t.index);
              v = std::min(v, t.sign * (value - t.offset));
            }
            phi[q] = v;
          }
        });
      const int layers = near.nz - 1;
      std::vector<SlabSurface> slabs(static_cast<std::size_t>(layers));
      parallel(static_cast<std::size_t>(layers),
        [&](std::size_t b, std::size_t e)
        {
          for (std::size_t k = b; k < e; ++k)
            slabs[k] = extractSlab(near, phi.data(), 0.0, static_cast<int>(k), static_cast<int>(k) + 1);
        });
      TriangleMesh piece = mergeSlabs(slabs);
      if (piece.triangles.empty())
        continue;

      if (options.snap)
      {
        // Sharp CSG edges by splitting at creases: every vertex takes the
        // term that is smallest there (the surface it lies on); an edge
        // between vertices on different terms crosses their crease, so it
        // is split at the point where the two terms are equal, projected
        // onto the crease (both zero) with the exact functions; triangles
        // are re-triangulated around their split edges. Split edges are
        // shared by both their triangles, so the surface stays closed.
        auto interpolate = [&](const std::vector<double>& v, const Point3& x)
        {
          int c[3];
          double w[3];
          for (int a = 0; a < 3; ++a)
          {
            const double u = (x(a) - sub.origin(a)) / sub.spacing(a);
            c[a] = std::clamp(static_cast<int>(std::floor(u)), 0, dims[a] - 2);
            w[a] = std::clamp(u - c[a], 0.0, 1.0);
          }
          double out = 0;
          for (int corner = 0; corner < 8; ++corner)
          {
            const int d[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
            const double weight = (d[0] ? w[0] : 1 - w[0]) * (d[1] ? w[1] : 1 - w[1]) * (d[2] ? w[2] : 1 - w[2]);
            out += weight *
              v[static_cast<std::size_t>(c[0] + d[0]) +
                dims[0] * (static_cast<std::size_t>(c[1] + d[1]) + dims[1] * static_cast<std::size_t>(c[2] + d[2]))];
          }
          return out;
        };
        auto sampled = [&](const Term& t, const Point3& x)
        {
          const double value = t.kind == Term::Series ? interpolate(block.series[static_cast<std::size_t>(t.index)], x)
            : t.kind == Term::Fault                    ? interpolate(block.faults[static_cast<std::size_t>(t.index)], x)
                                                       : x(t.index);
          return t.sign * (value - t.offset);
        };
        auto exact = [&](const Term& t, const Point3& x, Eigen::Vector3d& g)
        {
          double value;
          if (t.kind == Term::Series)
          {
            value = model.seriesValueInBlock(t.index, x, m);
            g = model.seriesGradientInBlock(t.index, x, m);
          }
          else if (t.kind == Term::Fault)
          {
            value = model.faultValueInBlock(t.index, x, m);
            g = model.faultGradientInBlock(t.index, x, m);
          }
          else
          {
            value = x(t.index);
            g = Eigen::Vector3d::Unit(t.index);
          }
          g *= t.sign;
          return t.sign * (value - t.offset);
        };
        const std::size_t original = piece.points.size();
        std::vector<int> on(original, 0);
        parallel(original,
          [&](std::size_t b, std::size_t e)
          {
            for (std::size_t v = b; v < e; ++v)
            {
              double best = std::numeric_limits<double>::infinity();
              for (std::size_t q = 0; q < terms.size(); ++q)
              {
                const double d = sampled(terms[q], piece.points[v]);
                if (d < best)
                  best = d, on[v] = static_cast<int>(q);
              }
            }
          });
        std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> split;
        std::vector<Point3> fallback; // each split point on its edge, unprojected
        auto crossingPoint = [&](std::int64_t a, std::int64_t b)
        {
          const Term& A = terms[static_cast<std::size_t>(on[static_cast<std::size_t>(a)])];
          const Term& B = terms[static_cast<std::size_t>(on[static_cast<std::size_t>(b)])];
          const Point3 pa = piece.points[static_cast<std::size_t>(a)], pb = piece.points[static_cast<std::size_t>(b)];
          const double da = sampled(A, pa) - sampled(B, pa), db = sampled(A, pb) - sampled(B, pb);
          double s = da != db ? da / (da - db) : 0.5;
          s = std::clamp(s, 0.05, 0.95);
          const Point3 q = pa + s * (pb - pa);
          fallback.push_back(q);
          // Onto the crease: both terms zero (minimum-norm Gauss-Newton steps).
          Point3 y = q;
          for (int iteration = 0; iteration < 4; ++iteration)
          {
            Eigen::Matrix<double, 2, 3> J;
            Eigen::Vector2d r;
            Eigen::Vector3d g;
            r(0) = exact(A, y, g);
            J.row(0) = g.transpose();
            r(1) = exact(B, y, g);
            J.row(1) = g.transpose();
            const Eigen::Matrix2d JJ = J * J.transpose();
            if (!(std::abs(JJ.determinant()) > 1e-12 * JJ.squaredNorm()))
              return q; // parallel surfaces: no crease to find
            y -= J.transpose() * JJ.inverse() * r;
          }
          return y.allFinite() && (y - q).norm() <= 0.5 * (pb - pa).norm() ? y : q;
        };
        auto splitVertex = [&](std::int64_t a, std::int64_t b) -> std::int64_t
        {
          if (on[static_cast<std::size_t>(a)] == on[static_cast<std::size_t>(b)])
            return -1;
          const auto key = std::make_pair(std::min(a, b), std::max(a, b));
          auto it = split.find(key);
          if (it != split.end())
            return it->second;
          const std::int64_t id = static_cast<std::int64_t>(piece.points.size());
          piece.points.push_back(crossingPoint(key.first, key.second));
          split.emplace(key, id);
          return id;
        };
        std::vector<std::array<std::int64_t, 3>> triangles;
        std::vector<Eigen::Vector3d> parentNormal; // of the triangle each one comes from
        triangles.reserve(piece.triangles.size() * 2);
        for (const auto& t : piece.triangles)
        {
          const Eigen::Vector3d normal = (piece.points[static_cast<std::size_t>(t[1])] - piece.points[static_cast<std::size_t>(t[0])])
                                           .cross(piece.points[static_cast<std::size_t>(t[2])] - piece.points[static_cast<std::size_t>(t[0])]);
          const std::int64_t m01 = splitVertex(t[0], t[1]), m12 = splitVertex(t[1], t[2]), m20 = splitVertex(t[2], t[0]);
          const int splits = (m01 >= 0) + (m12 >= 0) + (m20 >= 0);
          if (splits == 0)
            triangles.push_back(t);
          else if (splits == 3)
          {
            triangles.push_back({ t[0], m01, m20 });
            triangles.push_back({ m01, t[1], m12 });
            triangles.push_back({ m20, m12, t[2] });
            triangles.push_back({ m01, m12, m20 });
          }
          else
          {
          // The polygon with its split points, fanned from the first split point.
          std::vector<std::int64_t> polygon;
          int first = -1;
          const std::int64_t mids[3] = { m01, m12, m20 };
          for (int k = 0; k < 3; ++k)
          {
            polygon.push_back(t[static_cast<std::size_t>(k)]);
            if (mids[k] >= 0)
            {
              if (first < 0)
                first = static_cast<int>(polygon.size());
              polygon.push_back(mids[k]);
            }
          }
          const int n = static_cast<int>(polygon.size());
          for (int k = 1; k + 1 < n; ++k)
            triangles.push_back({ polygon[static_cast<std::size_t>(first)],
              polygon[static_cast<std::size_t>((first + k) % n)], polygon[static_cast<std::size_t>((first + k + 1) % n)] });
          }
          parentNormal.resize(triangles.size(), normal);
        }
        // A projected split point may land on another one or fold a
        // triangle where a crease passes near a vertex: put the split points
        // of such triangles back on their edges (where nothing degenerates).
        for (int pass = 0; pass < 4; ++pass)
        {
          bool changed = false;
          for (std::size_t k = 0; k < triangles.size(); ++k)
          {
            const auto& t = triangles[k];
            const Point3 &a = piece.points[static_cast<std::size_t>(t[0])], &b = piece.points[static_cast<std::size_t>(t[1])],
                         &c = piece.points[static_cast<std::size_t>(t[2])];
            const Eigen::Vector3d n = (b - a).cross(c - a);
            const Eigen::Vector3d reference = parentNormal[k];
            if (0.5 * n.norm() >= 1e-6 * hmin * hmin && n.dot(reference) > 0)
              continue;
            for (auto v : t)
              if (static_cast<std::size_t>(v) >= original)
              {
                const Point3& back = fallback[static_cast<std::size_t>(v) - original];
                if (piece.points[static_cast<std::size_t>(v)] != back)
                {
                  piece.points[static_cast<std::size_t>(v)] = back;
                  changed = true;
                }
              }
          }
          if (!changed)
            break;
        }
        piece.triangles = std::move(triangles);
      }
      // Marching tetrahedra orient toward higher values, into the rock: turn
      // the triangles outward.
      for (auto& t : piece.triangles)
        std::swap(t[1], t[2]);
      TriangleMesh& mesh = solids[static_cast<std::size_t>(r)].mesh;
      const std::int64_t offset = static_cast<std::int64_t>(mesh.points.size());
      mesh.points.insert(mesh.points.end(), piece.points.begin(), piece.points.end());
      for (const auto& t : piece.triangles)
        mesh.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
    }
  }
  if (report)
    *report = evaluated;
  std::vector<RockSolid> out;
  for (auto& s : solids)
    if (!s.mesh.triangles.empty())
    {
      s.volume = enclosedVolume(s.mesh);
      out.push_back(std::move(s));
    }
  return out;
}
}
