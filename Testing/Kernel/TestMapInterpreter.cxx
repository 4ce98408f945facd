// MapInterpreter: the interpretation of a document changed a stroke at a
// time is exactly interpretMap's of the same document, and it inserts only
// the strokes from the first that changed.
#include "MapInterpreter.h"
#include "SessionProbes.h"

#include <gtest/gtest.h>

using namespace geosketch;
using namespace geosketch::testing;

namespace
{
std::size_t contacts(const MapDocument& doc, std::size_t from = 0)
{
  std::size_t n = 0;
  for (std::size_t i = from; i < doc.strokes.size(); ++i)
    n += doc.strokes[i].pen == Pen::Contact;
  return n;
}
}

TEST(MapInterpreter, AppendingStrokesInsertsEachOnceAndEqualsTheBatch)
{
  for (const std::string& name : bundledMaps())
  {
    const MapDocument doc = bundledMap(name);
    MapDocument growing = doc;
    growing.strokes.clear();
    MapInterpreter interpreter;
    interpreter.interpret(growing);
    for (const Stroke& stroke : doc.strokes)
    {
      growing.strokes.push_back(stroke);
      const MapInterpretation step = interpreter.interpret(growing);
      EXPECT_EQ(interpreter.lastInterpretation().contactsInserted, stroke.pen == Pen::Contact ? 1u : 0u) << name;
      EXPECT_EQ(interpreter.lastInterpretation().contactsKept, contacts(growing) - (stroke.pen == Pen::Contact)) << name;
      EXPECT_TRUE(sameInterpretation(step, interpretMap(growing))) << name << " after stroke " << growing.strokes.size() - 1;
    }
  }
}

TEST(MapInterpreter, AStrokeChangedFurtherBackIsInsertedWithTheStrokesAfterIt)
{
  const MapDocument doc = bundledMap("fig14-complex");
  MapInterpreter interpreter;
  interpreter.interpret(doc);
  for (std::size_t k = 0; k < doc.strokes.size(); ++k)
  {
    if (doc.strokes[k].pen != Pen::Contact)
      continue;
    interpreter.interpret(doc);
    // A vertex moved a little.
    MapDocument moved = doc;
    moved.strokes[k].points[1] += Point2(3.0, -2.0);
    const MapInterpretation changed = interpreter.interpret(moved);
    EXPECT_EQ(interpreter.lastInterpretation().contactsInserted, contacts(moved, k)) << "stroke " << k;
    EXPECT_TRUE(sameInterpretation(changed, interpretMap(moved))) << "stroke " << k << " moved";
    // Back to the document: the graph kept after the stroke before it, the
    // strokes from there inserted again.
    const MapInterpretation back = interpreter.interpret(doc);
    EXPECT_TRUE(sameInterpretation(back, interpretMap(doc)));
    // Removed.
    MapDocument removed = doc;
    removed.strokes.erase(removed.strokes.begin() + static_cast<std::ptrdiff_t>(k));
    EXPECT_TRUE(sameInterpretation(interpreter.interpret(removed), interpretMap(removed))) << "stroke " << k << " removed";
  }
}

TEST(MapInterpreter, RemovingTheLastStrokeGoesBackToTheGraphBeforeIt)
{
  const MapDocument doc = bundledMap("fig11-unconformity-step3");
  MapInterpreter interpreter;
  interpreter.interpret(doc);
  MapDocument shorter = doc;
  shorter.strokes.pop_back();
  const MapInterpretation back = interpreter.interpret(shorter);
  EXPECT_EQ(interpreter.lastInterpretation().contactsInserted, 0u) << "the graph after the stroke before is kept";
  EXPECT_TRUE(sameInterpretation(back, interpretMap(shorter)));
}

TEST(MapInterpreter, ANameThatAMadeNameTakesMakesTheNamesAgain)
{
  // Three unnamed contacts make A's successors B, C, D; a later stroke
  // naming its rock "C" moves the made names of the earlier strokes on.
  const MapDocument base = parseMapDocument(R"({"format": "geosketch-map/1",
    "map": {"bounds": [0, 0, 1000, 1000], "bottom": -400},
    "strokes": [{"pen": "contact", "points": [[200, -10], [200, 1010]]},
                {"pen": "contact", "points": [[400, -10], [400, 1010]]},
                {"pen": "contact", "points": [[600, -10], [600, 1010]]}]})", "names.json");
  MapInterpreter interpreter;
  const MapInterpretation first = interpreter.interpret(base);
  ASSERT_EQ(first.strokes[1].rock, "C");
  MapDocument named = base;
  Stroke s;
  s.pen = Pen::Contact;
  s.rock = "C";
  s.points = { Point2(800, -10), Point2(800, 1010) };
  named.strokes.push_back(s);
  const MapInterpretation after = interpreter.interpret(named);
  EXPECT_NE(after.strokes[1].rock, "C");
  EXPECT_TRUE(sameInterpretation(after, interpretMap(named)));
}

TEST(MapInterpreter, AnotherFrameStartsAgain)
{
  const MapDocument doc = bundledMap("fig10-normal-fault");
  MapInterpreter interpreter;
  interpreter.interpret(doc);
  MapDocument other = doc;
  other.map.baseRock = "Basement";
  const MapInterpretation again = interpreter.interpret(other);
  EXPECT_EQ(interpreter.lastInterpretation().contactsInserted, contacts(other));
  EXPECT_TRUE(sameInterpretation(again, interpretMap(other)));
}
