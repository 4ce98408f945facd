#include "FoldMending.h"

#include "SurfaceCrossings.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>

namespace geosketch
{
namespace
{
using Triangle = std::array<std::int64_t, 3>;

template <class Points>
Eigen::Vector3d normalOf(const Points& at, std::int64_t a, std::int64_t b, std::int64_t c)
{
  const Point3& pa = at[static_cast<std::size_t>(a)];
  return (at[static_cast<std::size_t>(b)] - pa).cross(at[static_cast<std::size_t>(c)] - pa);
}

bool hasPoint(const Triangle& t, std::int64_t v)
{
  return t[0] == v || t[1] == v || t[2] == v;
}

/// The triangles of a mesh by the voxel of the grid each lies in: those of
/// a voxel, and of the voxels touching it.
class TrianglesByVoxel
{
public:
  TrianglesByVoxel(const TriangleMesh& mesh, const LargeVector<Point3>& at, const GridGeometry& grid,
    const ParallelFor& parallel)
    : Voxels{ { std::max(1, grid.nx - 1), std::max(1, grid.ny - 1), std::max(1, grid.nz - 1) } }
  {
    // (A triangle's centre, where its points were interpolated: inside its
    // voxel, or on a face of it for a triangle on that face, which either
    // voxel then holds.)
    const Point3 inverse = grid.spacing.cwiseInverse();
    VoxelOf.resize(mesh.triangles.size());
    parallel(mesh.triangles.size(),
      [&](std::size_t from, std::size_t to)
      {
        for (std::size_t k = from; k < to; ++k)
        {
          const Triangle& t = mesh.triangles[k];
          const Point3 centre = (at[static_cast<std::size_t>(t[0])] + at[static_cast<std::size_t>(t[1])] + at[static_cast<std::size_t>(t[2])]) / 3.0;
          std::int64_t c[3];
          for (int a = 0; a < 3; ++a)
            c[a] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((centre(a) - grid.origin(a)) * inverse(a))), 0,
              Voxels[static_cast<std::size_t>(a)] - 1);
          VoxelOf[k] = c[0] + Voxels[0] * (c[1] + Voxels[1] * c[2]);
        }
      });
    // (By a counting sort: stable, in the triangles' order within a voxel.)
    const std::size_t voxelCount = static_cast<std::size_t>(Voxels[0] * Voxels[1] * Voxels[2]);
    Start.assign(voxelCount + 1, 0);
    for (const std::int64_t v : VoxelOf)
      ++Start[static_cast<std::size_t>(v) + 1];
    for (std::size_t v = 0; v < voxelCount; ++v)
      Start[v + 1] += Start[v];
    Order.resize(mesh.triangles.size());
    LargeVector<std::uint32_t> fill(Start.begin(), Start.end() - 1);
    for (std::size_t k = 0; k < VoxelOf.size(); ++k)
      Order[fill[static_cast<std::size_t>(VoxelOf[k])]++] = static_cast<std::uint32_t>(k);
  }

  std::int64_t voxelOf(std::size_t k) const { return VoxelOf[k]; }
  const std::int64_t* size() const { return Voxels.data(); }

  /// visit(t) for the triangles of voxel v, until it returns true (then true).
  template <class Visit>
  bool inVoxel(std::int64_t v, const Visit& visit) const
  {
    return inRange(v, v, visit);
  }

  /// visit(t) for the triangles of voxel v and the voxels touching it, until
  /// it returns true (then true).
  template <class Visit>
  bool around(std::int64_t v, const Visit& visit) const
  {
    const std::int64_t c[3] = { v % Voxels[0], (v / Voxels[0]) % Voxels[1], v / (Voxels[0] * Voxels[1]) };
    for (std::int64_t z = std::max<std::int64_t>(0, c[2] - 1); z <= std::min(Voxels[2] - 1, c[2] + 1); ++z)
      for (std::int64_t y = std::max<std::int64_t>(0, c[1] - 1); y <= std::min(Voxels[1] - 1, c[1] + 1); ++y)
      {
        const std::int64_t row = Voxels[0] * (y + Voxels[1] * z);
        if (inRange(row + std::max<std::int64_t>(0, c[0] - 1), row + std::min(Voxels[0] - 1, c[0] + 1), visit))
          return true;
      }
    return false;
  }

private:
  template <class Visit>
  bool inRange(std::int64_t first, std::int64_t last, const Visit& visit) const
  {
    for (std::uint32_t i = Start[static_cast<std::size_t>(first)]; i < Start[static_cast<std::size_t>(last) + 1]; ++i)
      if (visit(static_cast<std::size_t>(Order[i])))
        return true;
    return false;
  }

  std::array<std::int64_t, 3> Voxels;
  std::vector<std::int64_t> VoxelOf;
  std::vector<std::uint32_t> Order; // the triangles by voxel
  LargeVector<std::uint32_t> Start; // per voxel, where its triangles begin in Order (and the end; as large as the grid)
};
}

void mendFolds(TriangleMesh& mesh, const LargeVector<Point3>& interpolated, std::vector<int>& term,
  const GridGeometry& grid, const ParallelFor& parallel, FoldStatistics* statistics)
{
  FoldStatistics counted;
  const double hmin = grid.spacing.minCoeff();
  const double smallestArea = 1e-6 * hmin * hmin;
  auto isMoved = [&](std::int64_t v)
  {
    return (mesh.points[static_cast<std::size_t>(v)] - interpolated[static_cast<std::size_t>(v)]).squaredNorm() > 1e-12 * hmin * hmin;
  };
  // (Only a triangle with a point off its interpolated place can fold:
  // those are listed, and points only go back.)
  std::vector<std::size_t> movable;
  std::vector<char> isMovable(mesh.triangles.size(), 0);
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k)
    for (const auto id : mesh.triangles[k])
      if (mesh.points[static_cast<std::size_t>(id)] != interpolated[static_cast<std::size_t>(id)])
      {
        movable.push_back(k);
        isMovable[k] = 1;
        break;
      }
  // Whether triangle (a, b, c) is proper where the points are now and where
  // they were interpolated, facing the same way there and as `reference`.
  auto proper = [&](std::int64_t a, std::int64_t b, std::int64_t c, const Eigen::Vector3d& reference)
  {
    const Eigen::Vector3d now = normalOf(mesh.points, a, b, c), before = normalOf(interpolated, a, b, c);
    return now.dot(before) > 0 && 0.5 * now.norm() >= smallestArea && 0.5 * before.norm() >= smallestArea &&
      before.dot(reference) > 0 && now.dot(reference) > 0;
  };
  auto restore = [&](const Triangle& t)
  {
    bool changed = false;
    for (const auto id : t)
      if (mesh.points[static_cast<std::size_t>(id)] != interpolated[static_cast<std::size_t>(id)])
      {
        // (A point that moved by rounding only keeps its term.)
        if (isMoved(id))
        {
          term[static_cast<std::size_t>(id)] = -1;
          ++counted.restored;
        }
        mesh.points[static_cast<std::size_t>(id)] = interpolated[static_cast<std::size_t>(id)];
        changed = true;
      }
    return changed;
  };
  std::unique_ptr<TrianglesByVoxel> voxels; // once a flip is tried
  std::vector<char> flippedOnce;            // a triangle flips once at most: any flip can be undone alone
  struct Flip
  {
    std::size_t k, o;
    Triangle wasK, wasO;
  };
  std::vector<Flip> flips; // in place
  // Flips triangle k with a neighbour in its voxel where that mends it.
  auto flip = [&](std::size_t k)
  {
    if (flippedOnce[k])
      return false;
    const Triangle t = mesh.triangles[k];
    const std::int64_t voxel = voxels->voxelOf(k);
    for (int e = 0; e < 3; ++e)
    {
      const std::int64_t a = t[static_cast<std::size_t>(e)], b = t[static_cast<std::size_t>((e + 1) % 3)],
                         c = t[static_cast<std::size_t>((e + 2) % 3)];
      // The triangle with the edge from b to a.
      std::ptrdiff_t o = -1;
      voxels->inVoxel(voxel,
        [&](std::size_t u)
        {
          const Triangle& s = mesh.triangles[u];
          for (int i = 0; i < 3 && u != k; ++i)
            if (s[static_cast<std::size_t>(i)] == b && s[static_cast<std::size_t>((i + 1) % 3)] == a)
              o = static_cast<std::ptrdiff_t>(u);
          return o >= 0;
        });
      if (o < 0 || flippedOnce[static_cast<std::size_t>(o)])
        continue;
      const Triangle& u = mesh.triangles[static_cast<std::size_t>(o)];
      const std::int64_t d = u[0] != a && u[0] != b ? u[0] : u[1] != a && u[1] != b ? u[1] : u[2];
      if (d == c)
        continue;
      const Eigen::Vector3d reference = normalOf(interpolated, a, b, c).normalized() + normalOf(interpolated, b, a, d).normalized();
      if (!proper(a, d, c, reference) || !proper(d, b, c, reference))
        continue;
      // (A triangle with both c and d lies in a voxel touching this one:
      // each is on an edge or a corner of it.)
      if (voxels->around(voxel, [&](std::size_t w) { return hasPoint(mesh.triangles[w], c) && hasPoint(mesh.triangles[w], d); }))
        continue;
      flips.push_back({ k, static_cast<std::size_t>(o), t, u });
      mesh.triangles[k] = { a, d, c };
      mesh.triangles[static_cast<std::size_t>(o)] = { d, b, c };
      flippedOnce[k] = flippedOnce[static_cast<std::size_t>(o)] = 1;
      if (!isMovable[static_cast<std::size_t>(o)])
      {
        isMovable[static_cast<std::size_t>(o)] = 1;
        movable.push_back(static_cast<std::size_t>(o));
      }
      ++counted.flips;
      return true;
    }
    return false;
  };
  auto crossesNear = [&](std::size_t k)
  { return voxels->around(voxels->voxelOf(k), [&](std::size_t w) { return w != k && trianglesCross(mesh, k, w); }); };
  auto isFolded = [&](std::size_t k)
  {
    const Triangle& t = mesh.triangles[k];
    const Eigen::Vector3d now = normalOf(mesh.points, t[0], t[1], t[2]), before = normalOf(interpolated, t[0], t[1], t[2]);
    return !(now.dot(before) > 0 && 0.5 * now.norm() >= smallestArea);
  };
  std::vector<char> folded;
  std::vector<std::int64_t> undoneVoxels; // of the flips undone in the last pass
  for (int pass = 0; pass < 4 && !movable.empty(); ++pass)
  {
    folded.assign(movable.size(), 0);
    parallel(movable.size(),
      [&](std::size_t from, std::size_t to)
      {
        for (std::size_t m = from; m < to; ++m)
          folded[m] = isFolded(movable[m]);
      });
    const bool flipping = pass < 3;
    const std::size_t looked = folded.size(), flipsBefore = flips.size();
    bool changed = false;
    // The voxels of the triangles whose points went back (once voxels are
    // known), and of the flips undone in the last pass.
    std::vector<std::int64_t> restoredVoxels;
    restoredVoxels.swap(undoneVoxels);
    for (std::size_t m = 0; m < looked; ++m)
    {
      // (Found folded at the start of the pass, and still: a flip of a
      // neighbour, or points it shares taken back, may have mended it.)
      if (!folded[m] || !isFolded(movable[m]))
        continue;
      ++counted.folded;
      // (Only a fold the points' moves made: not one of marching
      // tetrahedra's own slivers, whose points moved by rounding at most.)
      const Triangle& t = mesh.triangles[movable[m]];
      if (!isMoved(t[0]) && !isMoved(t[1]) && !isMoved(t[2]))
      {
        changed |= restore(t); // (back by rounding)
        continue;
      }
      if (flipping && 0.5 * normalOf(interpolated, t[0], t[1], t[2]).norm() >= 10 * smallestArea)
      {
        if (!voxels)
        {
          voxels = std::make_unique<TrianglesByVoxel>(mesh, interpolated, grid, parallel);
          flippedOnce.assign(mesh.triangles.size(), 0);
        }
        if (flip(movable[m]))
        {
          changed = true;
          continue;
        }
      }
      if (restore(t))
      {
        changed = true;
        if (voxels)
          restoredVoxels.push_back(voxels->voxelOf(movable[m]));
      }
    }
    // The flips of this pass that cross another triangle are undone, with
    // their points taken back; so are the earlier ones that do now, near
    // triangles whose points went back (a point moves the triangles of the
    // voxels touching its own: a flip within two voxels of one).
    if (!flips.empty())
    {
      auto near = [&](std::int64_t v)
      {
        const std::int64_t* n = voxels->size();
        const std::int64_t c[3] = { v % n[0], (v / n[0]) % n[1], v / (n[0] * n[1]) };
        for (const std::int64_t w : restoredVoxels)
        {
          const std::int64_t d[3] = { w % n[0], (w / n[0]) % n[1], w / (n[0] * n[1]) };
          if (std::abs(d[0] - c[0]) <= 2 && std::abs(d[1] - c[1]) <= 2 && std::abs(d[2] - c[2]) <= 2)
            return true;
        }
        return false;
      };
      std::vector<char> crossing(flips.size(), 0);
      parallel(flips.size(),
        [&](std::size_t from, std::size_t to)
        {
          for (std::size_t i = from; i < to; ++i)
            if (i >= flipsBefore || near(voxels->voxelOf(flips[i].k)))
              crossing[i] = crossesNear(flips[i].k) || crossesNear(flips[i].o);
        });
      std::vector<Flip> kept;
      for (std::size_t i = 0; i < crossing.size(); ++i)
      {
        const Flip& f = flips[i];
        if (!crossing[i])
        {
          kept.push_back(f);
          continue;
        }
        mesh.triangles[f.k] = f.wasK;
        mesh.triangles[f.o] = f.wasO;
        undoneVoxels.push_back(voxels->voxelOf(f.k));
        restore(f.wasK);
        restore(f.wasO);
        ++counted.undone;
        --counted.flips;
        changed = true;
      }
      flips.swap(kept);
    }
    if (!changed)
      break;
  }
  if (statistics)
    *statistics = counted;
}
}
