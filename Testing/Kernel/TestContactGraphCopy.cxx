// Copies of the contacts graph (ContactGraph's copy constructor, copy
// assignment and clone): on the Fig. 14 map, a copy gives the original's
// regions, contacts, series, point locations and ray crossings exactly; it
// takes the next strokes (accepted and rejected ones, a new unconformity)
// with the same outcomes and stays equal; contacts inserted into either
// leave the other as it was; a copy outlives its original; copies of
// copies and assignment do the same.
#include "ContactGraph.h"
#include "MapDocumentIO.h"
#include "MapInterpretation.h"
#include "PolylineFilters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>

using namespace geosketch;

namespace
{
/// Everything a graph answers, written out in full (exact doubles).
std::string answers(const ContactGraph& g)
{
  std::ostringstream out;
  out.precision(17);
  auto point = [&](const Point2& p) { out << p.x() << ' ' << p.y() << ' '; };
  out << "edges " << g.edgeCount() << '\n';
  for (const MapRegion& r : g.regions())
  {
    out << "region " << r.rock << ' ' << r.series << ' ' << r.area << ':';
    for (const Polyline2& ring : r.rings)
    {
      out << " ring";
      for (const Point2& p : ring)
        point(p);
    }
    out << '\n';
  }
  for (const ContactCurve& c : g.contacts())
  {
    out << "contact " << c.stroke << ' ' << c.unconformity << ':';
    for (const Point2& p : c.points)
      point(p);
    out << '\n';
  }
  for (const SeriesNode& s : g.series())
  {
    out << "series " << s.id << ' ' << (s.parent ? *s.parent : -9) << ' ' << (s.unconformity ? *s.unconformity : -9) << ':';
    for (const std::string& r : s.rocks)
      out << ' ' << r;
    out << '\n';
    for (const auto& [a, b] : g.conformableNeighbours(s.id))
      out << "neighbours " << a << ' ' << b << '\n';
  }
  for (const std::string& e : g.seriesErrors())
    out << "error " << e << '\n';
  // Locations and rays on a grid over the map and a little beyond, and at
  // the contacts' own points (exactly on the graph).
  const Box2& b = g.bounds();
  auto probe = [&](const Point2& p, int k)
  {
    const auto l = g.locate(p), e = g.locateExactly(p);
    out << "at ";
    point(p);
    out << (l ? l->rock + " " + std::to_string(l->series) : "-") << " / " << (e ? e->rock + " " + std::to_string(e->series) : "-");
    const auto c = g.firstCrossing(p, Point2(std::cos(0.7 * k), std::sin(0.7 * k)));
    if (c)
    {
      out << " ray ";
      point(c->point);
      out << c->distance << ' ' << c->mapBoundary << ' ' << c->unconformity << ' ' << c->stroke << ' ' << c->rock << ' ' << c->series;
    }
    out << '\n';
  };
  int k = 0;
  for (int j = -1; j <= 31; ++j)
    for (int i = -1; i <= 31; ++i)
      probe(Point2(b.xmin + (i + 0.43) / 31 * b.width(), b.ymin + (j + 0.57) / 31 * b.height()), k++);
  for (const ContactCurve& c : g.contacts())
    for (std::size_t i = 0; i < c.points.size(); i += 7)
      probe(c.points[i], k++);
  return out.str();
}

/// The answers once asking again changes nothing. (A ray's crossing point
/// is the double of an exact construction taken from its interval when that
/// is tight: the first asks' exact evaluations tighten the intervals of the
/// points they touch, and a point asked again may then come out a few ulps
/// away, the same for the original and its copies, which share those exact
/// numbers.)
std::string settled(const ContactGraph& g)
{
  std::string last = answers(g);
  for (int round = 0; round < 3; ++round)
  {
    std::string now = answers(g);
    if (now == last)
      return now;
    last = std::move(now);
  }
  ADD_FAILURE() << "the answers do not settle";
  return last;
}

struct Fig14
{
  MapDocument document = readMapDocument(GEOSKETCH_DATA_DIR "/maps/fig14-complex.json");
  std::vector<std::string> legend;
  Fig14()
  {
    for (const auto& r : document.rocks)
      legend.push_back(r.name);
  }
  /// The graph of the first `count` strokes.
  std::shared_ptr<ContactGraph> graph(std::size_t count) const
  {
    std::vector<Stroke> strokes(document.strokes.begin(), document.strokes.begin() + static_cast<std::ptrdiff_t>(count));
    std::vector<StrokeOutcome> outcomes;
    return buildContactGraph(document.map, strokes, outcomes, legend);
  }
  /// Stroke i, processed as buildContactGraph processes it.
  Polyline2 curve(std::size_t i) const
  {
    const Stroke& s = document.strokes[i];
    return processStroke(s.points, strokeSpacing(document.map.bounds, s.zoom ? &*s.zoom : nullptr));
  }
};

void expectSameOutcome(const ContactInsertion& a, const ContactInsertion& b)
{
  EXPECT_EQ(a.accepted, b.accepted);
  EXPECT_EQ(a.rule, b.rule);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.kept, b.kept);
  EXPECT_EQ(a.closedLoop, b.closedLoop);
}

/// A stroke across the whole map, south to north at x (of the map's width).
Polyline2 across(const Box2& b, double x)
{
  Polyline2 line;
  for (int i = 0; i <= 40; ++i)
    line.push_back(Point2(b.xmin + x * b.width() + 0.013 * b.width() * std::sin(i * 0.9), b.ymin - 0.02 * b.height() + i / 40.0 * 1.04 * b.height()));
  return line;
}
}

TEST(ContactGraphCopy, ACopyAnswersAsTheOriginal)
{
  const Fig14 map;
  const auto original = map.graph(map.document.strokes.size());
  ASSERT_GT(original->edgeCount(), 100u);
  const std::string expected = settled(*original);
  const std::unique_ptr<ContactGraph> copy = original->clone();
  EXPECT_EQ(answers(*copy), expected);
  const ContactGraph constructed(*original);
  EXPECT_EQ(answers(constructed), expected);
  // (The original's answers did not change by being copied or asked.)
  EXPECT_EQ(answers(*original), expected);
}

TEST(ContactGraphCopy, ACopyTakesTheNextStrokesAsTheOriginal)
{
  const Fig14 map;
  std::size_t contacts = 0;
  for (const Stroke& s : map.document.strokes)
    contacts += s.pen == Pen::Contact;
  ASSERT_GE(contacts, 6u);
  // The graph after each number of strokes, copied, then both given the
  // rest one by one.
  for (std::size_t first : { std::size_t(0), std::size_t(3), contacts - 1 })
  {
    SCOPED_TRACE("copied after " + std::to_string(first) + " strokes");
    const auto original = map.graph(first);
    const auto copy = original->clone();
    for (std::size_t i = first; i < map.document.strokes.size(); ++i)
    {
      const Stroke& s = map.document.strokes[i];
      if (s.pen != Pen::Contact)
        continue;
      const Polyline2 curve = map.curve(i);
      const ContactInsertion a = original->insertContact(static_cast<int>(i), curve, *s.rock, s.side);
      const ContactInsertion b = copy->insertContact(static_cast<int>(i), curve, *s.rock, s.side);
      expectSameOutcome(a, b);
    }
    // Then a stroke that breaks a rule (undone), one across everything (a
    // rock in two series, or accepted: either way the same), and a loop.
    const Box2& b = map.document.map.bounds;
    const Polyline2 single = { Point2(b.xmin - 10, b.ymin + 0.5 * b.height()), Point2(b.xmin + 0.01 * b.width(), b.ymin + 0.5 * b.height()) };
    const Polyline2 line = across(b, 0.37);
    Polyline2 loop;
    for (int k = 0; k < 48; ++k)
      loop.push_back(Point2(b.xmin + (0.5 + 0.03 * std::cos(k * 2 * M_PI / 47)) * b.width(), b.ymin + (0.5 + 0.03 * std::sin(k * 2 * M_PI / 47)) * b.height()));
    int stroke = 100;
    for (const Polyline2* extra : std::initializer_list<const Polyline2*>{ &single, &line, &loop })
    {
      const ContactInsertion a = original->insertContact(stroke, *extra, "Extra" + std::to_string(stroke));
      const ContactInsertion c = copy->insertContact(stroke, *extra, "Extra" + std::to_string(stroke));
      expectSameOutcome(a, c);
      ++stroke;
    }
    EXPECT_EQ(settled(*copy), settled(*original));
  }
}

TEST(ContactGraphCopy, CopiesAreIndependent)
{
  const Fig14 map;
  const Box2& b = map.document.map.bounds;
  auto original = std::make_unique<ContactGraph>(*map.graph(map.document.strokes.size()));
  const std::string before = settled(*original);
  // Into the copy: the original stays as it was.
  auto copy = original->clone();
  const ContactInsertion r = copy->insertContact(200, across(b, 0.81), "Granite");
  ASSERT_TRUE(r.accepted || !r.rule.empty());
  Polyline2 loop;
  for (int k = 0; k < 40; ++k)
    loop.push_back(Point2(b.xmin + (0.2 + 0.02 * std::cos(k * 2 * M_PI / 39)) * b.width(), b.ymin + (0.8 + 0.02 * std::sin(k * 2 * M_PI / 39)) * b.height()));
  ASSERT_TRUE(copy->insertContact(201, loop, "Basalt").accepted);
  EXPECT_GT(copy->edgeCount(), original->edgeCount());
  EXPECT_EQ(answers(*original), before);
  // Into the original: the copy stays as it was.
  const std::string copied = settled(*copy);
  ASSERT_TRUE(original->insertContact(201, loop, "Basalt").accepted);
  EXPECT_EQ(answers(*copy), copied);
  EXPECT_NE(answers(*original), before);
  // The copy outlives its original.
  const std::string now = settled(*original);
  auto second = original->clone();
  original.reset();
  EXPECT_EQ(answers(*second), now);
  EXPECT_EQ(answers(*copy), copied);
}

TEST(ContactGraphCopy, CopiesOfCopiesAndAssignment)
{
  const Fig14 map;
  const auto original = map.graph(5);
  const std::string expected = settled(*original);
  const auto once = original->clone();
  const auto twice = once->clone();
  EXPECT_EQ(answers(*twice), expected);
  ContactGraph assigned(Box2{ 0, 0, 1, 1 }, "Z");
  assigned = *twice;
  EXPECT_EQ(answers(assigned), expected);
  assigned = assigned; // (itself: unchanged)
  EXPECT_EQ(answers(assigned), expected);
  // All take the same next stroke alike.
  const Stroke& next = map.document.strokes[5];
  const Polyline2 curve = map.curve(5);
  const ContactInsertion a = original->insertContact(5, curve, *next.rock, next.side);
  for (ContactGraph* g : { once.get(), twice.get(), &assigned })
    expectSameOutcome(g->insertContact(5, curve, *next.rock, next.side), a);
  const std::string after = settled(*original);
  EXPECT_EQ(settled(*once), after);
  EXPECT_EQ(settled(assigned), after);
}
