// Pieces of a model's grid (GridPiece.h): they cover the grid, meet on one
// plane of nodes at multiples of the coarse step, split the longer
// horizontal axis, and the samples of a piece put every node of it on the
// side of every surface the whole grid's samples put it (the values of
// nodes far from any surface are interpolated, and may be interpolated from
// other nodes near a face between pieces); the caps on the faces between
// pieces are dropped.
#include "GridPiece.h"
#include "ModelSampler.h"

#include "MapDocumentIO.h"
#include "MapModeller.h"
#include "SeriesSamples.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace geosketch;

TEST(GridPiece, PiecesCoverTheGridAndMeetAtCoarseCells)
{
  for (int pieces : { 1, 2, 3, 4, 7 })
  {
    int next = 0;
    for (int k = 0; k < pieces; ++k)
    {
      const GridPiece p = gridPiece(50, 40, 18, 8, k, pieces);
      EXPECT_EQ(p.nodes[2], 0);
      EXPECT_EQ(p.nodes[3], 39);
      EXPECT_EQ(p.nodes[4], 0);
      EXPECT_EQ(p.nodes[5], 17);
      ASSERT_FALSE(p.empty());
      EXPECT_EQ(p.nodes[0], next) << k << " of " << pieces; // shares the last plane of the one before
      EXPECT_EQ(p.nodes[0] % 8, 0);
      next = p.nodes[1];
    }
    EXPECT_EQ(next, 49);
  }
  EXPECT_TRUE(gridPiece(50, 40, 18, 8, 0, 1).isWhole());
  // The longer horizontal axis is split.
  const GridPiece y = gridPiece(20, 60, 18, 8, 1, 2);
  EXPECT_EQ(y.nodes[0], 0);
  EXPECT_EQ(y.nodes[1], 19);
  EXPECT_GT(y.nodes[2], 0);
  // More pieces than coarse cells (2 along x here): one piece is empty.
  int empty = 0;
  for (int k = 0; k < 3; ++k)
    empty += gridPiece(17, 10, 10, 8, k, 3).empty();
  EXPECT_EQ(empty, 1);
  EXPECT_THROW(gridPiece(50, 40, 18, 8, 2, 2), std::invalid_argument);
  EXPECT_THROW(gridPiece(1, 40, 18, 8, 0, 1), std::invalid_argument);
}

TEST(GridPiece, BoxIsTheModelBoxsPart)
{
  const Box3 model{ Point3(0, 0, -400), Point3(1000, 500, 0) };
  const GridPiece p = gridPiece(41, 21, 9, 8, 1, 2);
  const Box3 b = p.box(model);
  EXPECT_DOUBLE_EQ(b.min.x(), 1000.0 / 40 * p.nodes[0]);
  EXPECT_EQ(b.max.x(), 1000.0); // the model's own face, exactly
  EXPECT_EQ(b.min.y(), 0.0);
  EXPECT_EQ(b.max.z(), 0.0);
}

TEST(GridPiece, InnerCapsAreDropped)
{
  const Box3 model{ Point3(0, 0, 0), Point3(10, 10, 10) };
  const GridPiece p = gridPiece(11, 11, 11, 1, 0, 2); // x from 0 to 5
  TriangleMesh m;
  m.points = { Point3(5, 0, 0), Point3(5, 1, 0), Point3(5, 0, 1), Point3(0, 0, 0), Point3(0, 1, 0), Point3(0, 0, 1),
    Point3(4, 0, 0) };
  m.triangles = { { 0, 1, 2 }, { 3, 4, 5 }, { 6, 1, 2 } };
  dropInnerCaps(m, p, model);
  ASSERT_EQ(m.triangles.size(), 2u); // the cap on x = 5 goes, the model's face x = 0 and the slanted one stay
  EXPECT_EQ(m.triangles[0][0], 3);
  EXPECT_EQ(m.triangles[1][0], 6);
}

TEST(GridPiece, SamplesOfAPieceAreTheWholeGrids)
{
  const MapDocument doc = readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig09-dome.json");
  MapModeller modeller;
  const MapModel m = modeller.model(doc);
  ASSERT_TRUE(m.anythingBuilt());
  const ParallelFor serial = [](std::size_t n, const std::function<void(std::size_t, std::size_t)>& f) { f(0, n); };
  ModelSampler whole, part;
  const auto all = whole.sample(*m.model, 33, 25, 9, 8, serial);
  const GridPiece piece = gridPiece(33, 25, 9, 8, 1, 2);
  const auto some = part.sample(*m.model, piece, 8, serial);
  const std::array<int, 3> n = piece.resolution();
  ASSERT_EQ(some->grid.resolution, n);
  for (std::size_t s = 0; s < all->series.size(); ++s)
  {
    if (!all->series[s])
      continue;
    ASSERT_TRUE(some->series[s]);
    ASSERT_FALSE(all->series[s]->isoValues.empty());
    int otherSide = 0, same = 0, nodes = 0;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
        {
          const double a = all->series[s]->own[all->grid.index(piece.nodes[0] + i + 1, piece.nodes[2] + j + 1, piece.nodes[4] + k + 1)];
          const double b = some->series[s]->own[some->grid.index(i + 1, j + 1, k + 1)];
          for (double iso : all->series[s]->isoValues)
            otherSide += (a >= iso) != (b >= iso);
          same += a == b;
          ++nodes;
        }
    EXPECT_EQ(otherSide, 0) << "series " << s;
    EXPECT_GT(same, nodes * 9 / 10) << "series " << s; // most nodes: the very same value
  }
}
