// The canonical drawings of the seven map symbols (symbols.md of the
// specification), as strokes in the symbol's local frame: what the
// recognizer's templates are made of, and what a test or the sketching
// application draws for a recognized symbol.
//
// The local frame: L = 1 is the symbol's size. For a fold or a fault the x
// axis runs along the base stroke (the trace, drawn from -x to +x along
// y = 0); the +y side is the limb the arrows of an anticline point to, the
// ball's side of a normal fault and the teeth's side of a reverse fault
// (the hanging wall). For a dip-strike the strike line runs along x and the
// dip tick points to +y (the dip direction). Dome and basin are centred on
// the origin.
#pragma once

#include "Geometry2.h"
#include "MapDocument.h"

#include <vector>

namespace geosketch
{
/// How a symbol is drawn, where the specification allows several ways.
struct SymbolStyle
{
  /// Arrowheads: one stroke (a "V" of two segments), two short strokes, or
  /// one stroke with the shaft (the shaft drawn on into one barb and back
  /// into the other).
  enum class Arrowhead
  {
    OneStroke,
    TwoStrokes,
    WithShaft
  };
  Arrowhead arrowhead = Arrowhead::OneStroke;
  int teeth = 3;             // reverse fault: 2 or 3
  bool closedTeeth = true;   // a tooth's base drawn along the trace
  double barbAngle = 30.0;   // degrees between a barb and its shaft (20-40)
  double barbLength = 0.2;   // a barb's length (of L)
  /// Syncline and basin: each inward arrow's shaft drawn from the end to
  /// its tip (the shaft not drawn across the centre).
  bool splitShaft = false;
  /// Normal fault: the ball drawn as a stroke of its own (else the bar
  /// goes on into it).
  bool ballApart = false;
};

/// The symbol's fixed part (pen `symbol`) in its local frame.
std::vector<Polyline2> symbolFixedPart(StructureType type, const SymbolStyle& style = {});

/// The base stroke of a fold or a fault in the local frame (along y = 0,
/// from x = -length / 2 to +length / 2); empty for the others.
Polyline2 symbolBaseStroke(StructureType type, double length = 2.0);

/// A structure drawn as its symbol on the map, `size` map units across (the
/// clean template an application draws for a recognized symbol, or a sketch
/// of a typed structure): the fixed part at the structure's place and
/// orientation, and for folds and faults the trace as the base stroke.
/// A dip-strike stands at `at` with its tick toward the dip direction; a
/// fold's or fault's fixed part stands at the middle of the trace's length,
/// across it there (a fault's on the hanging wall's side); a dome or basin
/// is centred on `at`.
struct SymbolStrokes
{
  std::vector<Polyline2> fixedPart;
  Polyline2 base;
};
SymbolStrokes symbolStrokes(const Structure& structure, double size, const SymbolStyle& style = {});

/// Whether a symbol of this type has a base stroke (folds and faults).
bool symbolHasBaseStroke(StructureType type);

/// Whether a symbol of this type needs a handwritten dip (dip-strike and
/// both faults).
bool symbolNeedsDip(StructureType type);
}
