// Interprets a map document (MapInterpretation.h) and keeps the contacts
// graph as it was after its strokes: interpreting again after a change, it
// starts from the graph as it was before the first stroke that changed
// and inserts only the strokes from there on. Appending a stroke inserts
// that stroke alone; removing the last goes back to the graph before it.
// The rest of the interpretation (series, age order, symbols, the column)
// is made again from the graph each time: it is fast next to the graph. A
// group of symbol strokes read before (the same strokes, pens and points,
// its angle strokes too) is not recognized and its angle not read again.
//
// A stroke is the same when its index, pen, points, zoom, side and rock
// (named or made) are, and the map's frame and base rock are the same. The
// interpretation is exactly interpretMap's of the same document.
//
// The graphs kept are copies (ContactGraph's copy constructor, about a
// tenth of building one), after each stroke inserted (after every k-th when
// more than KeptGraphs are inserted at once), at most KeptGraphs of them;
// an interpreter made with `keep` off keeps none (interpretMap). The graph
// of a result is the one kept after its last stroke: the next
// interpretation copies it before inserting into it. Not thread-safe: one
// interpretation at a time, and a graph is queried by one thread at a time
// (queries mark the edges they visit), the interpreter's too.
#pragma once

#include "MapInterpretation.h"

#include <memory>
#include <vector>

namespace geosketch
{
class MapInterpreter
{
public:
  explicit MapInterpreter(bool keep = true);

  MapInterpretation interpret(const MapDocument& document);

  /// What the last interpretation inserted and what it kept.
  struct Statistics
  {
    std::size_t contactsInserted = 0; // contact strokes inserted into a graph
    std::size_t contactsKept = 0;     // contact strokes whose graph was kept
    std::size_t symbolsRead = 0;      // symbol groups recognized (and their angles read)
    std::size_t symbolsKept = 0;      // symbol groups as read before
  };
  const Statistics& lastInterpretation() const { return Last; }
  /// Forgets the graphs kept.
  void clear();

  /// Graphs kept at most (the latest ones, and earlier ones spread out).
  static constexpr std::size_t KeptGraphs = 64;

private:
  /// One stroke as the graph took it.
  struct Step
  {
    Pen pen = Pen::Contact;
    Polyline2 points;
    std::optional<double> zoom;
    Side side = Side::Unspecified;
    StrokeOutcome outcome;
    /// The graph after this stroke (kept for some steps only).
    std::shared_ptr<const ContactGraph> after;
  };
  bool Keep = true;
  MapFrame Frame;
  std::vector<Step> Steps;
  /// The symbol groups read last time.
  SymbolGroupReader Symbols;
  Statistics Last;
};
}
