// Symbol groups read into what they yield (SymbolInterpretation.h), and
// recognized symbols in the map's interpretation and model like the
// structures they stand for.
#include "MapDocumentIO.h"
#include "MapInterpretation.h"
#include "MapInterpreter.h"
#include "SymbolInterpretation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

using namespace geosketch;

namespace
{
/// A document's strokes with a structure drawn as its symbol (and, when
/// given, angle strokes after it).
void drawSymbol(std::vector<Stroke>& strokes, const Structure& st, double size, const std::vector<Polyline2>& angle = {})
{
  const SymbolStrokes drawn = symbolStrokes(st, size);
  // (Each symbol its own group, as the pen's pauses would make it.)
  long long group = 0;
  for (const Stroke& s : strokes)
    if (s.group)
      group = std::max(group, *s.group + 1);
  for (const Polyline2& p : drawn.fixedPart)
  {
    Stroke s;
    s.pen = Pen::Symbol;
    s.points = p;
    s.group = group;
    strokes.push_back(s);
  }
  if (!drawn.base.empty())
  {
    Stroke s;
    s.pen = Pen::Base;
    s.points = drawn.base;
    s.group = group;
    strokes.push_back(s);
  }
  for (const Polyline2& p : angle)
  {
    Stroke s;
    s.pen = Pen::Angle;
    s.points = p;
    strokes.push_back(s);
  }
}

AngleReading reads(std::optional<int> value, const std::string& problem = "")
{
  AngleReading r;
  r.value = value;
  r.problem = problem;
  r.text = value ? std::to_string(*value) : "";
  return r;
}

Structure dipStrike()
{
  Structure st;
  st.type = StructureType::DipStrike;
  st.at = Point2(300, 600);
  st.dipDirection = 200;
  return st;
}

MapFrame frame()
{
  MapFrame f;
  f.bounds = { 0, 0, 1000, 1000 };
  f.top = 0;
  f.bottom = -400;
  return f;
}

const std::vector<Polyline2> someAngle = { { Point2(0, 0), Point2(1, 3) }, { Point2(2, 0), Point2(3, 3) } };
}

TEST(SymbolInterpretation, YieldsAFoldWithItsTraceAndNoDip)
{
  Structure fold;
  fold.type = StructureType::Anticline;
  fold.trace = { Point2(500, 0), Point2(520, 500), Point2(500, 1000) };
  std::vector<Stroke> strokes;
  drawSymbol(strokes, fold, 80);
  const auto groups = groupSymbolStrokes(strokes);
  ASSERT_EQ(groups.size(), 1u);
  int asked = 0;
  const InterpretedSymbol read = interpretSymbolGroup(strokes, groups[0], frame(), [&](const std::vector<Polyline2>&) { ++asked; return reads(1); });
  ASSERT_TRUE(read.structure);
  EXPECT_EQ(read.structure->type, StructureType::Anticline);
  EXPECT_EQ(read.structure->trace, fold.trace); // (a clean trace kept as it is)
  EXPECT_EQ(asked, 0); // (a fold needs no dip)
  EXPECT_FALSE(read.angle);
  EXPECT_TRUE(read.warnings.empty());

  // Angle strokes after it are not its dip: said so.
  strokes.clear();
  drawSymbol(strokes, fold, 80, someAngle);
  const InterpretedSymbol withAngle =
    interpretSymbolGroup(strokes, groupSymbolStrokes(strokes)[0], frame(), [&](const std::vector<Polyline2>&) { ++asked; return reads(1); });
  EXPECT_TRUE(withAngle.structure);
  EXPECT_EQ(asked, 0);
  ASSERT_EQ(withAngle.warnings.size(), 1u);
  EXPECT_NE(withAngle.warnings[0].find("needs no dip"), std::string::npos) << withAngle.warnings[0];
}

TEST(SymbolInterpretation, TakesTheDipFromTheAngleStrokes)
{
  std::vector<Stroke> strokes;
  drawSymbol(strokes, dipStrike(), 40, someAngle);
  const auto groups = groupSymbolStrokes(strokes);
  ASSERT_EQ(groups.size(), 1u);
  ASSERT_EQ(groups[0].angleStrokes.size(), 2u);
  std::size_t given = 0;
  const InterpretedSymbol read = interpretSymbolGroup(strokes, groups[0], frame(),
    [&](const std::vector<Polyline2>& angle)
    {
      given = angle.size();
      return reads(35);
    });
  EXPECT_EQ(given, 2u);
  ASSERT_TRUE(read.structure);
  EXPECT_EQ(read.structure->dip, 35.0);
  EXPECT_NEAR(read.structure->dipDirection, 200.0, 1e-6);
  EXPECT_NEAR((read.structure->at - Point2(300, 600)).norm(), 0.0, 1e-6);
}

TEST(SymbolInterpretation, ReportsAMissingOrUnreadableDipAndYieldsNothing)
{
  std::vector<Stroke> strokes;
  drawSymbol(strokes, dipStrike(), 40);
  auto groups = groupSymbolStrokes(strokes);
  InterpretedSymbol read = interpretSymbolGroup(strokes, groups[0], frame(), [](const std::vector<Polyline2>&) { return reads(40); });
  EXPECT_TRUE(read.recognition.recognized);
  EXPECT_FALSE(read.structure);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_NE(read.warnings[0].find("dip missing"), std::string::npos) << read.warnings[0];

  strokes.clear();
  drawSymbol(strokes, dipStrike(), 40, someAngle);
  groups = groupSymbolStrokes(strokes);
  read = interpretSymbolGroup(strokes, groups[0], frame(), [](const std::vector<Polyline2>&) { return reads(std::nullopt, "95 is outside 0-90"); });
  EXPECT_FALSE(read.structure);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_NE(read.warnings[0].find("95 is outside 0-90"), std::string::npos) << read.warnings[0];

  read = interpretSymbolGroup(strokes, groups[0], frame(),
    [](const std::vector<Polyline2>&) -> AngleReading { throw std::runtime_error("no digits.traineddata in /nowhere"); });
  EXPECT_FALSE(read.structure);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_NE(read.warnings[0].find("/nowhere"), std::string::npos) << read.warnings[0];
}

TEST(SymbolInterpretation, LeavesAScribbleUnrecognized)
{
  std::vector<Stroke> strokes(1);
  strokes[0].pen = Pen::Symbol;
  strokes[0].points = { Point2(0, 0), Point2(50, 80), Point2(10, 20), Point2(90, 15), Point2(40, 100), Point2(60, -10) };
  const auto groups = groupSymbolStrokes(strokes);
  const InterpretedSymbol read = interpretSymbolGroup(strokes, groups[0], frame(), [](const std::vector<Polyline2>&) { return reads(10); });
  EXPECT_FALSE(read.recognition.recognized);
  EXPECT_FALSE(read.structure);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_NE(read.warnings[0].find("not recognized"), std::string::npos);
}

// The bundled fold and dome maps with their structures drawn as symbols:
// the same series, rocks and age order as with the structures typed.
TEST(SymbolInterpretation, DrawnFoldsAndDomesOrderTheRocksAsTypedOnes)
{
  for (const char* name : { "fig09-anticline", "fig09-syncline", "fig09-dome", "fig09-basin", "fig13-plunging-v" })
  {
    const MapDocument typed = readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/" + name + ".json");
    MapDocument drawn = typed;
    drawn.structures.clear();
    for (const Structure& st : typed.structures)
      drawSymbol(drawn.strokes, st, 80);
    const MapInterpretation a = interpretMap(typed), b = interpretMap(drawn);
    EXPECT_TRUE(b.unrecognized.empty()) << name;
    ASSERT_EQ(b.symbols.size(), typed.structures.size()) << name;
    ASSERT_EQ(b.structures.size(), typed.structures.size()) << name;
    for (std::size_t k = 0; k < typed.structures.size(); ++k)
    {
      EXPECT_EQ(b.structures[k].type, typed.structures[k].type) << name;
      EXPECT_FALSE(b.symbols[k].strokes.empty()) << name;
    }
    ASSERT_EQ(a.series.size(), b.series.size()) << name;
    for (std::size_t s = 0; s < a.series.size(); ++s)
    {
      EXPECT_EQ(a.series[s].rocks, b.series[s].rocks) << name;
      EXPECT_EQ(a.series[s].ordered, b.series[s].ordered) << name;
    }
  }
}

// An interpreter reads a group once: interpreting again after a contact is
// added reads no symbol again.
TEST(SymbolInterpretation, AnInterpreterReadsAGroupOnce)
{
  MapDocument doc = readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig09-dome.json");
  const std::vector<Structure> typed = doc.structures;
  doc.structures.clear();
  for (const Structure& st : typed)
    drawSymbol(doc.strokes, st, 80);
  MapInterpreter interpreter;
  interpreter.interpret(doc);
  EXPECT_EQ(interpreter.lastInterpretation().symbolsRead, 1u);
  Stroke cut;
  cut.pen = Pen::Cut;
  cut.points = { Point2(0, 500), Point2(1000, 500) };
  doc.strokes.push_back(cut);
  const MapInterpretation again = interpreter.interpret(doc);
  EXPECT_EQ(interpreter.lastInterpretation().symbolsRead, 0u);
  EXPECT_EQ(interpreter.lastInterpretation().symbolsKept, 1u);
  EXPECT_EQ(again.structures.size(), 1u);
}

// Strokes too large to measure are reported, not thrown: the interpretation
// of a map never throws for what a pen drew.
TEST(SymbolInterpretation, StrokesTooLargeToMeasureAreReported)
{
  std::vector<Stroke> strokes(1);
  strokes[0].pen = Pen::Symbol;
  strokes[0].points = { Point2(-1e308, 0), Point2(1e308, 0), Point2(1e308, 1e308) };
  const auto groups = groupSymbolStrokes(strokes);
  ASSERT_EQ(groups.size(), 1u);
  InterpretedSymbol read;
  ASSERT_NO_THROW(read = interpretSymbolGroup(strokes, groups[0], frame(), [](const std::vector<Polyline2>&) { return reads(10); }));
  EXPECT_FALSE(read.recognition.recognized);
  EXPECT_FALSE(read.structure);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_NE(read.warnings[0].find("cannot be recognized"), std::string::npos) << read.warnings[0];
}
