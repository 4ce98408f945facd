// SketchSession: a map sketched a change at a time (strokes and structures
// added, removed, replaced, undone and redone) is, after every change,
// exactly what a build of its document gives: the interpretation, the
// model and the rock solids. Each change says what it did.
#include "SessionProbes.h"
#include "SketchSession.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace geosketch;
using namespace geosketch::testing;

namespace
{
constexpr int N = 20;

SketchSessionOptions withSolids()
{
  SketchSessionOptions o;
  o.solids = std::array<int, 3>{ N, N, N / 2 };
  return o;
}

/// The session is what a build of its document gives.
::testing::AssertionResult asBuilt(const SketchSession& session)
{
  const MapDocument& doc = session.document();
  const MapInterpretation in = interpretMap(doc);
  if (auto r = sameInterpretation(session.interpretation(), in); !r)
    return r;
  const GeologicModel model = GeologicModel::build(doc, in);
  if (auto r = sameModel(session.model(), model); !r)
    return r;
  RockSolidsOptions options;
  options.nx = options.ny = N;
  options.nz = N / 2;
  return sameSolids(session.solids(), rockSolids(model, options));
}

MapDocument withoutStrokes(MapDocument doc)
{
  doc.strokes.clear();
  return doc;
}

Stroke contact(const std::string& rock, std::vector<Point2> points)
{
  Stroke s;
  s.pen = Pen::Contact;
  s.rock = rock;
  s.points = std::move(points);
  return s;
}
}

TEST(SketchSession, StrokesFedOneAtATimeGiveWhatABuildGives)
{
  for (const std::string& name : bundledMaps())
  {
    const MapDocument doc = bundledMap(name);
    SketchSession session(withoutStrokes(doc), withSolids());
    EXPECT_FALSE(session.canUndo());
    for (std::size_t i = 0; i < doc.strokes.size(); ++i)
    {
      const SketchChange change = session.addStroke(doc.strokes[i]);
      EXPECT_EQ(change.index, static_cast<int>(i));
      EXPECT_EQ(change.contactsInserted, doc.strokes[i].pen == Pen::Contact ? 1u : 0u) << name;
      EXPECT_TRUE(change.accepted) << name << " stroke " << i << ": " << change.rule;
      EXPECT_GT(change.milliseconds, 0.0);
      // Every rock with a solid is either rebuilt or kept.
      EXPECT_EQ(change.rocksRebuilt.size() + change.rocksKept.size(), session.solids().size()) << name;
    }
    EXPECT_TRUE(asBuilt(session)) << name;
  }
}

TEST(SketchSession, UndoAndRedoWalkTheHistory)
{
  const MapDocument doc = bundledMap("fig14-complex");
  const MapDocument start = withoutStrokes(doc);
  SketchSession session(start, withSolids());
  for (const Stroke& s : doc.strokes)
    session.addStroke(s);
  const SharedRockSolids final = session.solids();
  int undone = 0;
  while (session.canUndo())
  {
    const SketchChange change = session.undo();
    EXPECT_TRUE(change.undo);
    ++undone;
    EXPECT_EQ(session.document().strokes.size(), doc.strokes.size() - static_cast<std::size_t>(undone));
    if (undone == 3)
      EXPECT_TRUE(asBuilt(session)) << "three strokes undone";
  }
  EXPECT_EQ(undone, static_cast<int>(doc.strokes.size()));
  EXPECT_TRUE(asBuilt(session)) << "back at the start";
  EXPECT_THROW(session.undo(), std::logic_error);
  while (session.canRedo())
    EXPECT_TRUE(session.redo().redo);
  EXPECT_THROW(session.redo(), std::logic_error);
  EXPECT_TRUE(sameSolids(session.solids(), final));
  EXPECT_TRUE(asBuilt(session));
  // A change after an undo drops what could have been redone.
  session.undo();
  session.undo();
  EXPECT_TRUE(session.canRedo());
  session.addStroke(doc.strokes.back());
  EXPECT_FALSE(session.canRedo());
  EXPECT_TRUE(asBuilt(session));
}

TEST(SketchSession, StrokesRemovedReplacedAndInsertedAnywhere)
{
  const MapDocument doc = bundledMap("fig14-complex");
  SketchSession session(doc, withSolids());
  EXPECT_TRUE(asBuilt(session));
  // Remove a contact in the middle.
  SketchChange removed = session.removeStroke(3);
  EXPECT_EQ(removed.kind, SketchChange::Kind::RemoveStroke);
  EXPECT_EQ(session.document().strokes.size(), doc.strokes.size() - 1);
  EXPECT_TRUE(asBuilt(session));
  // Put it back in its place.
  session.insertStroke(3, doc.strokes[3]);
  EXPECT_TRUE(sameSolids(session.solids(), SketchSession(doc, withSolids()).solids()));
  // Replace one: a point moved.
  Stroke moved = doc.strokes[5];
  moved.points[1] += Point2(10, 5);
  const SketchChange replaced = session.replaceStroke(5, moved);
  EXPECT_EQ(replaced.kind, SketchChange::Kind::ReplaceStroke);
  EXPECT_EQ(replaced.contactsInserted, 5u) << "the contacts from stroke 5 on";
  EXPECT_TRUE(asBuilt(session));
  session.undo();
  EXPECT_TRUE(sameSolids(session.solids(), SketchSession(doc, withSolids()).solids()));
  EXPECT_THROW(session.removeStroke(99), std::out_of_range);
  EXPECT_THROW(session.insertStroke(-1, moved), std::out_of_range);
  EXPECT_THROW(session.replaceStroke(static_cast<int>(doc.strokes.size()), moved), std::out_of_range);
}

TEST(SketchSession, ARejectedStrokeSaysItsRuleAndChangesNothing)
{
  const MapDocument doc = bundledMap("fig10-normal-fault");
  SketchSession session(doc, withSolids());
  const SharedRockSolids before = session.solids();
  // A contact that crosses itself.
  const SketchChange change =
    session.addStroke(contact("Chalk", { Point2(100, 100), Point2(300, 300), Point2(300, 100), Point2(100, 300) }));
  EXPECT_FALSE(change.accepted);
  EXPECT_EQ(change.rule, "self-intersection");
  EXPECT_FALSE(change.message.empty());
  EXPECT_TRUE(change.rocksRebuilt.empty());
  EXPECT_TRUE(change.seriesSolved.empty());
  EXPECT_TRUE(sameSolids(session.solids(), before));
  EXPECT_EQ(session.document().strokes.size(), doc.strokes.size() + 1) << "kept in the document, as a build rejects it";
  EXPECT_TRUE(asBuilt(session));
}

TEST(SketchSession, StructuresAddedRemovedAndReplaced)
{
  const MapDocument doc = bundledMap("fig14-complex");
  SketchSession session(doc, withSolids());
  // The normal fault (the youngest structure) removed: the reverse fault,
  // restored through it until now, is solved again, and every rock meshed
  // again.
  const SketchChange removed = session.removeStructure(7);
  EXPECT_EQ(removed.faultsSolved, std::vector<int>{ 6 });
  EXPECT_TRUE(removed.rocksKept.empty());
  EXPECT_EQ(removed.kind, SketchChange::Kind::RemoveStructure);
  EXPECT_EQ(session.document().structures.size(), doc.structures.size() - 1);
  EXPECT_TRUE(asBuilt(session));
  session.undo();
  EXPECT_TRUE(asBuilt(session));
  // A dip changed.
  Structure steeper = doc.structures[0];
  steeper.dip += 10;
  const SketchChange replaced = session.replaceStructure(0, steeper);
  EXPECT_EQ(replaced.seriesSolved.size(), 1u);
  EXPECT_TRUE(asBuilt(session));
  // A dip-strike added.
  Structure added;
  added.type = StructureType::DipStrike;
  added.at = Point2(150, 150);
  added.dip = 25;
  added.dipDirection = 45;
  const SketchChange plus = session.addStructure(added);
  EXPECT_EQ(plus.index, static_cast<int>(doc.structures.size()));
  EXPECT_TRUE(asBuilt(session));
  EXPECT_THROW(session.removeStructure(42), std::out_of_range);
}

TEST(SketchSession, WithoutSolidsItKeepsTheModel)
{
  const MapDocument doc = bundledMap("fig11-unconformity-step3");
  SketchSession session(withoutStrokes(doc));
  for (const Stroke& s : doc.strokes)
  {
    const SketchChange change = session.addStroke(s);
    EXPECT_TRUE(change.rocksRebuilt.empty() && change.rocksKept.empty());
  }
  EXPECT_TRUE(session.solids().empty());
  EXPECT_TRUE(sameModel(session.model(), GeologicModel::build(doc, interpretMap(doc))));
  session.setSolidsResolution(std::array<int, 3>{ N, N, N / 2 });
  EXPECT_TRUE(asBuilt(session));
  EXPECT_THROW(session.setSolidsResolution(std::array<int, 3>{ 1, N, N }), std::invalid_argument);
}

// A change that cannot be made (here a grid too large for the machine's
// memory, refused before any work) throws and leaves the session as it
// was: the same solids at the same resolution, the history as it was, what
// could be redone still so; the session goes on from there.
TEST(SketchSession, AChangeThatThrowsLeavesTheSessionAsItWas)
{
  const MapDocument doc = bundledMap("fig11-unconformity-step3");
  SketchSession session(withoutStrokes(doc), withSolids());
  for (std::size_t i = 0; i + 1 < doc.strokes.size(); ++i)
    session.addStroke(doc.strokes[i]);
  session.undo();
  ASSERT_TRUE(session.canRedo());
  const SharedRockSolids before = session.solids();
  const std::size_t strokes = session.document().strokes.size();
  EXPECT_THROW(session.setSolidsResolution(std::array<int, 3>{ 4000, 4000, 400 }), std::length_error);
  EXPECT_EQ(session.solids().size(), before.size());
  for (std::size_t k = 0; k < before.size(); ++k)
    EXPECT_EQ(session.solids()[k].get(), before[k].get()); // (the very same solids)
  EXPECT_EQ(session.document().strokes.size(), strokes);
  EXPECT_TRUE(session.canRedo());
  EXPECT_TRUE(asBuilt(session)); // (at the resolution it had)
  session.redo();
  session.addStroke(doc.strokes.back());
  EXPECT_TRUE(asBuilt(session));
}

// A symbol drawn stroke by stroke is read as its strokes come (a group whose
// strokes did not change is not read again), and once whole it orders the
// rocks and enters the model as the typed structure does; undoing its last
// stroke takes it away again.
TEST(SketchSession, ASymbolDrawnStrokeByStrokeIsReadAsItComes)
{
  const MapDocument typed = bundledMap("fig09-dome");
  MapDocument start = typed;
  start.structures.clear();
  SketchSession session(start, withSolids());
  EXPECT_FALSE(session.interpretation().series.front().ordered);
  const SymbolStrokes drawn = symbolStrokes(typed.structures.front(), 80.0);
  for (std::size_t k = 0; k < drawn.fixedPart.size(); ++k)
  {
    Stroke s;
    s.pen = Pen::Symbol;
    s.points = drawn.fixedPart[k];
    session.addStroke(s);
  }
  const MapInterpretation& in = session.interpretation();
  ASSERT_EQ(in.symbols.size(), 1u);
  EXPECT_EQ(in.symbols[0].structure.type, StructureType::Dome);
  EXPECT_EQ(in.symbols[0].strokes.size(), drawn.fixedPart.size());
  EXPECT_TRUE(in.unrecognized.empty());
  const MapInterpretation asTyped = interpretMap(typed);
  ASSERT_EQ(in.series.size(), asTyped.series.size());
  for (std::size_t s = 0; s < in.series.size(); ++s)
  {
    EXPECT_EQ(in.series[s].rocks, asTyped.series[s].rocks);
    EXPECT_EQ(in.series[s].ordered, asTyped.series[s].ordered);
  }
  EXPECT_TRUE(asBuilt(session));
  // (Undone: the group without its last stroke, read again, as a build of
  // that document reads it.)
  session.undo();
  EXPECT_EQ(session.document().strokes.size(), typed.strokes.size() + drawn.fixedPart.size() - 1);
  EXPECT_TRUE(asBuilt(session));
}

TEST(SketchSession, AColumnOrdersASeriesAndOneTheSketchDisagreesWithIsRefused)
{
  // Three rocks in bands, no structure: the sketch leaves their order open.
  MapDocument doc;
  doc.map.bounds = Box2{ 0, 0, 1000, 1000 };
  doc.map.bottom = -400;
  doc.map.baseRock = "A";
  SketchSession session(doc, withSolids());
  session.addStroke(contact("B", { { 0, 400 }, { 1000, 420 } }));
  session.addStroke(contact("C", { { 0, 700 }, { 1000, 720 } }));
  ASSERT_EQ(session.interpretation().series.size(), 1u);
  ASSERT_FALSE(session.interpretation().series[0].ordered);
  // The column gives the order: accepted, the series ordered as it says.
  const std::vector<ColumnSeries> column{ { "Layered", { "C", "A", "B" }, std::nullopt } };
  SketchChange c = session.setColumn(column);
  EXPECT_TRUE(c.accepted) << c.message;
  EXPECT_EQ(c.kind, SketchChange::Kind::SetColumn);
  ASSERT_EQ(session.interpretation().series.size(), 1u);
  EXPECT_TRUE(session.interpretation().series[0].ordered);
  EXPECT_EQ(session.interpretation().series[0].rocks, (std::vector<std::string>{ "C", "A", "B" }));
  EXPECT_TRUE(asBuilt(session));
  // A column splitting the one series of the sketch in two: refused with
  // the rule, the session as it was, nothing to redo or undo more.
  const std::string before = formatMapDocument(session.document());
  c = session.setColumn({ { "Lower", { "A", "B" }, std::nullopt }, { "Upper", { "C" }, std::string("Lower") } });
  EXPECT_FALSE(c.accepted);
  EXPECT_EQ(c.rule, "column-disagreement");
  EXPECT_FALSE(c.message.empty());
  EXPECT_EQ(formatMapDocument(session.document()), before);
  EXPECT_TRUE(asBuilt(session));
  // Undone: the sketch alone again; redone: the column.
  session.undo();
  EXPECT_TRUE(session.document().column.empty());
  EXPECT_FALSE(session.interpretation().series[0].ordered);
  EXPECT_TRUE(asBuilt(session));
  session.redo();
  EXPECT_EQ(session.document().column.size(), 1u);
  EXPECT_TRUE(asBuilt(session));
}

TEST(SketchSession, ARocksLegendEntryIsSetAndUndone)
{
  MapDocument doc = bundledMap("fig11-unconformity-step3");
  SketchSession session(doc, withSolids());
  const std::size_t legend = session.document().rocks.size();
  RockLegend shale;
  shale.name = "Shale";
  shale.color = "#224466";
  shale.pattern = "shale";
  const SketchChange c = session.setRock(shale);
  EXPECT_EQ(c.kind, SketchChange::Kind::SetRock);
  const RockLegend* entry = session.document().findRock("Shale");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->color, std::optional<std::string>("#224466"));
  EXPECT_TRUE(asBuilt(session));
  session.undo();
  EXPECT_EQ(session.document().rocks.size(), legend);
  EXPECT_EQ(formatMapDocument(session.document()), formatMapDocument(doc));
  session.redo();
  EXPECT_EQ(session.document().findRock("Shale")->pattern, std::optional<std::string>("shale"));
}
