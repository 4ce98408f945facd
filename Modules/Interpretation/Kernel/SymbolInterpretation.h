// One group of symbol strokes (SymbolGroups.h) read into what it yields
// (map-sketch.md "Symbol strokes"): recognized by the standard recognizer
// (SymbolRecognizer.h) from its `symbol` strokes and its `base` stroke, and
// given its dip from the `angle` strokes after it (HandwrittenAngle.h)
// where the symbol needs one. A group at a time, so that an application
// can redraw a symbol as soon as the pen lifts.
//
// A group that matches no template is unrecognized, with its best candidate
// and score, and yields nothing. A recognized symbol that needs a dip and has
// no angle strokes, or whose angle cannot be read (or lies outside 0-90), is
// reported with its dip missing and yields nothing either: a dip is never
// made up. A group of more than one base stroke takes the first and says so.
//
// A fold's or fault's trace is its base stroke simplified (Douglas-Peucker)
// to within TraceTolerance of the map's diagonal: the pen's jitter is not
// the geologist's trace, and the surfaces fitted to a trace take a
// constraint per segment.
#pragma once

#include "HandwrittenAngle.h"
#include "MapDocument.h"
#include "SymbolGroups.h"
#include "SymbolRecognizer.h"

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
using AngleReaderFunction = std::function<AngleReading(const std::vector<Polyline2>&)>;

/// How far a simplified trace may leave its base stroke, of the map's diagonal.
constexpr double TraceTolerance = 0.0025;

struct InterpretedSymbol
{
  SymbolGroup group;
  RecognizedSymbol recognition;
  /// What the symbol yields (recognized, with its dip where it needs one).
  std::optional<Structure> structure;
  /// The reading of its angle strokes, when it needs a dip and has them.
  std::optional<AngleReading> angle;
  std::vector<std::string> warnings;
};

/// Reads symbol groups and keeps what it read: a group read again with the
/// same strokes (indices, pens and points, its angle strokes too) is given
/// as read before. What a pass (one interpretation) did not ask for is
/// forgotten when the next pass starts. Not thread-safe.
class SymbolGroupReader
{
public:
  /// `readAngle`: the angle reader (readHandwrittenAngle by default).
  explicit SymbolGroupReader(AngleReaderFunction readAngle = {});
  /// Starts a pass: the groups read before it are kept until it ends.
  void beginPass();
  InterpretedSymbol read(const MapDocument& document, const SymbolGroup& group);
  /// Groups read in this pass, and groups given as read before.
  std::size_t readInPass() const { return Read; }
  std::size_t keptInPass() const { return Kept; }

private:
  AngleReaderFunction ReadAngle;
  std::map<std::vector<double>, InterpretedSymbol> Before, Now;
  std::size_t Read = 0, Kept = 0;
};

/// Reads one group of `strokes` (the document's, by index) of a map with
/// this frame. `readAngle`:
/// the angle reader (readHandwrittenAngle); its std::runtime_error (no
/// model to read with) becomes the dip's problem. Throws
/// std::invalid_argument for a group with an index outside `strokes`.
InterpretedSymbol interpretSymbolGroup(const std::vector<Stroke>& strokes, const SymbolGroup& group, const MapFrame& map,
  const AngleReaderFunction& readAngle);
}
