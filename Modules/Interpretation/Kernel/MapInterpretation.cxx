#include "MapInterpretation.h"

#include "AgeOrder.h"
#include "PolylineFilters.h"
#include "RockNames.h"
#include "SymbolGroups.h"

#include <nlohmann/json.hpp>

#include <map>
#include <set>

namespace geosketch
{
namespace
{
using nlohmann::json;

/// Applies the document's column (map-sketch.md "observations and column"):
/// where given it decides the order; the sketch must agree with it.
void applyColumn(const MapDocument& doc, MapInterpretation& out)
{
  if (doc.column.empty())
    return;
  std::map<std::string, std::pair<int, int>> where; // rock -> (column series, position)
  for (std::size_t s = 0; s < doc.column.size(); ++s)
    for (std::size_t r = 0; r < doc.column[s].rocks.size(); ++r)
      where[doc.column[s].rocks[r]] = { static_cast<int>(s), static_cast<int>(r) };
  std::map<int, int> columnOf; // sketch series id -> column series index
  for (auto& series : out.series)
  {
    std::set<int> columnSeries;
    std::vector<std::string> missing;
    for (const auto& rock : series.rocks)
    {
      auto it = where.find(rock);
      if (it == where.end())
        missing.push_back(rock);
      else
        columnSeries.insert(it->second.first);
    }
    if (!missing.empty())
    {
      out.errors.push_back({ "column-disagreement", std::nullopt,
        "rock \"" + missing.front() + "\" of series " + std::to_string(series.id) +
          " is not in the column" });
      continue;
    }
    if (columnSeries.size() > 1)
    {
      auto it = columnSeries.begin();
      const std::string a = doc.column[*it].series, b = doc.column[*std::next(it)].series;
      out.errors.push_back({ "column-disagreement", std::nullopt,
        "series " + std::to_string(series.id) + " of the sketch holds rocks of the column's series \"" +
          a + "\" and \"" + b + "\"" });
      continue;
    }
    columnOf[series.id] = *columnSeries.begin();
    std::vector<std::string> byColumn = series.rocks;
    std::sort(byColumn.begin(), byColumn.end(),
      [&](const std::string& x, const std::string& y) { return where[x].second < where[y].second; });
    if (series.ordered && byColumn != series.rocks)
      out.errors.push_back({ "column-disagreement", std::nullopt,
        "the structures order series " + std::to_string(series.id) +
          " differently from the column's series \"" + doc.column[*columnSeries.begin()].series +
          "\"" });
    // The column's series holds the rocks the map shows and those it does
    // not (buried, or known from field data only), oldest first.
    series.rocks = doc.column[*columnSeries.begin()].rocks;
    series.ordered = true;
    series.message.clear();
  }
  // Column series the map does not show at all (field data only) join the
  // tree above the series they overlie.
  {
    std::set<int> shown;
    for (const auto& [sketch, column] : columnOf)
      shown.insert(column);
    std::map<std::string, int> idOf;
    for (const auto& [sketch, column] : columnOf)
      idOf[doc.column[column].series] = sketch;
    int nextId = 0;
    for (const auto& series : out.series)
      nextId = std::max(nextId, series.id + 1);
    bool added = true;
    while (added) // parents before children, whatever the column's order
    {
      added = false;
      for (std::size_t c = 0; c < doc.column.size(); ++c)
      {
        const ColumnSeries& entry = doc.column[c];
        if (shown.count(static_cast<int>(c)))
          continue;
        if (entry.overlies && !idOf.count(*entry.overlies))
          continue;
        SeriesOutcome series;
        series.id = nextId++;
        series.rocks = entry.rocks;
        series.ordered = true;
        if (entry.overlies)
          series.parent = idOf[*entry.overlies];
        idOf[entry.series] = series.id;
        shown.insert(static_cast<int>(c));
        out.series.push_back(series);
        added = true;
      }
    }
  }
  // The unconformities must agree too: one sketch series per column series,
  // and a series' parent is the series its column entry overlies.
  std::map<int, int> sketchOf;
  for (const auto& [sketch, column] : columnOf)
  {
    auto [it, fresh] = sketchOf.emplace(column, sketch);
    if (!fresh)
      out.errors.push_back({ "column-disagreement", std::nullopt,
        "series " + std::to_string(it->second) + " and " + std::to_string(sketch) +
          " of the sketch are separated by an unconformity, but the column has them in one series \"" +
          doc.column[column].series + "\"" });
  }
  for (const auto& series : out.series)
  {
    auto it = columnOf.find(series.id);
    if (it == columnOf.end())
      continue;
    const ColumnSeries& entry = doc.column[it->second];
    std::optional<std::string> sketchParent;
    if (series.parent)
    {
      auto p = columnOf.find(*series.parent);
      if (p == columnOf.end())
        continue;
      sketchParent = doc.column[p->second].series;
    }
    if (sketchParent != entry.overlies)
      out.errors.push_back({ "column-disagreement", std::nullopt,
        "in the sketch, series " + std::to_string(series.id) + " (\"" + entry.series + "\") " +
          (sketchParent ? "overlies \"" + *sketchParent + "\"" : std::string("overlies nothing")) +
          "; in the column it " +
          (entry.overlies ? "overlies \"" + *entry.overlies + "\"" : std::string("overlies nothing")) });
  }
}
}

std::shared_ptr<ContactGraph> buildContactGraph(const MapFrame& map,
  const std::vector<Stroke>& strokes, std::vector<StrokeOutcome>& outcomes,
  const std::vector<std::string>& reservedNames)
{
  auto graph = std::make_shared<ContactGraph>(map.bounds, map.baseRock);
  RockNamer namer;
  namer.reserve(map.baseRock);
  for (const auto& name : reservedNames)
    namer.reserve(name);
  for (const auto& s : strokes)
    if (s.rock)
      namer.reserve(*s.rock);
  for (std::size_t i = 0; i < strokes.size(); ++i)
  {
    const Stroke& s = strokes[i];
    StrokeOutcome outcome;
    outcome.index = static_cast<int>(i);
    outcome.pen = s.pen;
    if (s.pen == Pen::Contact)
    {
      outcome.rock = s.rock ? *s.rock : namer.next();
      const double spacing = strokeSpacing(map.bounds, s.zoom ? &*s.zoom : nullptr);
      const ContactInsertion r =
        graph->insertContact(outcome.index, processStroke(s.points, spacing), outcome.rock, s.side);
      outcome.accepted = r.accepted;
      outcome.rule = r.rule;
      outcome.message = r.message;
    }
    outcomes.push_back(std::move(outcome));
  }
  return graph;
}

std::vector<std::string> madeRockNames(const MapDocument& doc)
{
  RockNamer namer;
  namer.reserve(doc.map.baseRock);
  for (const auto& r : doc.rocks)
    namer.reserve(r.name);
  for (const auto& s : doc.strokes)
    if (s.rock)
      namer.reserve(*s.rock);
  std::vector<std::string> names(doc.strokes.size());
  for (std::size_t i = 0; i < doc.strokes.size(); ++i)
    if (doc.strokes[i].pen == Pen::Contact && !doc.strokes[i].rock)
      names[i] = namer.next();
  return names;
}

InterpretedSymbol readSymbolGroup(const MapDocument& doc, const SymbolGroup& group)
{
  return interpretSymbolGroup(doc.strokes, group, doc.map, readHandwrittenAngle);
}

MapInterpretation interpretWithGraph(const MapDocument& doc, std::vector<StrokeOutcome> outcomes,
  std::shared_ptr<ContactGraph> graphPointer, const SymbolReader& readSymbol)
{
  MapInterpretation out;
  out.strokes = std::move(outcomes);
  out.graph = std::move(graphPointer);
  ContactGraph& graph = *out.graph;
  for (const auto& s : out.strokes)
    if (!s.accepted)
    {
      out.errors.push_back({ s.rule, s.index, s.message });
      out.warnings.push_back(
        "stroke " + std::to_string(s.index) + " rejected (" + s.rule + "): " + s.message);
    }
  for (const auto& e : graph.seriesErrors())
    out.errors.push_back({ "contradictory-unconformities", std::nullopt, e });

  // Symbols: the explicit structures, then the symbols recognized from the
  // strokes, group by group.
  for (const auto& st : doc.structures)
  {
    SymbolOutcome symbol;
    symbol.structure = st;
    out.symbols.push_back(symbol);
    out.structures.push_back(st);
    out.structureNames.push_back("structure " + std::to_string(out.structures.size() - 1));
    if (isFault(st.type))
    {
      FaultOutcome fault;
      fault.structure = st;
      fault.source = "structure";
      fault.throwValue = st.throwValue ? *st.throwValue : doc.defaultThrow();
      out.faults.push_back(fault);
    }
  }
  for (const auto& group : groupSymbolStrokes(doc.strokes))
  {
    const InterpretedSymbol read = readSymbol(doc, group);
    out.warnings.insert(out.warnings.end(), read.warnings.begin(), read.warnings.end());
    if (!read.recognition.recognized)
    {
      UnrecognizedSymbol u;
      u.strokes = group.strokes;
      if (!read.recognition.candidates.empty())
      {
        u.best = structureTypeName(read.recognition.type);
        u.score = read.recognition.score;
      }
      out.unrecognized.push_back(u);
      continue;
    }
    SymbolOutcome symbol;
    symbol.strokes = group.strokes;
    symbol.score = read.recognition.score;
    if (read.structure)
      symbol.structure = *read.structure;
    else
    {
      // (Recognized, its dip missing: what it would yield, but the dip.)
      symbol.structure.type = read.recognition.type;
      symbol.structure.at = read.recognition.at;
      symbol.structure.trace = read.recognition.trace;
      symbol.structure.dipDirection = read.recognition.dipDirection;
      symbol.structure.hangingWall = read.recognition.hangingWall;
      symbol.dipMissing = true;
    }
    out.symbols.push_back(symbol);
    if (!read.structure)
      continue;
    out.structures.push_back(*read.structure);
    out.structureNames.push_back("symbol strokes " + std::to_string(group.strokes.front()) +
      (group.strokes.size() > 1 ? ".." + std::to_string(group.strokes.back()) : std::string()));
    if (isFault(read.structure->type))
    {
      FaultOutcome fault;
      fault.structure = *read.structure;
      fault.source = "symbol";
      fault.throwValue = doc.defaultThrow();
      out.faults.push_back(fault);
    }
  }

  // Series and the age order inside each.
  const auto constraints = ageConstraints(graph, out.structures, &out.warnings, &out.structureNames);
  for (const auto& node : graph.series())
  {
    std::vector<AgeConstraint> mine;
    for (const auto& c : constraints)
      if (c.series == node.id)
        mine.push_back(c);
    const SeriesAgeOrder order = orderSeries(node.rocks, graph.conformableNeighbours(node.id), mine);
    SeriesOutcome series;
    series.id = node.id;
    series.rocks = order.rocks;
    series.ordered = order.ordered;
    series.parent = node.parent;
    series.unconformity = node.unconformity;
    series.message = order.message;
    if (order.contradictory)
      out.errors.push_back({ "contradictory-structures", std::nullopt,
        "series " + std::to_string(node.id) + ": " + order.message });
    out.series.push_back(std::move(series));
  }
  applyColumn(doc, out);
  for (const auto& series : out.series)
  {
    if (!series.ordered)
      out.warnings.push_back("series " + std::to_string(series.id) + " is not ordered: " +
        series.message + "; no solid is built for it");
    else if (!series.message.empty())
      out.warnings.push_back("series " + std::to_string(series.id) + ": " + series.message);
    for (std::size_t k = 0; k < series.rocks.size(); ++k)
    {
      RockOutcome rock;
      rock.name = series.rocks[k];
      rock.series = series.id;
      if (series.ordered)
        rock.age = static_cast<int>(k);
      out.rocks.push_back(rock);
    }
  }
  return out;
}

namespace
{
json point(const Point2& p)
{
  return json::array({ p.x(), p.y() });
}

json polyline(const Polyline2& points)
{
  json out = json::array();
  for (const auto& p : points)
    out.push_back(point(p));
  return out;
}

template <typename T>
json optionalJson(const std::optional<T>& v)
{
  return v ? json(*v) : json(nullptr);
}

json structureFields(const Structure& st)
{
  json j = { { "type", structureTypeName(st.type) } };
  switch (st.type)
  {
    case StructureType::DipStrike:
      j["at"] = point(st.at);
      j["dip"] = st.dip;
      j["dip_direction"] = st.dipDirection;
      break;
    case StructureType::Anticline:
    case StructureType::Syncline:
      j["trace"] = polyline(st.trace);
      j["limb_dip"] = st.limbDip;
      break;
    case StructureType::Dome:
    case StructureType::Basin:
      j["at"] = point(st.at);
      j["limb_dip"] = st.limbDip;
      break;
    case StructureType::NormalFault:
    case StructureType::ReverseFault:
      j["trace"] = polyline(st.trace);
      j["dip"] = st.dip;
      j["hanging_wall"] = sideName(st.hangingWall);
      if (st.throwValue)
        j["throw"] = *st.throwValue;
      break;
  }
  return j;
}
}

json interpretationReport(const MapInterpretation& in)
{
  json report;
  json strokes = json::array();
  for (const auto& s : in.strokes)
  {
    json j = { { "index", s.index }, { "pen", penName(s.pen) }, { "accepted", s.accepted } };
    if (!s.accepted)
    {
      j["rule"] = s.rule;
      j["message"] = s.message;
    }
    if (s.pen == Pen::Contact)
      j["rock"] = s.rock;
    strokes.push_back(j);
  }
  report["strokes"] = strokes;
  json rocks = json::array();
  for (const auto& r : in.rocks)
    rocks.push_back({ { "name", r.name }, { "series", r.series }, { "age", optionalJson(r.age) } });
  report["rocks"] = rocks;
  json series = json::array();
  for (const auto& s : in.series)
  {
    json j = { { "id", s.id }, { "rocks", s.rocks }, { "ordered", s.ordered },
      { "parent", optionalJson(s.parent) }, { "unconformity", optionalJson(s.unconformity) } };
    if (!s.message.empty())
      j["message"] = s.message;
    series.push_back(j);
  }
  report["series"] = series;
  json symbols = json::array();
  for (const auto& s : in.symbols)
  {
    json j = structureFields(s.structure);
    if (s.dipMissing)
      j["dip"] = nullptr;
    j["strokes"] = s.strokes;
    if (s.score)
      j["score"] = *s.score;
    symbols.push_back(j);
  }
  report["symbols"] = symbols;
  json unrecognized = json::array();
  for (const auto& u : in.unrecognized)
    unrecognized.push_back(
      { { "strokes", u.strokes }, { "best", optionalJson(u.best) }, { "score", optionalJson(u.score) } });
  report["unrecognized"] = unrecognized;
  json faults = json::array();
  for (const auto& f : in.faults)
  {
    json j = structureFields(f.structure);
    j["source"] = f.source;
    j["throw"] = f.throwValue;
    faults.push_back(j);
  }
  report["faults"] = faults;
  json errors = json::array();
  for (const auto& e : in.errors)
  {
    json j = { { "rule", e.rule }, { "message", e.message } };
    if (e.stroke)
      j["stroke"] = *e.stroke;
    errors.push_back(j);
  }
  report["errors"] = errors;
  report["warnings"] = in.warnings;
  return report;
}
}
