#include "CreaseSplitting.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace geosketch
{
void splitAtCreases(TriangleMesh& piece, std::size_t termCount, const std::vector<int>& group,
  const std::vector<int>& known, const std::function<double(std::size_t, const Point3&)>& sampled,
  const std::function<double(std::size_t, const Point3&, Eigen::Vector3d&)>& exact, double hmin, const Box3& box,
  const ParallelFor& parallel)
{
  const double slack = 1e-9 * hmin;
  auto inBox = [&](const Point3& y)
  { return (y.array() >= box.min.array() - slack).all() && (y.array() <= box.max.array() + slack).all(); };
  // Every vertex takes the term that is smallest there (the surface it lies on).
  const std::size_t original = piece.points.size();
  std::vector<int> on(original, 0);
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
          const double d = sampled(q, piece.points[v]);
          if (d < best)
            best = d, on[v] = static_cast<int>(q);
        }
      }
    });
  // The edges between vertices on different terms, once each.
  using Edge = std::pair<std::int64_t, std::int64_t>;
  std::vector<Edge> edges;
  for (const auto& t : piece.triangles)
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      if (on[static_cast<std::size_t>(a)] != on[static_cast<std::size_t>(b)])
        edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  // Each split point: where the two terms are equal along the edge (from
  // the samples), then onto the crease (both zero, exactly) by minimum-norm
  // Gauss-Newton steps.
  std::vector<Point3> fallback(edges.size()), projected(edges.size());
  parallel(edges.size(),
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t k = b; k < e; ++k)
      {
        const std::size_t A = static_cast<std::size_t>(on[static_cast<std::size_t>(edges[k].first)]);
        const std::size_t B = static_cast<std::size_t>(on[static_cast<std::size_t>(edges[k].second)]);
        const Point3 pa = piece.points[static_cast<std::size_t>(edges[k].first)];
        const Point3 pb = piece.points[static_cast<std::size_t>(edges[k].second)];
        const double da = sampled(A, pa) - sampled(B, pa), db = sampled(A, pb) - sampled(B, pb);
        // (Samples of a block's terms may be missing far from the block:
        // then the middle of the edge.)
        const double ratio = da / (da - db);
        const double s = std::clamp(std::isfinite(ratio) ? ratio : 0.5, 0.05, 0.95);
        const Point3 q = pa + s * (pb - pa);
        fallback[k] = q;
        projected[k] = q;
        Point3 y = q;
        bool crease = true;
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
          {
            crease = false; // parallel surfaces: no crease to find
            break;
          }
          const Eigen::Vector3d step = J.transpose() * JJ.inverse() * r;
          y -= step;
          if (step.norm() < 1e-7 * hmin)
            break; // converged (at once for planes: the box, planar faults)
        }
        // A crease outside the box is that of two surfaces meeting beyond
        // the solid: the point stays on its edge.
        if (crease && y.allFinite() && (y - q).norm() <= 0.5 * (pb - pa).norm() && inBox(y))
          projected[k] = y;
      }
    });
  piece.points.insert(piece.points.end(), projected.begin(), projected.end());
  auto splitVertex = [&](std::int64_t a, std::int64_t b) -> std::int64_t
  {
    if (on[static_cast<std::size_t>(a)] == on[static_cast<std::size_t>(b)])
      return -1;
    const Edge key(std::min(a, b), std::max(a, b));
    const auto it = std::lower_bound(edges.begin(), edges.end(), key);
    return static_cast<std::int64_t>(original + static_cast<std::size_t>(it - edges.begin()));
  };
  // Triangles re-triangulated around their split edges. Split edges are
  // shared by both their triangles, so the surface stays closed.
  std::vector<std::array<std::int64_t, 3>> triangles;
  std::vector<Eigen::Vector3d> parentNormal; // of the triangle each one comes from
  triangles.reserve(piece.triangles.size() + 2 * edges.size());
  parentNormal.reserve(triangles.capacity());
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
      std::int64_t polygon[5];
      int n = 0, first = -1;
      const std::int64_t mids[3] = { m01, m12, m20 };
      for (int k = 0; k < 3; ++k)
      {
        polygon[n++] = t[static_cast<std::size_t>(k)];
        if (mids[k] >= 0)
        {
          if (first < 0)
            first = n;
          polygon[n++] = mids[k];
        }
      }
      for (int k = 1; k + 1 < n; ++k)
        triangles.push_back({ polygon[first], polygon[(first + k) % n], polygon[(first + k + 1) % n] });
    }
    parentNormal.resize(triangles.size(), normal);
  }
  // A projected split point may land on another one or fold a triangle
  // where a crease passes near a vertex: put the split points of such
  // triangles back on their edges (where nothing degenerates).
  for (int pass = 0; pass < 4; ++pass)
  {
    bool changed = false;
    for (std::size_t k = 0; k < triangles.size(); ++k)
    {
      const auto& t = triangles[k];
      const Point3 &a = piece.points[static_cast<std::size_t>(t[0])], &b = piece.points[static_cast<std::size_t>(t[1])],
                   &c = piece.points[static_cast<std::size_t>(t[2])];
      const Eigen::Vector3d n = (b - a).cross(c - a);
      if (0.5 * n.norm() >= 1e-6 * hmin * hmin && n.dot(parentNormal[k]) > 0)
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
}
