// Folds that moving crossings along their edges makes: mended by flipping
// the quad's diagonal where that is proper and crosses nothing, else by
// taking the points back to where marching tetrahedra interpolated them
// (FoldMending.h). Hand-made triangles in one voxel of a unit grid.
#include "FoldMending.h"

#include <gtest/gtest.h>

using namespace geosketch;

namespace
{
// One voxel, [0, 1]^3.
GridGeometry unitVoxel()
{
  GridGeometry g;
  g.nx = g.ny = g.nz = 2;
  return g;
}

// A flat quad at z = 0.5 of two triangles facing -z, (a, b, c) and (b, a, d),
// a = 0, b = 1, c = 2, d = 3.
struct Quad
{
  TriangleMesh mesh;
  LargeVector<Point3> interpolated;
  std::vector<int> term;
  Quad()
  {
    mesh.points = { Point3(0.1, 0.1, 0.5), Point3(0.9, 0.9, 0.5), Point3(0.9, 0.1, 0.5), Point3(0.1, 0.9, 0.5) };
    mesh.triangles = { { 0, 1, 2 }, { 1, 0, 3 } };
    interpolated.assign(mesh.points.begin(), mesh.points.end());
    term.assign(mesh.points.size(), 7);
  }
};
}

TEST(FoldMending, AFlipMendsAFoldAndMovesNoPoint)
{
  Quad q;
  // c moved across the diagonal a-b: (a, b, c) turns over; with the other
  // diagonal, (a, d, c) and (d, b, c) face -z as the quad does.
  q.mesh.points[2] = Point3(0.4, 0.6, 0.5);
  const LargeVector<Point3> moved = q.mesh.points;
  FoldStatistics statistics;
  mendFolds(q.mesh, q.interpolated, q.term, unitVoxel(), sequentialFor, &statistics);
  using Triangles = std::vector<std::array<std::int64_t, 3>>;
  EXPECT_EQ(Triangles(q.mesh.triangles.begin(), q.mesh.triangles.end()), (Triangles{ { 0, 3, 2 }, { 3, 1, 2 } }));
  EXPECT_EQ(q.mesh.points, moved);
  EXPECT_EQ(q.term, std::vector<int>(4, 7));
  EXPECT_EQ(statistics.flips, 1u);
  EXPECT_EQ(statistics.restored, 0u);
  EXPECT_EQ(statistics.undone, 0u);
}

TEST(FoldMending, WithoutAProperFlipThePointsGoBack)
{
  Quad q;
  // c moved beyond d: with either diagonal a triangle turns over.
  q.mesh.points[2] = Point3(-0.3, 1.3, 0.5);
  FoldStatistics statistics;
  mendFolds(q.mesh, q.interpolated, q.term, unitVoxel(), sequentialFor, &statistics);
  using Triangles = std::vector<std::array<std::int64_t, 3>>;
  EXPECT_EQ(Triangles(q.mesh.triangles.begin(), q.mesh.triangles.end()), (Triangles{ { 0, 1, 2 }, { 1, 0, 3 } }));
  EXPECT_EQ(q.mesh.points, q.interpolated);
  // (Back where marching tetrahedra put it, the point takes its term from
  // the samples.)
  EXPECT_EQ(q.term, (std::vector<int>{ 7, 7, -1, 7 }));
  EXPECT_EQ(statistics.flips, 0u);
  EXPECT_EQ(statistics.restored, 1u);
}

TEST(FoldMending, AFlipThatCrossesAnotherTriangleIsUndone)
{
  Quad q;
  q.mesh.points[2] = Point3(0.4, 0.6, 0.5);
  // A needle through the middle of the new (a, d, c), in the same voxel.
  for (const Point3& p : { Point3(0.2, 0.5, 0.3), Point3(0.3, 0.6, 0.3), Point3(0.25, 0.55, 0.7) })
  {
    q.mesh.points.push_back(p);
    q.interpolated.push_back(p);
    q.term.push_back(7);
  }
  q.mesh.triangles.push_back({ 4, 5, 6 });
  FoldStatistics statistics;
  mendFolds(q.mesh, q.interpolated, q.term, unitVoxel(), sequentialFor, &statistics);
  using Triangles = std::vector<std::array<std::int64_t, 3>>;
  EXPECT_EQ(Triangles(q.mesh.triangles.begin(), q.mesh.triangles.end()), (Triangles{ { 0, 1, 2 }, { 1, 0, 3 }, { 4, 5, 6 } }));
  EXPECT_EQ(q.mesh.points, q.interpolated);
  EXPECT_EQ(q.term[2], -1);
  EXPECT_EQ(statistics.undone, 1u);
  EXPECT_EQ(statistics.flips, 0u);
}

TEST(FoldMending, MarchingTetrahedraSliversAreLeftAsTheyAre)
{
  // A sliver (three points nearly in a line) with its points where they were
  // interpolated, or within rounding of it: folded by the test of area, but
  // not by a move; it stays, and so do its terms.
  TriangleMesh mesh;
  mesh.points = { Point3(0.1, 0.1, 0.5), Point3(0.9, 0.1, 0.5), Point3(0.5, 0.1 + 1e-9, 0.5) };
  mesh.triangles = { { 0, 1, 2 } };
  LargeVector<Point3> interpolated(mesh.points.begin(), mesh.points.end());
  mesh.points[2].x() += 1e-14;
  std::vector<int> term(3, 4);
  FoldStatistics statistics;
  mendFolds(mesh, interpolated, term, unitVoxel(), sequentialFor, &statistics);
  EXPECT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(term, std::vector<int>(3, 4));
  EXPECT_EQ(statistics.flips, 0u);
  EXPECT_EQ(statistics.restored, 0u);
}
