// Interpretation of a whole map document: contacts graph, series tree, age
// order, symbols and faults; the `geosketch interpret` report (cli.md).
#pragma once

#include "ContactGraph.h"
#include "MapDocument.h"
#include "SymbolInterpretation.h"

#include <nlohmann/json_fwd.hpp>

#include <functional>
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
  /// A recognized symbol that needs a dip and has none read (no angle
  /// strokes, or unreadable): reported, not used.
  bool dipMissing = false;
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
  /// What the model is made of: the document's structures, in order, then
  /// those of the recognized symbols (with their dips), in drawing order.
  std::vector<Structure> structures;
  /// Each one's name in messages: "structure k" (the document's), or
  /// "symbol strokes i..j".
  std::vector<std::string> structureNames;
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

/// Reads one group of symbol strokes of the document (SymbolInterpretation.h).
using SymbolReader = std::function<InterpretedSymbol(const MapDocument&, const SymbolGroup&)>;

/// interpretSymbolGroup with the shipped angle reader (readHandwrittenAngle).
InterpretedSymbol readSymbolGroup(const MapDocument& document, const SymbolGroup& group);

/// The interpretation of a document whose contacts graph is made: its
/// strokes' outcomes (one per stroke) and the graph after all of them; its
/// symbol groups read by `readSymbol`.
MapInterpretation interpretWithGraph(const MapDocument& document, std::vector<StrokeOutcome> outcomes,
  std::shared_ptr<ContactGraph> graph, const SymbolReader& readSymbol = readSymbolGroup);

/// The report of cli.md ("interpret report"), plus a "warnings" array.
nlohmann::json interpretationReport(const MapInterpretation& interpretation);
}
