// The section session: strokes and layer looks changed one at a time, with
// undo and redo, the model always the one a build of the document gives.
#include "LayerCakeProbes.h"
#include "SectionSession.h"

#include <gtest/gtest.h>

#include <random>

using namespace geosketch;
using geosketch::testing::sectionWith;

namespace
{
SectionStroke boundary(Polyline2 points)
{
  SectionStroke s;
  s.op = SectionOp::Boundary;
  s.points = std::move(points);
  return s;
}

/// Whether two models have the same boundaries, faults and outcomes.
void expectSameModel(const LayerCakeModel& a, const LayerCakeModel& b)
{
  ASSERT_EQ(a.boundaries.size(), b.boundaries.size());
  for (std::size_t k = 0; k < a.boundaries.size(); ++k)
  {
    ASSERT_EQ(a.boundaries[k].size(), b.boundaries[k].size());
    for (std::size_t i = 0; i < a.boundaries[k].size(); ++i)
      EXPECT_EQ(a.boundaries[k][i], b.boundaries[k][i]);
  }
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.faults.size(), b.faults.size());
  ASSERT_EQ(a.strokes.size(), b.strokes.size());
  for (std::size_t i = 0; i < a.strokes.size(); ++i)
  {
    EXPECT_EQ(a.strokes[i].accepted, b.strokes[i].accepted);
    EXPECT_EQ(a.strokes[i].rule, b.strokes[i].rule);
  }
}
}

TEST(SectionSession, EachStrokeSaysWhatBecameOfItAndTheModelFollows)
{
  SectionSession session(sectionWith(""));
  EXPECT_EQ(session.model().layerCount(), 1);
  SectionChange c = session.addStroke(boundary({ { 0, 100 }, { 1000, 120 } }));
  EXPECT_TRUE(c.accepted);
  EXPECT_EQ(c.index, 0);
  EXPECT_EQ(session.model().layerCount(), 2);
  c = session.addStroke(boundary({ { 0, 200 }, { 1000, 220 } }));
  EXPECT_TRUE(c.accepted);
  EXPECT_EQ(session.model().layerCount(), 3);
  // One that crosses both: rejected with its rule, and kept in the
  // document as the pen's record, changing nothing else.
  c = session.addStroke(boundary({ { 0, 50 }, { 1000, 300 } }));
  EXPECT_FALSE(c.accepted);
  EXPECT_EQ(c.rule, "boundaries-cross");
  EXPECT_EQ(c.index, 2);
  EXPECT_EQ(session.document().strokes.size(), 3u);
  EXPECT_EQ(session.model().layerCount(), 3);
  // A fault with a force: the layers it separates become two blocks.
  SectionStroke fault;
  fault.op = SectionOp::Fault;
  fault.points = { { 400, 400 }, { 600, 0 } };
  fault.forceFrom = Point2(700, 300);
  fault.forceTo = Point2(760, 300);
  c = session.addStroke(fault);
  EXPECT_TRUE(c.accepted);
  ASSERT_EQ(session.model().faults.size(), 1u);
  expectSameModel(session.model(), buildLayerCake(session.document()));
}

TEST(SectionSession, UndoAndRedoGiveTheModelsOfTheDocumentsBetween)
{
  // A fold of the lower boundary only, a redraw, a texture and a drawing,
  // each undone and redone: the model after each step is a build of the
  // document then.
  const SectionDocument target = sectionWith(R"(
    {"op": "boundary", "points": [[0, 120], [500, 140], [1000, 120]]},
    {"op": "boundary", "points": [[0, 220], [1000, 230]]},
    {"op": "fold", "boundaries": [0], "points": [[300, 200], [500, 300], [700, 200]]},
    {"op": "redraw", "boundary": 1, "points": [[0, 260], [1000, 280]]},
    {"op": "fault", "points": [[400, 400], [600, 0]], "force": [[700, 300], [640, 300]]},
    {"op": "texture", "layer": 1, "guides": [[[0, 250], [1000, 300]]]},
    {"op": "draw", "view": "top", "points": [[100, 50], [400, 300]], "color": "#1f5fd1", "width": 4},
    {"op": "redraw", "boundary": 7, "points": [[0, 260], [1000, 280]]})");
  SectionSession session(sectionWith(""));
  std::vector<LayerCakeModel> after;
  for (const SectionStroke& s : target.strokes)
  {
    session.addStroke(s);
    after.push_back(session.model());
  }
  EXPECT_FALSE(session.model().strokes.back().accepted);
  EXPECT_EQ(session.model().strokes.back().rule, "no-such-boundary");
  expectSameModel(session.model(), buildLayerCake(target));
  EXPECT_FALSE(session.canRedo());
  for (std::size_t k = target.strokes.size(); k-- > 0;)
  {
    const std::optional<SectionChange> c = session.undo();
    ASSERT_TRUE(c);
    EXPECT_TRUE(c->undo);
    EXPECT_EQ(c->index, static_cast<int>(k));
    EXPECT_EQ(session.document().strokes.size(), k);
    if (k > 0)
      expectSameModel(session.model(), after[k - 1]);
  }
  EXPECT_FALSE(session.canUndo());
  EXPECT_FALSE(session.undo());
  EXPECT_EQ(session.model().layerCount(), 1);
  for (std::size_t k = 0; k < target.strokes.size(); ++k)
  {
    const std::optional<SectionChange> c = session.redo();
    ASSERT_TRUE(c);
    EXPECT_TRUE(c->redo);
    expectSameModel(session.model(), after[k]);
  }
  EXPECT_FALSE(session.redo());
  EXPECT_EQ(formatSectionDocument(session.document()), formatSectionDocument(target));
}

TEST(SectionSession, ALayersLookIsSetAndUndoneWithTheDocumentsLayersAsTheyWere)
{
  SectionSession session(sectionWith(R"({"op": "boundary", "points": [[0, 120], [1000, 120]]})",
    R"({"pattern": "sandstone", "color": "#d9b26f"})"));
  const std::string before = formatSectionDocument(session.document());
  SectionLayer shale;
  shale.pattern = "shale";
  shale.color = "#8a8f7a";
  shale.opacity = 0.5;
  // Layer 3 of a two-layer section: the entries up to it are added (a
  // later boundary may make it).
  const SectionChange c = session.setLayer(3, shale);
  EXPECT_EQ(c.kind, SectionChange::Kind::SetLayer);
  EXPECT_EQ(c.index, 3);
  ASSERT_EQ(session.document().layers.size(), 4u);
  EXPECT_EQ(session.layer(3).pattern, std::optional<std::string>("shale"));
  EXPECT_EQ(session.layer(3).opacity, 0.5);
  EXPECT_FALSE(session.layer(1).pattern);
  EXPECT_EQ(session.layer(0).pattern, std::optional<std::string>("sandstone"));
  ASSERT_TRUE(session.undo());
  EXPECT_EQ(formatSectionDocument(session.document()), before);
  ASSERT_TRUE(session.redo());
  EXPECT_EQ(session.layer(3).color, std::optional<std::string>("#8a8f7a"));
  EXPECT_THROW(session.setLayer(-1, shale), std::out_of_range);
  EXPECT_THROW(session.setLayer(1001, shale), std::out_of_range);
  // A new change after an undo drops what was undone.
  ASSERT_TRUE(session.undo());
  session.addStroke(boundary({ { 0, 200 }, { 1000, 200 } }));
  EXPECT_FALSE(session.canRedo());
  EXPECT_EQ(session.historySize(), 1u); // (the stroke)
}

TEST(SectionSession, RandomChangesUndoneAndRedoneAlwaysGiveABuildOfTheDocument)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> x(0, 1000), y(20, 380);
  SectionSession session(sectionWith(""));
  for (int step = 0; step < 50; ++step)
  {
    const int what = static_cast<int>(random() % 6);
    if (what == 0 && session.canUndo())
      session.undo();
    else if (what == 1 && session.canRedo())
      session.redo();
    else if (what == 2)
    {
      SectionStroke fold;
      fold.op = SectionOp::Fold;
      const double a = x(random), b = x(random);
      fold.points = { { std::min(a, b), 200 }, { 0.5 * (a + b), y(random) }, { std::max(a, b), 200 } };
      session.addStroke(fold);
    }
    else if (what == 3)
    {
      SectionLayer look;
      look.opacity = 0.5;
      session.setLayer(static_cast<int>(random() % 5), look);
    }
    else
    {
      const double h = y(random);
      session.addStroke(boundary({ { 0, h }, { 500, h + 10 }, { 1000, h } }));
    }
    expectSameModel(session.model(), buildLayerCake(session.document()));
  }
}
