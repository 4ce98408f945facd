// Reading other modellers' tables: CSV dialects, orientations as GemPy
// computes them, fault planes to traces, and the errors that name the file
// and the line.
#include "CsvTable.h"
#include "DocumentError.h"
#include "GempyImport.h"
#include "ImportGeometry.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace geosketch;

TEST(CsvTable, CommasSemicolonsQuotesAndIndexColumns)
{
  const CsvTable a = CsvTable::parse(",X,Y,Z,formation\r\n0,1,2,3,\"rock, one\"\n\n1,4,5,6,rock2\n", "a.csv");
  ASSERT_EQ(a.rows(), 2u);
  EXPECT_EQ(a.text(0, a.column({ "surface", "formation" })), "rock, one");
  EXPECT_DOUBLE_EQ(a.number(1, a.requireColumn({ "z" })), 6.0); // case-insensitive fallback
  const CsvTable b = CsvTable::parse("X;Y;Z;Strati\n1.5;2;3;0\n", "b.csv");
  EXPECT_DOUBLE_EQ(b.number(0, b.requireColumn({ "X" })), 1.5);
}

TEST(CsvTable, ErrorsNameFileLineAndColumn)
{
  const CsvTable t = CsvTable::parse("X,Y\n1,2\n3,x\n", "t.csv");
  try
  {
    t.number(1, 1);
    FAIL();
  }
  catch (const DocumentError& e)
  {
    EXPECT_EQ(e.file(), "t.csv");
    EXPECT_EQ(e.pointer(), "line 3, column \"Y\"");
  }
  EXPECT_THROW(CsvTable::parse("X,Y\n1,2,3\n", "u.csv"), DocumentError);
  EXPECT_THROW(CsvTable::parse("", "v.csv"), DocumentError);
  EXPECT_THROW(t.requireColumn({ "Z" }), DocumentError);
  EXPECT_THROW(CsvTable::read("/nonexistent/w.csv"), DocumentError);
}

TEST(ImportGeometry, GempyPolesAndDips)
{
  double dip = 0, dd = 0;
  dipOfNormal(gempyPole(90, 315, 1), dip, dd); // model 6: 45 degrees toward the west
  EXPECT_NEAR(dip, 45, 1e-9);
  EXPECT_NEAR(dd, 270, 1e-9);
  dipOfNormal(gempyPole(90, 185.73, 1), dip, dd); // model 3: an overturned limb
  EXPECT_NEAR(dip, 174.27, 1e-9);
  EXPECT_NEAR(dd, 270, 1e-9);
  dipOfNormal(gempyPole(30, 20, -1), dip, dd); // polarity -1: the normal points down
  EXPECT_NEAR(dip, 160, 1e-9);
  EXPECT_NEAR(dd, 210, 1e-9);
  EXPECT_THROW(dipOfNormal(Eigen::Vector3d::Zero(), dip, dd), std::invalid_argument);
}

TEST(ImportGeometry, FaultPlaneToTrace)
{
  MapFrame map;
  map.bounds = { 0, 0, 1000, 1000 };
  map.top = 1000;
  map.bottom = 0;
  // Through (500, 500, 500), dipping 60 toward the east.
  const Eigen::Vector3d n(std::sin(M_PI / 3), 0, std::cos(M_PI / 3));
  const Structure s = faultFromPlane(Point3(500, 500, 500), -n, map);
  EXPECT_EQ(s.type, StructureType::NormalFault);
  EXPECT_NEAR(s.dip, 60, 1e-9);
  EXPECT_EQ(s.hangingWall, Side::Right);
  ASSERT_EQ(s.trace.size(), 2u);
  // At the top, 500 / tan 60 west of the centre, drawn south to north (dip to the right).
  for (const auto& p : s.trace)
    EXPECT_NEAR(p.x(), 500 - 500 / std::tan(M_PI / 3), 1e-9);
  EXPECT_LT(s.trace[0].y(), s.trace[1].y());
  EXPECT_NEAR(s.trace[0].y(), 0, 1e-9);
  EXPECT_NEAR(s.trace[1].y(), 1000, 1e-9);
  EXPECT_THROW(faultFromPlane(Point3(500, 500, 500), Eigen::Vector3d::UnitZ(), map), std::invalid_argument);
  Point3 c;
  Eigen::Vector3d m;
  EXPECT_TRUE(fitPlane({ Point3(0, 0, 0), Point3(1, 0, 1), Point3(0, 1, 0), Point3(1, 1, 1) }, c, m));
  EXPECT_NEAR(std::abs(m.dot(Eigen::Vector3d(1, 0, -1).normalized())), 1, 1e-12);
  EXPECT_FALSE(fitPlane({ Point3(0, 0, 0), Point3(1, 1, 1), Point3(2, 2, 2) }, c, m));
}

TEST(GempyImport, ColumnOption)
{
  const auto s = parseColumnOption("rock1, rock2/rock3");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0], (std::vector<std::string>{ "rock1", "rock2" }));
  EXPECT_EQ(s[1], (std::vector<std::string>{ "rock3" }));
  EXPECT_THROW(parseColumnOption("a,a"), std::invalid_argument);
  EXPECT_THROW(parseColumnOption("a//b"), std::invalid_argument);
  EXPECT_THROW(parseColumnOption(""), std::invalid_argument);
}
