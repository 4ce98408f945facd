#include "CreaseSplitting.h"

#include "SurfaceCrossings.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace geosketch
{
void splitAtCreases(TriangleMesh& piece, std::size_t termCount, const std::vector<int>& group,
  const std::vector<int>& known, const std::function<double(std::size_t, const Point3&, Eigen::Vector3d*)>& sampled,
  const std::function<double(std::size_t, const Point3&, Eigen::Vector3d&)>& exact, double hmin, const Box3& box,
  const ParallelFor& parallel, CreaseStatistics* statistics)
{
  const double slack = 1e-9 * hmin;
  auto inBox = [&](const Point3& y)
  { return (y.array() >= box.min.array() - slack).all() && (y.array() <= box.max.array() + slack).all(); };
  // Every vertex takes the term that is smallest there (the surface it lies on).
  // (One whose smallest term is farther than a tenth of the spacing from 0
  // lies on no surface: marching tetrahedra interpolated the minimum of two
  // blocks' fields across a fault there. Its edges are not split: no crease
  // of two of its surfaces passes.)
  const std::size_t original = piece.points.size();
  std::vector<int> on(original, 0);
  std::vector<char> onASurface(original, 1);
  parallel(original,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t v = b; v < e; ++v)
      {
        if (known[v] >= 0)
        {
          on[v] = known[v];
          continue;
        }
        double best = std::numeric_limits<double>::infinity();
        const std::size_t first = static_cast<std::size_t>(group[v]) * termCount;
        on[v] = static_cast<int>(first);
        for (std::size_t q = first; q < first + termCount; ++q)
        {
          const double d = sampled(q, piece.points[v], nullptr);
          if (d < best)
            best = d, on[v] = static_cast<int>(q);
        }
        Eigen::Vector3d g;
        sampled(static_cast<std::size_t>(on[v]), piece.points[v], &g);
        onASurface[v] = std::abs(best) <= 0.1 * hmin * g.norm();
      }
    });
  // The edges between vertices on different terms, once each.
  // (With the third vertices of its two triangles.)
  using Edge = std::pair<std::int64_t, std::int64_t>;
  std::vector<Edge> edges;
  std::vector<std::array<std::int64_t, 2>> opposite;
  {
    std::vector<std::array<std::int64_t, 3>> sides; // edge, third vertex
    for (const auto& t : piece.triangles)
      for (int k = 0; k < 3; ++k)
      {
        const std::int64_t a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
        if (on[static_cast<std::size_t>(a)] != on[static_cast<std::size_t>(b)] && onASurface[static_cast<std::size_t>(a)] &&
          onASurface[static_cast<std::size_t>(b)])
          sides.push_back({ std::min(a, b), std::max(a, b), t[static_cast<std::size_t>((k + 2) % 3)] });
      }
    // (Sorted: bucketed by the lower end, a counting sort, then each bucket
    // of a few sorted in place.)
    {
      std::vector<std::uint32_t> start(original + 1, 0);
      for (const auto& side : sides)
        ++start[static_cast<std::size_t>(side[0]) + 1];
      for (std::size_t v = 0; v < original; ++v)
        start[v + 1] += start[v];
      std::vector<std::array<std::int64_t, 3>> sorted(sides.size());
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (const auto& side : sides)
        sorted[fill[static_cast<std::size_t>(side[0])]++] = side;
      for (std::size_t v = 0; v < original; ++v)
        if (start[v + 1] - start[v] > 1)
          std::sort(sorted.begin() + start[v], sorted.begin() + start[v + 1]);
      sides.swap(sorted);
    }
    for (std::size_t k = 0; k < sides.size();)
    {
      edges.emplace_back(sides[k][0], sides[k][1]);
      opposite.push_back({ sides[k][2], sides[k][2] });
      if (k + 1 < sides.size() && sides[k + 1][0] == sides[k][0] && sides[k + 1][1] == sides[k][1])
        opposite.back()[1] = sides[++k][2];
      ++k;
    }
  }
  // An edge with an end already on the other end's surface too (within 2%
  // of the spacing, from the samples: a contact's point on a face of the
  // box, where the contact meets the face) has its crease point there: it
  // is not split.
  {
    auto onSurface = [&](std::size_t term, const Point3& x)
    {
      Eigen::Vector3d g;
      const double v = sampled(term, x, &g);
      return std::abs(v) <= 0.02 * hmin * g.norm();
    };
    std::vector<char> keep(edges.size());
    parallel(edges.size(),
      [&](std::size_t b, std::size_t e)
      {
        for (std::size_t k = b; k < e; ++k)
        {
          const auto a = static_cast<std::size_t>(edges[k].first), c = static_cast<std::size_t>(edges[k].second);
          keep[k] = !onSurface(static_cast<std::size_t>(on[c]), piece.points[a]) &&
            !onSurface(static_cast<std::size_t>(on[a]), piece.points[c]);
        }
      });
    std::size_t kept = 0;
    for (std::size_t k = 0; k < edges.size(); ++k)
      if (keep[k])
      {
        opposite[kept] = opposite[k];
        edges[kept++] = edges[k];
      }
    edges.resize(kept);
    opposite.resize(kept);
  }
  // One minimum-norm Gauss-Newton step of y toward the crease of terms A
  // and B (from the samples or exactly): false where the two surfaces are
  // parallel (no crease to find).
  // `fixed` flags the axes along which y stays (an edge on a face of the
  // box keeps its split point on that face: where the crease of A and B
  // meets the face).
  // (`inward` is set to the mean of the two surfaces' unit normals into the
  // rock, the terms' gradients.)
  auto step = [&](std::size_t A, std::size_t B, Point3& y, bool exactly, const bool fixed[3], double* moved,
                Eigen::Vector3d* inward)
  {
    Eigen::Matrix<double, 2, 3> J;
    Eigen::Vector2d r;
    Eigen::Vector3d g;
    r(0) = exactly ? exact(A, y, g) : sampled(A, y, &g);
    J.row(0) = g.transpose();
    r(1) = exactly ? exact(B, y, g) : sampled(B, y, &g);
    J.row(1) = g.transpose();
    if (inward)
      *inward = (J.row(0).transpose().normalized() + J.row(1).transpose().normalized()).normalized();
    for (int a = 0; a < 3; ++a)
      if (fixed[a])
        J.col(a).setZero();
    const Eigen::Matrix2d JJ = J * J.transpose();
    if (!(std::abs(JJ.determinant()) > 1e-12 * JJ.squaredNorm()) || !r.allFinite())
      return false;
    const Eigen::Vector3d d = J.transpose() * JJ.inverse() * r;
    y -= d;
    *moved = d.norm();
    return true;
  };
  // Each split point: where the two terms are equal along the edge (from
  // the samples), then onto the crease (both zero): on the samples' crease,
  // then exactly.
  std::vector<Point3> fallback(edges.size()), projected(edges.size());
  std::vector<Eigen::Vector3d> inward(edges.size(), Eigen::Vector3d::Zero()); // at the crease point
  std::vector<char> isCrease(edges.size(), 1);
  parallel(edges.size(),
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t k = b; k < e; ++k)
      {
        const std::size_t A = static_cast<std::size_t>(on[static_cast<std::size_t>(edges[k].first)]);
        const std::size_t B = static_cast<std::size_t>(on[static_cast<std::size_t>(edges[k].second)]);
        const Point3 pa = piece.points[static_cast<std::size_t>(edges[k].first)];
        const Point3 pb = piece.points[static_cast<std::size_t>(edges[k].second)];
        const double da = sampled(A, pa, nullptr) - sampled(B, pa, nullptr), db = sampled(A, pb, nullptr) - sampled(B, pb, nullptr);
        // (Samples of a block's terms may be missing far from the block:
        // then the middle of the edge.)
        const double ratio = da / (da - db);
        const double s = std::clamp(std::isfinite(ratio) ? ratio : 0.5, 0.05, 0.95);
        const Point3 q = pa + s * (pb - pa);
        fallback[k] = q;
        projected[k] = q;
        // Surfaces parallel there (a rock's base and top across a bed
        // thinner than the grid) have no crease: no split.
        {
          Eigen::Vector3d ga, gb;
          sampled(A, q, &ga);
          sampled(B, q, &gb);
          if (std::abs(ga.dot(gb)) >= 0.999 * ga.norm() * gb.norm())
          {
            isCrease[k] = 0;
            continue;
          }
        }
        // On the samples' crease (a few steps: the interpolants are smooth
        // within a voxel, and the start is within an edge of the crease).
        Point3 y = q;
        double moved = 0;
        bool fixed[3];
        for (int a = 0; a < 3; ++a)
          fixed[a] = pa(a) == pb(a) && (pa(a) == box.min(a) || pa(a) == box.max(a));
        for (int iteration = 0; iteration < 3; ++iteration)
        {
          Point3 next = y;
          if (!step(A, B, next, false, fixed, &moved, nullptr) || !next.allFinite() || (next - q).norm() > hmin)
            break;
          y = next;
          if (moved < 1e-3 * hmin)
            break;
        }
        // Then exactly, until a step moves less than 0.2% of the spacing
        // (one or two steps from a good start; the error left is then of the
        // order of that step squared times the curvature).
        bool converged = false;
        for (int iteration = 0; iteration < 3 && !converged; ++iteration)
        {
          if (!step(A, B, y, true, fixed, &moved, &inward[k]) || !y.allFinite())
            break;
          converged = moved < 2e-3 * hmin;
        }
        // A crease outside the box is that of two surfaces meeting beyond
        // the solid, one more than a voxel away is not this edge's: the
        // point stays on its edge.
        // Nor is a crease point where another term of the rock is negative
        // (beyond a third surface: a crease of the surfaces continued
        // outside the rock, such as past a cut).
        if (!converged || !((y - q).norm() <= std::max((pb - pa).norm(), hmin)) || !inBox(y))
          continue;
        y = y.cwiseMax(box.min).cwiseMin(box.max); // (rounding off a face)
        // The crease passes through a third vertex of the edge's triangles
        // (one on both surfaces already, such as where a contact meets an
        // edge of the box): that vertex is its point, the edge is not split.
        if ((y - piece.points[static_cast<std::size_t>(opposite[k][0])]).norm() < 1e-2 * hmin ||
          (y - piece.points[static_cast<std::size_t>(opposite[k][1])]).norm() < 1e-2 * hmin)
        {
          isCrease[k] = 0;
          continue;
        }
        const std::size_t first = A / termCount * termCount;
        bool within = true;
        for (std::size_t t = first; t < first + termCount && within; ++t)
          if (t != A && t != B && !(sampled(t, y, nullptr) >= 0)) // (the gradient only where it is needed)
          {
            Eigen::Vector3d g;
            within = sampled(t, y, &g) >= -1e-2 * hmin * g.norm();
          }
        if (within)
          projected[k] = y;
      }
    });
  // Only the creases are split.
  {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < edges.size(); ++k)
      if (isCrease[k])
      {
        edges[kept] = edges[k];
        fallback[kept] = fallback[k];
        projected[kept] = projected[k];
        inward[kept] = inward[k];
        ++kept;
      }
    edges.resize(kept);
    fallback.resize(kept);
    projected.resize(kept);
    inward.resize(kept);
  }
  piece.points.insert(piece.points.end(), projected.begin(), projected.end());
  auto splitVertex = [&](std::int64_t a, std::int64_t b) -> std::int64_t
  {
    if (on[static_cast<std::size_t>(a)] == on[static_cast<std::size_t>(b)])
      return -1;
    const Edge key(std::min(a, b), std::max(a, b));
    const auto it = std::lower_bound(edges.begin(), edges.end(), key);
    if (it == edges.end() || *it != key)
      return -1;
    return static_cast<std::int64_t>(original + static_cast<std::size_t>(it - edges.begin()));
  };
  // Triangles re-triangulated around their split edges, in parallel: the
  // number of pieces of each, their places (prefix sums), then the pieces.
  // Split edges are shared by both their triangles, so the surface stays
  // closed.
  const std::size_t count = piece.triangles.size();
  std::vector<std::size_t> place(count + 1, 0);
  parallel(count,
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t k = from; k < to; ++k)
      {
        const auto& t = piece.triangles[k];
        place[k + 1] = 1 + (splitVertex(t[0], t[1]) >= 0) + (splitVertex(t[1], t[2]) >= 0) + (splitVertex(t[2], t[0]) >= 0);
      }
    });
  for (std::size_t k = 0; k < count; ++k)
    place[k + 1] += place[k];
  LargeVector<std::array<std::int64_t, 3>> triangles(place[count]);
  parallel(count,
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t k = from; k < to; ++k)
      {
        const auto& t = piece.triangles[k];
        std::array<std::int64_t, 3>* out = triangles.data() + place[k];
        if (place[k + 1] - place[k] == 1)
        {
          *out = t;
          continue;
        }
        const std::int64_t m01 = splitVertex(t[0], t[1]), m12 = splitVertex(t[1], t[2]), m20 = splitVertex(t[2], t[0]);
        if (m01 >= 0 && m12 >= 0 && m20 >= 0)
        {
          out[0] = { t[0], m01, m20 };
          out[1] = { m01, t[1], m12 };
          out[2] = { m20, m12, t[2] };
          out[3] = { m01, m12, m20 };
          continue;
        }
        // The polygon with its split points, fanned from the first split point.
        std::int64_t polygon[5];
        int n = 0, first = -1;
        const std::int64_t mids[3] = { m01, m12, m20 };
        for (int c = 0; c < 3; ++c)
        {
          polygon[n++] = t[static_cast<std::size_t>(c)];
          if (mids[c] >= 0)
          {
            if (first < 0)
              first = n;
            polygon[n++] = mids[c];
          }
        }
        for (int c = 1; c + 1 < n; ++c)
          *out++ = { polygon[first], polygon[(first + c) % n], polygon[(first + c + 1) % n] };
      }
    });
  // A projected split point may land on another one or fold a triangle
  // where a crease passes near a vertex: the split points of a piece that
  // the projection turned over, or made degenerate (below 1e-6 of a voxel
  // face) from a proper triangle, go back on their edges. (Pieces that were
  // degenerate with their split points on the edges are left: marching
  // tetrahedra's snapped slivers near the box faces are such, and would
  // otherwise take back every split point near them.)
  std::vector<std::size_t> split; // the pieces with a split point
  for (std::size_t k = 0; k < count; ++k)
    if (place[k + 1] - place[k] > 1)
      for (std::size_t q = place[k]; q < place[k + 1]; ++q)
        split.push_back(q);
  auto at = [&](std::int64_t v, bool onEdge) -> const Point3&
  {
    const auto u = static_cast<std::size_t>(v);
    return onEdge && u >= original ? fallback[u - original] : piece.points[u];
  };
  const double tiny = 2e-6 * hmin * hmin; // twice the area
  // A piece's split points that fold it are pulled halfway back toward
  // their edges, again while they still fold it, then onto them: sharp
  // where the crease allows, on the edge where it passes too close to a
  // vertex.
  std::vector<double> weight(edges.size(), 1.0); // of the projection
  auto pullBack = [&](const std::array<std::int64_t, 3>& t, bool all)
  {
    bool changed = false;
    for (auto v : t)
      if (static_cast<std::size_t>(v) >= original)
      {
        const std::size_t e = static_cast<std::size_t>(v) - original;
        if (weight[e] == 0)
          continue;
        weight[e] = all ? 0.0 : 0.5 * weight[e];
        piece.points[static_cast<std::size_t>(v)] = fallback[e] + weight[e] * (projected[e] - fallback[e]);
        changed = true;
      }
    return changed;
  };
  // Then, as moving points off their edges may also push the surface
  // through another part of itself (across a bed thinner than the grid),
  // the pieces that cross another triangle (SurfaceCrossings.h) are pulled
  // back the same way, and the folds checked again. The index of the
  // triangles near the moved pieces is made once, for all places between
  // their projections and their edges; each round checks the pieces whose
  // points moved since they were last checked (by the round's fold passes
  // or the last round's crossings), until none moves (from the fourth round on
  // a crossing piece's points go all the way back, so this ends: with every
  // point on its edge the surface is that of marching tetrahedra).
  // The pieces of each split point (in order), and the pieces to look at
  // (in order): a flag per piece, read off the pieces with a split point.
  std::vector<std::size_t> pieceStart(edges.size() + 1, 0), pieceOf;
  for (const std::size_t k : split)
    for (auto v : triangles[k])
      if (static_cast<std::size_t>(v) >= original)
        ++pieceStart[static_cast<std::size_t>(v) - original + 1];
  for (std::size_t e = 0; e < edges.size(); ++e)
    pieceStart[e + 1] += pieceStart[e];
  pieceOf.resize(pieceStart.back());
  {
    std::vector<std::size_t> fill(pieceStart.begin(), pieceStart.end() - 1);
    for (const std::size_t k : split)
      for (auto v : triangles[k])
        if (static_cast<std::size_t>(v) >= original)
          pieceOf[fill[static_cast<std::size_t>(v) - original]++] = k;
  }
  std::vector<char> marked(triangles.size(), 0);
  std::vector<std::size_t> suspects;
  auto markPieces = [&](std::size_t e)
  {
    for (std::size_t i = pieceStart[e]; i < pieceStart[e + 1]; ++i)
      marked[pieceOf[i]] = 1;
  };
  auto takeMarked = [&]()
  {
    suspects.clear();
    for (const std::size_t k : split)
      if (marked[k])
      {
        suspects.push_back(k);
        marked[k] = 0;
      }
  };
  // The weight each split point had when its pieces were last looked at
  // (0: on its edge, where marching tetrahedra's surface is embedded): a
  // round looks at the pieces of the points that moved since, after its
  // fold passes, so no piece is looked at twice in the same place.
  std::vector<double> checked(edges.size(), 0.0);
  bool anyProjected = false;
  for (std::size_t e = 0; e < edges.size() && !anyProjected; ++e)
    anyProjected = projected[e] != fallback[e];
  std::unique_ptr<CrossingIndex> index;
  for (int round = 0; anyProjected && round < 12; ++round)
  {
    for (int pass = 0; pass < 5; ++pass)
    {
      bool changed = false;
      for (const std::size_t k : split)
      {
        const auto& t = triangles[k];
        const Eigen::Vector3d before = (at(t[1], true) - at(t[0], true)).cross(at(t[2], true) - at(t[0], true));
        const Eigen::Vector3d now = (at(t[1], false) - at(t[0], false)).cross(at(t[2], false) - at(t[0], false));
        const bool proper = before.norm() >= tiny;
        // (Turned over against its triangle, a piece may still be right: at
        // a crease of 90 degrees or more a piece that cut the corner turns
        // by about that much onto its surface. It is folded when it also
        // faces away from the crease's surfaces, their normals into the
        // rock, where marching tetrahedra's triangles face.)
        bool facing = now.dot(before) > 0;
        if (!facing)
        {
          facing = true;
          for (auto v : t)
            if (static_cast<std::size_t>(v) >= original)
            {
              const Eigen::Vector3d& n = inward[static_cast<std::size_t>(v) - original];
              facing = facing && n.squaredNorm() > 0 && now.dot(n) > 0;
            }
        }
        if (facing && (proper ? now.norm() >= tiny : now.norm() >= 1e-3 * before.norm()))
          continue;
        changed |= pullBack(t, pass == 4);
      }
      if (!changed)
        break;
    }
    for (std::size_t e = 0; e < edges.size(); ++e)
      if (projected[e] != fallback[e] && weight[e] != checked[e])
      {
        checked[e] = weight[e];
        markPieces(e);
      }
    takeMarked();
    if (suspects.empty())
      break;
    piece.triangles.swap(triangles);
    if (!index) // (the first round's suspects: every piece that will move)
      index = std::make_unique<CrossingIndex>(piece, suspects, fallback, original, hmin, parallel);
    // (Pieces whose split points all went back onto their edges need no look.)
    std::vector<std::size_t> look;
    for (const std::size_t k : suspects)
      for (auto v : piece.triangles[k])
        if (static_cast<std::size_t>(v) >= original && weight[static_cast<std::size_t>(v) - original] > 0)
        {
          look.push_back(k);
          break;
        }
    const std::vector<std::int64_t> crossing = index->partners(piece, look, parallel);
    piece.triangles.swap(triangles);
    // (Both: the piece that moved, and what it crosses, which may have
    // moved in an earlier round.)
    for (std::size_t q = 0; q < look.size(); ++q)
      if (crossing[q] >= 0)
      {
        pullBack(triangles[look[q]], round >= 3);
        pullBack(triangles[static_cast<std::size_t>(crossing[q])], round >= 3);
      }
  }
  piece.triangles = std::move(triangles);
  if (statistics)
  {
    // The vertices farther from the term they are on than a tenth of the
    // spacing (from the samples).
    for (std::size_t v = 0; v < original; ++v)
    {
      Eigen::Vector3d g;
      const double d = sampled(static_cast<std::size_t>(on[v]), piece.points[v], &g);
      statistics->offTheirTerm += std::abs(d) > 0.1 * hmin * g.norm();
    }
    // How far the projected points are from both their surfaces, exactly,
    // and how many stay on their edges or part way, by the angle between
    // the surfaces.
    statistics->splits += edges.size();
    for (std::size_t k = 0; k < edges.size(); ++k)
    {
      const Point3& y = piece.points[original + k];
      const bool full = projected[k] != fallback[k] && weight[k] == 1.0;
      statistics->projected += full;
      statistics->partly += projected[k] != fallback[k] && weight[k] > 0 && weight[k] < 1;
      Eigen::Vector3d g[2];
      double r[2];
      for (const int end : { 0, 1 })
      {
        const auto term = static_cast<std::size_t>(on[static_cast<std::size_t>(end ? edges[k].second : edges[k].first)]);
        r[end] = std::abs(exact(term, y, g[end])) / g[end].norm();
      }
      if (std::abs(g[0].dot(g[1])) < std::sqrt(0.5) * g[0].norm() * g[1].norm())
      {
        ++statistics->steepSplits;
        statistics->steepSharp += std::max(r[0], r[1]) <= 0.05 * hmin;
      }
      if (full)
        statistics->largestResidual = std::max({ statistics->largestResidual, r[0], r[1] });
    }
  }
}
}
