// The symbol recognizer (SymbolRecognizer.h): its features, the canonical
// drawings recognized as themselves with what they yield, and both
// recognizers measured on a generated corpus of hand-drawn-like symbols and
// scribbles (SymbolCorpus.h) from a seed that no tuning used.
#include "SymbolEvaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>

using namespace geosketch;

namespace
{
std::vector<Polyline2> placed(const std::vector<Polyline2>& strokes, double angle, double scale, const Point2& shift)
{
  const Eigen::Rotation2Dd r(angle);
  std::vector<Polyline2> out;
  for (const Polyline2& s : strokes)
  {
    Polyline2 p;
    for (const Point2& x : s)
      p.push_back(shift + scale * (r * x));
    out.push_back(p);
  }
  return out;
}
}

TEST(SymbolFeatures, AlignToTheStrikeLineWithItsRatioAndProfile)
{
  const SymbolFeatures f = symbolFeatures(symbolFixedPart(StructureType::DipStrike), nullptr);
  EXPECT_NEAR(std::abs(f.axis.x()), 1.0, 1e-9); // along the strike line
  EXPECT_NEAR(f.ratio, 3.0, 1e-6);              // L by L/3
  EXPECT_FALSE(f.hasBase);
  // The strike line crosses every vertical line once; the tick, on the
  // middle line's ink, crosses none of them (it is vertical).
  for (std::size_t b = 0; b < f.profile.size(); ++b)
    EXPECT_EQ(f.profile[b], 1.0) << "bin " << b;
}

TEST(SymbolFeatures, DoNotChangeWithPlaceRotationAndSize)
{
  const auto strokes = symbolFixedPart(StructureType::NormalFault);
  const SymbolFeatures a = symbolFeatures(strokes, nullptr);
  const SymbolFeatures b = symbolFeatures(placed(strokes, 1.1, 73.0, Point2(400, -250)), nullptr);
  EXPECT_NEAR(a.ratio, b.ratio, 1e-6 * a.ratio);
  double differences = 0;
  for (std::size_t k = 0; k < a.profile.size(); ++k)
    differences += std::abs(a.profile[k] - b.profile[k]);
  EXPECT_LE(differences, 2.0); // (a line's crossing may fall on either side of a bin's line by rounding)
  EXPECT_NEAR(b.scale / a.scale, 73.0, 1e-6 * 73.0);
}

TEST(SymbolFeatures, CountTheCrossingsWithTheBaseStroke)
{
  const Polyline2 base = symbolBaseStroke(StructureType::Anticline);
  const SymbolFeatures across = symbolFeatures(symbolFixedPart(StructureType::Anticline), &base);
  EXPECT_TRUE(across.hasBase);
  EXPECT_EQ(across.crossingCount, 1); // the shaft, at the trace
  EXPECT_NEAR(across.crossings.norm(), 0.0, 1e-9);
  SymbolStyle halves;
  halves.splitShaft = true;
  const SymbolFeatures apart = symbolFeatures(symbolFixedPart(StructureType::Syncline, halves), &base);
  EXPECT_EQ(apart.crossingCount, 0); // the arrows stop short of the trace
}

TEST(SymbolFeatures, RefuseAFixedPartWithNoLength)
{
  EXPECT_THROW(symbolFeatures({}, nullptr), std::invalid_argument);
  EXPECT_THROW(symbolFeatures({ { Point2(1, 1), Point2(1, 1) } }, nullptr), std::invalid_argument);
}

TEST(SymbolRecognizer, KnowsEachCanonicalDrawing)
{
  for (const SymbolRecognizer* recognizer : { &SymbolRecognizer::paper(), &SymbolRecognizer::standard() })
    for (StructureType type : corpus::allTypes())
    {
      const Polyline2 base = symbolBaseStroke(type);
      const RecognizedSymbol r = recognizer->recognize(symbolFixedPart(type), base.empty() ? nullptr : &base);
      EXPECT_TRUE(r.recognized) << structureTypeName(type);
      EXPECT_EQ(r.type, type) << structureTypeName(type) << " read as " << structureTypeName(r.type);
    }
}

TEST(SymbolRecognizer, ReadsTheDipDirectionAndWhereTheSymbolStands)
{
  // The tick (local +y) turned 60 degrees clockwise: dip direction 60.
  const double angle = -60.0 * corpus::Pi / 180.0;
  const auto strokes = placed(symbolFixedPart(StructureType::DipStrike), angle, 40.0, Point2(300, 500));
  const RecognizedSymbol r = SymbolRecognizer::standard().recognize(strokes, nullptr);
  ASSERT_TRUE(r.recognized);
  ASSERT_EQ(r.type, StructureType::DipStrike);
  EXPECT_NEAR(r.dipDirection, 60.0, 1e-6);
  EXPECT_NEAR((r.at - Point2(300, 500)).norm(), 0.0, 1e-6 * 40.0);
}

TEST(SymbolRecognizer, PutsTheHangingWallOnTheSideOfTheBallOrTheTeeth)
{
  for (StructureType type : { StructureType::NormalFault, StructureType::ReverseFault })
  {
    const auto fixed = symbolFixedPart(type); // on local +y
    Polyline2 base = symbolBaseStroke(type);  // drawn toward +x: +y is its left
    RecognizedSymbol r = SymbolRecognizer::standard().recognize(fixed, &base);
    ASSERT_EQ(r.type, type);
    EXPECT_EQ(r.hangingWall, Side::Left);
    EXPECT_EQ(r.trace, base);
    std::reverse(base.begin(), base.end());
    r = SymbolRecognizer::standard().recognize(fixed, &base);
    EXPECT_EQ(r.hangingWall, Side::Right);
  }
}

// The figures the specification asks for, on a corpus no tuning saw (the
// recognizer was tuned on seeds 1 and 2): at least 98% of the types right,
// dip directions within 10 degrees and the right hanging wall for at least
// 97%, few scribbles taken for a symbol, and never worse than the paper's
// recognizer on the same strokes.
TEST(SymbolRecognizer, MeetsItsFiguresOnAnUnseenCorpus)
{
  constexpr unsigned Seed = 20261224;
  const corpus::Evaluation paper = corpus::evaluate(SymbolRecognizer::paper(), Seed, 100, 200);
  const corpus::Evaluation standard = corpus::evaluate(SymbolRecognizer::standard(), Seed, 100, 200);
  corpus::printEvaluation(std::cout, "paper's recognizer", paper);
  corpus::printEvaluation(std::cout, "GeoSketch's recognizer", standard);
  EXPECT_GE(standard.accuracy(), 0.98);
  EXPECT_GE(standard.dipShare(), 0.97);
  EXPECT_GE(standard.hangingWallShare(), 0.97);
  EXPECT_LE(standard.falsePositives(), 0.05);
  EXPECT_GE(standard.accuracy(), paper.accuracy());
  EXPECT_LE(standard.falsePositives(), paper.falsePositives());
}

// A typed structure drawn as its symbol (what an application draws for a
// recognized one) is recognized back as the same structure.
TEST(SymbolRecognizer, ReadsBackTheSymbolOfATypedStructure)
{
  Structure dip;
  dip.type = StructureType::DipStrike;
  dip.at = Point2(250, 400);
  dip.dipDirection = 135;
  Structure fault;
  fault.type = StructureType::NormalFault;
  fault.trace = { Point2(100, 100), Point2(400, 300), Point2(700, 350) };
  fault.hangingWall = Side::Right;
  Structure fold = fault;
  fold.type = StructureType::Syncline;
  Structure dome;
  dome.type = StructureType::Dome;
  dome.at = Point2(500, 500);
  for (const Structure& st : { dip, fault, fold, dome })
  {
    const SymbolStrokes drawn = symbolStrokes(st, 60.0);
    const RecognizedSymbol r = SymbolRecognizer::standard().recognize(drawn.fixedPart, drawn.base.empty() ? nullptr : &drawn.base);
    ASSERT_TRUE(r.recognized) << structureTypeName(st.type);
    EXPECT_EQ(r.type, st.type);
    if (st.type == StructureType::DipStrike)
    {
      EXPECT_NEAR(r.dipDirection, 135.0, 1e-6);
      EXPECT_NEAR((r.at - st.at).norm(), 0.0, 1e-6);
    }
    if (isFault(st.type))
      EXPECT_EQ(r.hangingWall, Side::Right);
    if (symbolHasBaseStroke(st.type))
      EXPECT_EQ(r.trace, st.trace);
    if (st.type == StructureType::Dome)
      EXPECT_NEAR((r.at - st.at).norm(), 0.0, 1e-6 * 60.0);
  }
}
