// Interpretation of a whole map document: contacts graph, series tree, age
// order, symbols and faults; the `geosketch interpret` report (cli.md).
#pragma once

#include "ContactGraph.h"
#include "MapDocument.h"

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
struct StrokeOutcome
{
  int index = 0;
  Pen pen = Pen::Contact;
  bool accepted = true;
  std::string rule;
  std::string message;
  std::string rock; // contacts: the rock of the region it closed (named or made)
};

struct RockOutcome
{
  std::string name;
  int series = 0;
  std::optional<int> age; // 0 = oldest in its series; empty when unordered
};

struct SeriesOutcome
{
  int id = 0;
  std::vector<std::string> rocks; // oldest first when ordered
  bool ordered = false;
  std::optional<int> parent;
  std::optional<int> unconformity;
  std::string message;
};

struct SymbolOutcome
{
  Structure structure;
  std::vector<int> strokes; // empty for explicit structures
  std::optional<double> score;
};

struct UnrecognizedSymbol
{
  std::vector<int> strokes;
  std::optional<std::string> best;
  std::optional<double> score;
};

struct FaultOutcome
{
  Structure structure;
  std::string source; // "structure" or "symbol"
  double throwValue = 0.0;
};

struct InterpretationError
{
  std::string rule;
  std::optional<int> stroke;
  std::string message;
};

struct MapInterpretation
{
  std::vector<StrokeOutcome> strokes;
  std::vector<RockOutcome> rocks;
  std::vector<SeriesOutcome> series;
  std::vector<SymbolOutcome> symbols;
  std::vector<UnrecognizedSymbol> unrecognized;
  std::vector<FaultOutcome> faults;
  std::vector<InterpretationError> errors;
  std::vector<std::string> warnings;
  std::shared_ptr<ContactGraph> graph;
};

/// Inserts the contact strokes into a new contacts graph in drawing order:
/// each is super-sampled at the spacing its zoom gives, filtered (reverse
/// Chaikin, four times), given its rock (or a new name) and tested against
/// the rules. `outcomes` gets one entry per stroke (all pens). Made names
/// avoid `reservedNames` (the legend) and every name a stroke uses.
std::shared_ptr<ContactGraph> buildContactGraph(const MapFrame& map,
  const std::vector<Stroke>& strokes, std::vector<StrokeOutcome>& outcomes,
  const std::vector<std::string>& reservedNames = {});

/// Interprets the document (a MapInterpreter that keeps nothing). Never
/// throws for rule violations: they become rejected strokes and errors; the
/// rest of the map is still interpreted.
MapInterpretation interpretMap(const MapDocument& document);

/// The names of the rocks of unnamed contact strokes, per stroke (empty
/// for other strokes and named contacts): the sequence A, B, ... past every
/// name the legend, the base rock and the strokes use.
std::vector<std::string> madeRockNames(const MapDocument& document);

/// The interpretation of a document whose contacts graph is made: its
/// strokes' outcomes (one per stroke) and the graph after all of them.
MapInterpretation interpretWithGraph(const MapDocument& document, std::vector<StrokeOutcome> outcomes,
  std::shared_ptr<ContactGraph> graph);

/// The report of cli.md ("interpret report"), plus a "warnings" array.
nlohmann::json interpretationReport(const MapInterpretation& interpretation);
}
