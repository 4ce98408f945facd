// The names of csgTetrahedra's points (CsgPointNames.h): a set of up to
// three functions is one code in any order, and gives them back ascending;
// a piece's centre is named apart from every point on a function; one
// layer keeps each name once, numbered in the order first added, through
// the growth of its table.
#include "CsgPointNames.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>

using namespace geosketch;
using csg::None;

TEST(CsgPointNames, FunctionCodesDoNotDependOnTheOrder)
{
  const std::uint32_t f[3] = { 7, 2, 40 };
  std::array<std::uint32_t, 3> p = { 0, 1, 2 };
  std::set<std::uint64_t> codes;
  do
    codes.insert(csg::functionCode(f[p[0]], f[p[1]], f[p[2]]));
  while (std::next_permutation(p.begin(), p.end()));
  ASSERT_EQ(codes.size(), 1u);
  EXPECT_EQ(csg::functionsOf(*codes.begin()), (std::array<std::uint32_t, 3>{ 2, 7, 40 }));
  EXPECT_EQ(csg::functionCode(3, 5), csg::functionCode(5, 3));
  EXPECT_NE(csg::functionCode(3, 5), csg::functionCode(3));
  EXPECT_NE(csg::functionCode(3), csg::functionCode(None));
}

TEST(CsgPointNames, FunctionCodesGiveTheirFunctionsBack)
{
  EXPECT_EQ(csg::functionsOf(csg::functionCode(None)), (std::array<std::uint32_t, 3>{ None, None, None }));
  EXPECT_EQ(csg::functionsOf(csg::functionCode(9)), (std::array<std::uint32_t, 3>{ 9, None, None }));
  EXPECT_EQ(csg::functionsOf(csg::functionCode(9, 0)), (std::array<std::uint32_t, 3>{ 0, 9, None }));
  const std::uint32_t largest = static_cast<std::uint32_t>(csg::Pad - 1);
  EXPECT_EQ(csg::functionsOf(csg::functionCode(largest, 0, 1)), (std::array<std::uint32_t, 3>{ 0, 1, largest }));
  const std::uint64_t code = csg::functionCode(4, 11, 6);
  for (std::uint32_t f = 0; f < 16; ++f)
    EXPECT_EQ(csg::codeHas(code, f), f == 4 || f == 6 || f == 11) << f;
  EXPECT_FALSE(csg::codeHas(csg::functionCode(None), 0));
}

TEST(CsgPointNames, CentresAreNamedApart)
{
  // (As the general path names the centre of piece 3 of function 5, and of
  // a cap's piece 1.)
  const std::uint64_t centre = csg::CentreBit | (std::uint64_t(5) << 24) | 3;
  const std::uint64_t capCentre = csg::CentreBit | (csg::Pad << 24) | 1;
  EXPECT_FALSE(csg::codeHas(centre, 5)); // (its side of any function is computed, never taken as 0)
  EXPECT_EQ(csg::functionsOf(centre), (std::array<std::uint32_t, 3>{ 5, None, None }));
  EXPECT_EQ(csg::functionsOf(capCentre), (std::array<std::uint32_t, 3>{ None, None, None }));
  EXPECT_NE(centre, csg::functionCode(5));
}

TEST(CsgPointNames, ALayerKeepsEachNameOnceInTheOrderMade)
{
  csg::LayerOutput layer;
  EXPECT_EQ(layer.find({ 1, 2 }), csg::LayerOutput::Empty);
  std::mt19937_64 random(5);
  std::vector<csg::Key> keys;
  std::set<std::pair<std::uint64_t, std::uint64_t>> seen;
  while (keys.size() < 5000) // (the table grows from 64 slots many times)
  {
    const csg::Key key{ random() % 4096, csg::functionCode(static_cast<std::uint32_t>(random() % 8)) };
    if (seen.insert({ key.simplex, key.functions }).second)
      keys.push_back(key);
  }
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    ASSERT_EQ(layer.add(keys[i], Point3(double(i), 0, 0)), i);
    // Named again (from another tetrahedron): the same point, its place kept.
    ASSERT_EQ(layer.add(keys[i / 2], Point3(-1, -1, -1)), i / 2);
  }
  ASSERT_EQ(layer.keys.size(), keys.size());
  ASSERT_EQ(layer.points.size(), keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    EXPECT_EQ(layer.find(keys[i]), i);
    EXPECT_TRUE(layer.keys[i] == keys[i]);
    EXPECT_EQ(layer.points[i], Point3(double(i), 0, 0));
  }
  EXPECT_EQ(layer.find({ 4096, csg::functionCode(0) }), csg::LayerOutput::Empty);
  // A vertex is added by its name and place.
  csg::Vertex v;
  v.key = { 9999, csg::functionCode(1, 2, 3) };
  v.x = Point3(1, 2, 3);
  EXPECT_EQ(layer.add(v), keys.size());
  EXPECT_EQ(layer.points.back(), v.x);
}
