// The series tree (SeriesTree.h) from a map's relations: one series is one
// root; a series overlies a chain and takes the deepest as its parent (a
// later unconformity truncating an older one nests); roots by their first
// rock, children by their unconformity's stroke, ids breadth-first; series
// without rocks are left out; a cycle is reported and broken; relations
// that do not hold together are refused.
#include "SeriesTree.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace geosketch;

namespace
{
const std::vector<std::string> Rocks = { "A", "B", "C", "D", "E", "F", "G" };

SeriesRelations relations(std::size_t n)
{
  SeriesRelations r;
  r.overlies.resize(n);
  r.unconformity.assign(n, -1);
  r.rocks.resize(n);
  return r;
}
}

TEST(SeriesTree, OneSeriesIsOneRoot)
{
  SeriesRelations r = relations(1);
  r.rocks[0] = { 2, 0, 1 };
  const SeriesTree t = buildSeriesTree(r, Rocks);
  ASSERT_EQ(t.nodes.size(), 1u);
  EXPECT_EQ(t.nodes[0].id, 0);
  EXPECT_EQ(t.nodes[0].rocks, (std::vector<std::string>{ "A", "B", "C" })); // by rock id
  EXPECT_FALSE(t.nodes[0].parent);
  EXPECT_FALSE(t.nodes[0].unconformity);
  EXPECT_EQ(t.publicId.at(0), 0);
  EXPECT_TRUE(t.errors.empty());
}

TEST(SeriesTree, TheParentIsTheDeepestSeriesOverlain)
{
  // Label 2 overlies 0 and 1, and 1 overlies 0: 2's parent is 1, the chain
  // 0 <- 1 <- 2 (Fig. 11's nesting).
  SeriesRelations r = relations(3);
  r.rocks = { { 0 }, { 1, 2 }, { 3 } };
  r.overlies[1] = { 0 };
  r.overlies[2] = { 0, 1 };
  r.unconformity = { -1, 4, 7 };
  const SeriesTree t = buildSeriesTree(r, Rocks);
  ASSERT_EQ(t.nodes.size(), 3u);
  EXPECT_EQ(t.nodes[0].rocks, std::vector<std::string>{ "A" });
  EXPECT_EQ(t.nodes[1].rocks, (std::vector<std::string>{ "B", "C" }));
  EXPECT_EQ(t.nodes[1].parent, 0);
  EXPECT_EQ(t.nodes[1].unconformity, 4);
  EXPECT_EQ(t.nodes[2].rocks, std::vector<std::string>{ "D" });
  EXPECT_EQ(t.nodes[2].parent, 1);
  EXPECT_EQ(t.nodes[2].unconformity, 7);
  // Of two as deep, the smaller label.
  SeriesRelations tie = relations(3);
  tie.rocks = { { 0 }, { 1 }, { 2 } };
  tie.overlies[2] = { 1, 0 };
  const SeriesTree u = buildSeriesTree(tie, Rocks);
  EXPECT_EQ(u.nodes[u.publicId.at(2)].parent, u.publicId.at(0));
}

TEST(SeriesTree, IdsGoRootsFirstThenBreadthFirst)
{
  // Two roots (labels 3 and 0, first rocks 1 and 0), children of label 0:
  // 1 (unconformity 9), 2 (unconformity 5), 4 (unconformity 5, later
  // first rock); a grandchild 5 under 2.
  SeriesRelations r = relations(6);
  r.rocks = { { 0 }, { 3 }, { 4 }, { 1 }, { 6 }, { 5 } };
  r.overlies[1] = { 0 };
  r.overlies[2] = { 0 };
  r.overlies[4] = { 0 };
  r.overlies[5] = { 2 };
  r.unconformity = { -1, 9, 5, -1, 5, 2 };
  const SeriesTree t = buildSeriesTree(r, Rocks);
  ASSERT_EQ(t.nodes.size(), 6u);
  // Roots by first rock: label 0 (rock 0), label 3 (rock 1); then 0's
  // children by (unconformity, first rock): 2, 4, 1; then 2's child 5.
  const std::vector<int> order = { 0, 3, 2, 4, 1, 5 };
  for (std::size_t id = 0; id < order.size(); ++id)
  {
    EXPECT_EQ(t.publicId.at(order[id]), static_cast<int>(id)) << "label " << order[id];
    EXPECT_EQ(t.nodes[id].id, static_cast<int>(id));
  }
  EXPECT_FALSE(t.nodes[1].parent);
  EXPECT_EQ(t.nodes[2].parent, 0);
  EXPECT_EQ(t.nodes[5].parent, 2);
}

TEST(SeriesTree, SeriesWithoutRocksAreLeftOut)
{
  SeriesRelations r = relations(3);
  r.rocks = { { 0 }, {}, { 1 } };
  r.overlies[2] = { 0 };
  const SeriesTree t = buildSeriesTree(r, Rocks);
  ASSERT_EQ(t.nodes.size(), 2u);
  EXPECT_EQ(t.publicId.count(1), 0u);
  EXPECT_EQ(t.nodes[1].rocks, std::vector<std::string>{ "B" });
  EXPECT_EQ(t.nodes[1].parent, 0);
}

TEST(SeriesTree, ACycleIsReportedAndBroken)
{
  SeriesRelations r = relations(2);
  r.rocks = { { 0 }, { 1 } };
  r.overlies[0] = { 1 };
  r.overlies[1] = { 0 };
  const SeriesTree t = buildSeriesTree(r, Rocks);
  ASSERT_EQ(t.errors.size(), 1u);
  EXPECT_NE(t.errors[0].find("contradictory unconformities"), std::string::npos);
  // Broken where it closes: 0 overlies 1, the root.
  ASSERT_EQ(t.nodes.size(), 2u);
  EXPECT_EQ(t.nodes[0].rocks, std::vector<std::string>{ "B" });
  EXPECT_FALSE(t.nodes[0].parent);
  EXPECT_EQ(t.nodes[1].rocks, std::vector<std::string>{ "A" });
  EXPECT_EQ(t.nodes[1].parent, 0);
}

TEST(SeriesTree, RelationsThatDoNotHoldTogetherAreRefused)
{
  SeriesRelations r = relations(2);
  r.rocks = { { 0 }, { 1 } };
  r.unconformity.pop_back();
  EXPECT_THROW(buildSeriesTree(r, Rocks), std::invalid_argument);
  r = relations(2);
  r.overlies[1] = { 2 };
  EXPECT_THROW(buildSeriesTree(r, Rocks), std::invalid_argument);
  r = relations(1);
  r.rocks[0] = { 7 };
  EXPECT_THROW(buildSeriesTree(r, Rocks), std::invalid_argument);
}
