#include "MapInterpreter.h"

#include "PolylineFilters.h"

namespace geosketch
{
namespace
{
bool sameFrame(const MapFrame& a, const MapFrame& b)
{
  return a.bounds.xmin == b.bounds.xmin && a.bounds.ymin == b.bounds.ymin && a.bounds.xmax == b.bounds.xmax &&
    a.bounds.ymax == b.bounds.ymax && a.top == b.top && a.bottom == b.bottom && a.baseRock == b.baseRock;
}
}

MapInterpretation interpretMap(const MapDocument& document)
{
  return MapInterpreter(false).interpret(document);
}

MapInterpreter::MapInterpreter(bool keep)
  : Keep(keep)
{
}

void MapInterpreter::clear()
{
  Steps.clear();
  Symbols = SymbolGroupReader();
}

MapInterpretation MapInterpreter::interpret(const MapDocument& doc)
{
  Last = {};
  const std::vector<std::string> made = madeRockNames(doc);
  auto rockOf = [&](std::size_t i) { return doc.strokes[i].rock ? *doc.strokes[i].rock : made[i]; };
  // The strokes as they were last time, up to the first that changed.
  if (!sameFrame(Frame, doc.map))
    Steps.clear();
  Frame = doc.map;
  std::size_t same = 0;
  for (; same < Steps.size() && same < doc.strokes.size(); ++same)
  {
    const Stroke& s = doc.strokes[same];
    const Step& step = Steps[same];
    if (s.pen != step.pen)
      break;
    if (s.pen == Pen::Contact &&
      (s.points != step.points || s.zoom != step.zoom || s.side != step.side || rockOf(same) != step.outcome.rock))
      break;
  }
  // Back to the last graph kept at or before that stroke.
  std::size_t from = same;
  while (from > 0 && !Steps[from - 1].after)
    --from;
  Steps.resize(from);
  // (The graph kept is copied before strokes go into it; with nothing to
  // insert it is the result's as it is.)
  std::shared_ptr<ContactGraph> graph;
  if (from == 0)
    graph = std::make_shared<ContactGraph>(doc.map.bounds, doc.map.baseRock);
  else if (from < doc.strokes.size())
    graph = std::make_shared<ContactGraph>(*Steps[from - 1].after);
  else
    graph = std::const_pointer_cast<ContactGraph>(Steps[from - 1].after);
  for (std::size_t i = 0; i < from; ++i)
    Last.contactsKept += Steps[i].pen == Pen::Contact;
  // (Kept: the graph after each stroke inserted now, or after every
  // stride-th when there are more than KeptGraphs of them; a copy only where
  // the graph changed since the last one kept.)
  const std::size_t inserting = doc.strokes.size() - from;
  const std::size_t stride = Keep ? (inserting + KeptGraphs - 1) / KeptGraphs : 0;
  std::shared_ptr<const ContactGraph> lastKept = from > 0 ? Steps[from - 1].after : nullptr;
  bool changedSinceKept = from == 0;
  for (std::size_t i = from; i < doc.strokes.size(); ++i)
  {
    const Stroke& s = doc.strokes[i];
    Step step;
    step.pen = s.pen;
    step.outcome.index = static_cast<int>(i);
    step.outcome.pen = s.pen;
    if (s.pen == Pen::Contact)
    {
      step.points = s.points;
      step.zoom = s.zoom;
      step.side = s.side;
      step.outcome.rock = rockOf(i);
      const double spacing = strokeSpacing(doc.map.bounds, s.zoom ? &*s.zoom : nullptr);
      const ContactInsertion r = graph->insertContact(step.outcome.index, processStroke(s.points, spacing), step.outcome.rock, s.side);
      step.outcome.accepted = r.accepted;
      step.outcome.rule = r.rule;
      step.outcome.message = r.message;
      changedSinceKept = changedSinceKept || r.accepted;
      ++Last.contactsInserted;
    }
    const bool last = i + 1 == doc.strokes.size();
    if (Keep && !last && (i - from + 1) % stride == 0)
    {
      if (changedSinceKept || !lastKept)
        lastKept = std::make_shared<const ContactGraph>(*graph);
      changedSinceKept = false;
      step.after = lastKept;
    }
    Steps.push_back(std::move(step));
  }
  std::vector<StrokeOutcome> outcomes;
  outcomes.reserve(Steps.size());
  for (const Step& step : Steps)
    outcomes.push_back(step.outcome);
  if (Keep)
  {
    // The graph after the last stroke is kept (appending goes on from it)
    // and is the result's: a graph is queried by one thread at a time, and
    // the next interpretation copies it before it inserts.
    if (!Steps.empty())
    {
      if (!Steps.back().after)
        Steps.back().after = graph;
      else
        graph = std::const_pointer_cast<ContactGraph>(Steps.back().after);
    }
    // Too many kept: the latest ones stay, earlier ones are spread out.
    std::size_t kept = 0;
    for (const Step& step : Steps)
      kept += step.after != nullptr;
    for (std::size_t spacing = 2; kept > KeptGraphs; spacing *= 2)
      for (std::size_t i = 0; i + KeptGraphs / 2 < Steps.size() && kept > KeptGraphs; ++i)
        if (Steps[i].after && (i + 1) % spacing != 0)
        {
          Steps[i].after.reset();
          --kept;
        }
  }
  else
    Steps.clear();
  // The symbol groups: those read before as they were.
  Symbols.beginPass();
  const SymbolReader readSymbol = [&](const MapDocument& document, const SymbolGroup& group)
  { return Symbols.read(document, group); };
  MapInterpretation out = interpretWithGraph(doc, std::move(outcomes), std::move(graph), readSymbol);
  Last.symbolsRead = Symbols.readInPass();
  Last.symbolsKept = Symbols.keptInPass();
  if (!Keep)
    Symbols = SymbolGroupReader(); // (nothing kept)
  return out;
}
}
