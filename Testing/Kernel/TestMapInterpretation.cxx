// Whole-map interpretation: the worked example of shared/examples gives
// exactly its report, and the bundled figure maps give the interpretations
// Data/maps/README.md states.
#include "MapDocumentIO.h"
#include "MapInterpretation.h"
#include "TextFile.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace geosketch;
using nlohmann::json;

namespace
{
/// Every key of `expected` is in `actual` with an equal value (recursively;
/// arrays element by element); "message" and "score" texts are free.
void expectSubset(const json& expected, const json& actual, const std::string& where)
{
  if (expected.is_object())
  {
    ASSERT_TRUE(actual.is_object()) << where;
    for (auto it = expected.begin(); it != expected.end(); ++it)
    {
      if (it.key() == "message" || it.key() == "score")
        continue;
      ASSERT_TRUE(actual.contains(it.key())) << where << "/" << it.key();
      expectSubset(*it, actual[it.key()], where + "/" + it.key());
    }
  }
  else if (expected.is_array())
  {
    ASSERT_TRUE(actual.is_array()) << where;
    ASSERT_EQ(expected.size(), actual.size()) << where;
    for (std::size_t i = 0; i < expected.size(); ++i)
      expectSubset(expected[i], actual[i], where + "/" + std::to_string(i));
  }
  else if (expected.is_number())
  {
    ASSERT_TRUE(actual.is_number()) << where;
    EXPECT_DOUBLE_EQ(expected.get<double>(), actual.get<double>()) << where;
  }
  else
    EXPECT_EQ(expected, actual) << where;
}

struct ExpectedSeries
{
  std::vector<std::string> rocks;
  bool ordered;
  int parent; // -1: none
  int unconformity; // -1: none
};

struct ExpectedMap
{
  const char* file;
  std::vector<ExpectedSeries> series;
  std::size_t faults;
};
}

TEST(MapInterpretation, WorkedExampleGivesExactlyItsReport)
{
  const std::string dir = GEOSKETCH_SHARED_DIR "/examples/";
  const MapDocument doc = readMapDocument(dir + "unconformity.json");
  const json expected = json::parse(readTextFile(dir + "unconformity.interpret.json"));
  const json actual = interpretationReport(interpretMap(doc));
  expectSubset(expected, actual, "");
}

TEST(MapInterpretation, FigureMapsOfTheData)
{
  const std::vector<ExpectedMap> maps = {
    { "fig09-anticline.json", { { { "Dolomite", "Limestone", "Shale", "Sandstone" }, true, -1, -1 } }, 0 },
    { "fig09-syncline.json", { { { "Dolomite", "Limestone", "Shale", "Sandstone" }, true, -1, -1 } }, 0 },
    { "fig09-dome.json", { { { "Dolomite", "Limestone", "Shale", "Sandstone" }, true, -1, -1 } }, 0 },
    { "fig09-basin.json", { { { "Dolomite", "Limestone", "Shale", "Sandstone" }, true, -1, -1 } }, 0 },
    { "fig10-normal-fault.json", { { { "Limestone", "Shale", "Siltstone", "Sandstone" }, true, -1, -1 } }, 1 },
    { "fig10-reverse-fault.json", { { { "Dolomite", "Limestone", "Mudstone", "Sandstone" }, true, -1, -1 } }, 1 },
    { "fig11-unconformity-step1.json", { { { "Shale", "Conglomerate" }, false, -1, -1 } }, 0 },
    { "fig11-unconformity-step2.json",
      { { { "Shale", "Limestone" }, false, -1, -1 }, { { "Conglomerate" }, true, 0, 0 } }, 0 },
    { "fig11-unconformity-step3.json",
      { { { "Dolomite", "Limestone", "Shale" }, true, -1, -1 },
        { { "Conglomerate", "Sandstone", "Siltstone" }, true, 0, 0 } }, 0 },
    { "fig12-plunging-w.json", { { { "Dolomite", "Limestone", "Shale", "Sandstone" }, true, -1, -1 } }, 0 },
    { "fig12-plunging-syncline-w.json", { { { "Dolomite", "Limestone", "Shale", "Sandstone" }, true, -1, -1 } }, 0 },
    { "fig13-plunging-v.json", { { { "Dolomite", "Limestone", "Shale", "Sandstone" }, true, -1, -1 } }, 0 },
    { "fig14-complex.json",
      { { { "Dolomite", "Limestone", "Shale", "Siltstone" }, true, -1, -1 },
        { { "Conglomerate", "Sandstone", "Mudstone", "Chalk" }, true, 0, 0 } }, 2 },
  };
  for (const auto& m : maps)
  {
    SCOPED_TRACE(m.file);
    const MapInterpretation r = interpretMap(readMapDocument(GEOSKETCH_DATA_DIR "/maps/" + std::string(m.file)));
    for (const auto& s : r.strokes)
      EXPECT_TRUE(s.accepted) << "stroke " << s.index << ": " << s.message;
    EXPECT_TRUE(r.errors.empty());
    ASSERT_EQ(r.series.size(), m.series.size());
    for (std::size_t i = 0; i < m.series.size(); ++i)
    {
      const auto& e = m.series[i];
      const auto& a = r.series[i];
      EXPECT_EQ(a.ordered, e.ordered);
      if (e.ordered)
        EXPECT_EQ(a.rocks, e.rocks);
      else
      {
        auto x = a.rocks, y = e.rocks;
        std::sort(x.begin(), x.end());
        std::sort(y.begin(), y.end());
        EXPECT_EQ(x, y);
      }
      EXPECT_EQ(a.parent.value_or(-1), e.parent);
      EXPECT_EQ(a.unconformity.value_or(-1), e.unconformity);
    }
    EXPECT_EQ(r.faults.size(), m.faults);
  }
}

TEST(MapInterpretation, RejectedStrokesAreReportedAndTheRestBuilt)
{
  MapDocument doc;
  doc.map.bounds = { 0, 0, 1000, 1000 };
  doc.map.bottom = -100;
  auto contact = [](Polyline2 p, const char* rock)
  {
    Stroke s;
    s.points = std::move(p);
    s.rock = rock;
    return s;
  };
  doc.strokes.push_back(contact({ { 600, -10 }, { 600, 1010 } }, "B"));
  doc.strokes.push_back(contact({ { 100, 500 }, { 300, 500 } }, "C")); // open curve
  doc.strokes.push_back(contact({ { 800, -10 }, { 800, 1010 } }, "B")); // B next to B
  doc.strokes.push_back(contact({ { 300, -10 }, { 300, 1010 } }, "D"));
  const json report = interpretationReport(interpretMap(doc));
  EXPECT_TRUE(report["strokes"][0]["accepted"].get<bool>());
  EXPECT_EQ(report["strokes"][1]["rule"], "open-curve");
  EXPECT_EQ(report["strokes"][2]["rule"], "rock-adjacent-to-itself");
  EXPECT_TRUE(report["strokes"][3]["accepted"].get<bool>());
  ASSERT_EQ(report["errors"].size(), 2u);
  EXPECT_EQ(report["errors"][1]["stroke"], 2);
  EXPECT_EQ(report["series"][0]["rocks"].size(), 3u);
  EXPECT_FALSE(report["series"][0]["ordered"].get<bool>());
  EXPECT_TRUE(report["rocks"][0]["age"].is_null());
}

TEST(MapInterpretation, UnnamedContactsGetNewNames)
{
  MapDocument doc;
  doc.map.bounds = { 0, 0, 1000, 1000 };
  doc.map.bottom = -100;
  doc.rocks.push_back({ "B", std::nullopt, std::nullopt, std::nullopt });
  Stroke s;
  s.points = { { 600, -10 }, { 600, 1010 } };
  doc.strokes.push_back(s);
  const MapInterpretation r = interpretMap(doc);
  EXPECT_EQ(r.strokes[0].rock, "C"); // A is the base rock, B is in the legend
}

TEST(MapInterpretation, ColumnDecidesAndMustAgree)
{
  MapDocument doc = readMapDocument(GEOSKETCH_SHARED_DIR "/examples/unconformity.json");
  doc.structures.clear(); // nothing orders series 0 but the column
  doc.column = { { "Lower", { "Limestone", "Shale" }, std::nullopt },
    { "Upper", { "Sandstone" }, std::string("Lower") } };
  MapInterpretation agreed = interpretMap(doc);
  EXPECT_TRUE(agreed.errors.empty());
  ASSERT_EQ(agreed.series.size(), 2u);
  EXPECT_TRUE(agreed.series[0].ordered);
  EXPECT_EQ(agreed.series[0].rocks, (std::vector<std::string>{ "Limestone", "Shale" }));

  // The structures order Limestone below Shale; a column saying otherwise disagrees.
  MapDocument reversed = readMapDocument(GEOSKETCH_SHARED_DIR "/examples/unconformity.json");
  reversed.column = { { "Lower", { "Shale", "Limestone" }, std::nullopt },
    { "Upper", { "Sandstone" }, std::string("Lower") } };
  MapInterpretation r = interpretMap(reversed);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].rule, "column-disagreement");
  EXPECT_NE(r.errors[0].message.find("Lower"), std::string::npos);

  // The column has no unconformity where the sketch has one.
  doc.column = { { "All", { "Limestone", "Shale", "Sandstone" }, std::nullopt } };
  MapInterpretation merged = interpretMap(doc);
  ASSERT_FALSE(merged.errors.empty());
  EXPECT_EQ(merged.errors[0].rule, "column-disagreement");
  EXPECT_NE(merged.errors[0].message.find("All"), std::string::npos);
}

// Point location takes a double-precision ray where its answer is certain
// and shoots exactly elsewhere: on every bundled map it must give what
// exact shooting gives, on a grid over the map, beside the contacts (as the
// model's constraints ask, 1e-4 of the diagonal off), very near them
// (1e-10, where the quick path must step aside) and on their points.
TEST(MapInterpretation, QuickPointLocationAgreesWithExactShooting)
{
  for (const char* file : { "fig09-anticline.json", "fig09-basin.json", "fig10-normal-fault.json",
         "fig11-unconformity-step3.json", "fig12-plunging-w.json", "fig13-plunging-v.json", "fig14-complex.json" })
  {
    const MapDocument document = readMapDocument(GEOSKETCH_DATA_DIR "/maps/" + std::string(file));
    const MapInterpretation in = interpretMap(document);
    ASSERT_TRUE(in.graph) << file;
    const ContactGraph& graph = *in.graph;
    const Box2& b = document.map.bounds;
    std::size_t checked = 0;
    auto same = [&](const Point2& p)
    {
      const auto quick = graph.locate(p), exact = graph.locateExactly(p);
      ASSERT_EQ(quick.has_value(), exact.has_value()) << file << " at " << p.transpose();
      if (quick)
      {
        EXPECT_EQ(quick->rock, exact->rock) << file << " at " << p.transpose();
        EXPECT_EQ(quick->series, exact->series) << file << " at " << p.transpose();
      }
      ++checked;
    };
    for (int j = 0; j <= 40; ++j)
      for (int i = 0; i <= 40; ++i)
        same(Point2(b.xmin + b.width() * (i + 0.013) / 40.0, b.ymin + b.height() * (j + 0.029) / 40.0));
    const double diagonal = b.diagonal();
    for (const auto& curve : graph.contacts())
      for (std::size_t k = 0; k + 1 < curve.points.size(); ++k)
      {
        const Point2 a = curve.points[k], c = curve.points[k + 1];
        if ((c - a).norm() == 0)
          continue;
        const Point2 mid = 0.5 * (a + c), normal = Point2(a.y() - c.y(), c.x() - a.x()).normalized();
        for (const double off : { 1e-4, 1e-10 })
        {
          same(mid + off * diagonal * normal);
          same(mid - off * diagonal * normal);
        }
        same(a);
      }
    EXPECT_GT(checked, 2000u) << file;
  }
}
