// The Kuhn / Freudenthal tables (KuhnTetrahedra.h): the six tetrahedra are
// the six paths from corner 0 to corner 7, each of a sixth of the voxel,
// and together they fill it once; the voxel's faces are cut along their
// diagonals from the lowest corner to the highest (so neighbours agree);
// the edge table holds exactly the tetrahedra's 19 edges, each a node's
// edge of one of the seven directions.
#include "KuhnTetrahedra.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>
#include <utility>

using namespace geosketch;

namespace
{
Eigen::Vector3d corner(int c)
{
  return Eigen::Vector3d(kuhn::cornerOffset(c, 0), kuhn::cornerOffset(c, 1), kuhn::cornerOffset(c, 2));
}

/// The barycentric coordinates of p in tetrahedron t.
Eigen::Vector4d barycentric(int t, const Eigen::Vector3d& p)
{
  Eigen::Matrix4d m;
  for (int i = 0; i < 4; ++i)
  {
    m.block<3, 1>(0, i) = corner(kuhn::Tetrahedra[t][i]);
    m(3, i) = 1;
  }
  Eigen::Vector4d rhs;
  rhs << p, 1;
  return m.fullPivLu().solve(rhs);
}
}

TEST(KuhnTetrahedra, TetrahedraArePathsAlongTheAxesInEveryOrder)
{
  std::set<std::array<int, 3>> orders;
  for (int t = 0; t < 6; ++t)
  {
    EXPECT_EQ(kuhn::Tetrahedra[t][0], 0);
    EXPECT_EQ(kuhn::Tetrahedra[t][3], 7);
    std::array<int, 3> order{};
    for (int i = 0; i < 3; ++i)
    {
      const int axis = kuhn::Path[t][i];
      order[static_cast<std::size_t>(i)] = axis;
      EXPECT_EQ(kuhn::Tetrahedra[t][i + 1], kuhn::Tetrahedra[t][i] | (1 << axis)) << "tetrahedron " << t << " step " << i;
      EXPECT_EQ(kuhn::Tetrahedra[t][i] & (1 << axis), 0);
    }
    orders.insert(order);
  }
  EXPECT_EQ(orders.size(), 6u); // every order of the three axes once
}

TEST(KuhnTetrahedra, TheSixFillTheVoxelOnce)
{
  for (int t = 0; t < 6; ++t)
  {
    Eigen::Matrix3d edges;
    for (int i = 0; i < 3; ++i)
      edges.col(i) = corner(kuhn::Tetrahedra[t][i + 1]) - corner(0);
    EXPECT_NEAR(std::abs(edges.determinant()) / 6, 1.0 / 6, 1e-15) << "tetrahedron " << t;
  }
  // A point lies in exactly one, the one whose path takes the axes in
  // decreasing order of its offsets.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int n = 0; n < 2000; ++n)
  {
    const Eigen::Vector3d p(unit(random), unit(random), unit(random));
    int inside = 0, which = -1;
    for (int t = 0; t < 6; ++t)
      if (barycentric(t, p).minCoeff() > -1e-12)
        ++inside, which = t;
    ASSERT_EQ(inside, 1) << p.transpose();
    for (int i = 0; i + 1 < 3; ++i)
      EXPECT_GE(p[kuhn::Path[which][i]], p[kuhn::Path[which][i + 1]]);
  }
}

TEST(KuhnTetrahedra, VoxelFacesAreCutAlongTheirLowToHighDiagonal)
{
  // Every triangle of a tetrahedron on a face of the voxel holds that
  // face's lowest and highest corners: the face's two triangles share that
  // diagonal, whichever voxel of the two beside it cuts it.
  int onFaces = 0;
  for (int t = 0; t < 6; ++t)
    for (int k = 0; k < 4; ++k)
    {
      std::array<int, 3> face{};
      for (int i = 0, j = 0; i < 4; ++i)
        if (i != k)
          face[static_cast<std::size_t>(j++)] = kuhn::Tetrahedra[t][i];
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side)
        {
          const bool all = std::all_of(face.begin(), face.end(), [&](int c) { return kuhn::cornerOffset(c, axis) == side; });
          if (!all)
            continue;
          ++onFaces;
          const int lowest = side << axis, highest = 7 & ~((1 - side) << axis);
          EXPECT_NE(std::find(face.begin(), face.end(), lowest), face.end());
          EXPECT_NE(std::find(face.begin(), face.end(), highest), face.end());
        }
    }
  EXPECT_EQ(onFaces, 12); // two triangles on each of the six faces
}

TEST(KuhnTetrahedra, EdgeTableHoldsTheTetrahedraEdges)
{
  std::set<std::pair<int, int>> fromTetrahedra;
  for (const auto& t : kuhn::Tetrahedra)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        fromTetrahedra.insert({ std::min(t[i], t[j]), std::max(t[i], t[j]) });
  EXPECT_EQ(fromTetrahedra.size(), static_cast<std::size_t>(kuhn::EdgeCount));
  std::set<std::pair<int, int>> fromTable;
  for (int e = 0; e < kuhn::EdgeCount; ++e)
  {
    const int a = kuhn::Edges.from[e], b = kuhn::Edges.to[e], d = kuhn::Edges.direction[e];
    EXPECT_LT(a, b);
    EXPECT_EQ(a | kuhn::DirectionBits[d], b);
    EXPECT_EQ(a & kuhn::DirectionBits[d], 0);
    EXPECT_EQ(kuhn::direction(a, b), d);
    EXPECT_EQ(kuhn::Edges.index[a][b], e);
    EXPECT_EQ(kuhn::Edges.index[b][a], e);
    if (e > 0) // by lower corner, then direction
      EXPECT_TRUE(kuhn::Edges.from[e - 1] < a || (kuhn::Edges.from[e - 1] == a && kuhn::Edges.direction[e - 1] < d));
    fromTable.insert({ a, b });
  }
  EXPECT_EQ(fromTable, fromTetrahedra);
  int none = 0;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b)
      none += kuhn::Edges.index[a][b] < 0;
  EXPECT_EQ(none, 64 - 2 * kuhn::EdgeCount);
}

TEST(KuhnTetrahedra, DirectionsAreTheSevenStepsOfANode)
{
  const std::array<Eigen::Vector3d, 7> steps = { Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1),
    Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(0, 1, 1), Eigen::Vector3d(1, 1, 1) };
  for (int d = 0; d < kuhn::DirectionCount; ++d)
  {
    EXPECT_EQ(corner(kuhn::DirectionBits[d]), steps[static_cast<std::size_t>(d)]);
    EXPECT_EQ(kuhn::direction(0, kuhn::DirectionBits[d]), d);
    // From any corner that can take that step.
    for (int a = 0; a < 8; ++a)
      if ((a & kuhn::DirectionBits[d]) == 0)
        EXPECT_EQ(kuhn::direction(a, a | kuhn::DirectionBits[d]), d);
  }
}
