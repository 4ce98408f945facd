// Recognition of a map symbol from its strokes (symbols.md): the fixed
// part's features (SymbolFeatures.h) matched against templates of the seven
// symbols by the paper's distance
//
//   D_t = 0.273 |v_t - v|^2 + 0.273 |r_t - r|^2 + 0.454 (|i_t - i|^2 + 3.0 |n_t - n|)
//
// and the symbol taken as the template of least D_t unless every D_t > 21
// (then unrecognized, with its best candidate and score).
//
// Two recognizers share the features and the distance:
// - `paper()`: one template per symbol, its canonical drawing, in the
//   paper's PCA frame: the baseline.
// - `standard()` (what GeoSketch uses): several templates per symbol (barb
//   angles of 22, 30 and 38 degrees; inward arrows with the shaft drawn
//   across or in halves; two or three teeth, open or closed), only the
//   symbols of the group's kind (with a base stroke: folds and faults;
//   without: dip-strike, dome and basin), a cross (dome, basin) aligned
//   to its own arms rather than to PCA's axis, which a cross does not have,
//   and the crossings of 64 horizontal lines beside the vertical ones' in
//   the profile term. D_t so chooses the symbol; whether it is one at all
//   is decided by how near its ink lies to the chosen symbol's templates
//   (symbolInkDistance at most InkAcceptance), a test a scribble fails
//   where its crossings happen to resemble a template's.
//
// What a recognized symbol yields is read from the template's frame mapped
// onto the sketch's: the dip-strike's dip direction (the tick's side), the
// point a dip-strike, dome or basin stands at; for folds and faults the
// trace is the base stroke, and a fault's hanging wall is the side of the
// trace its fixed part is on.
#pragma once

#include "MapDocument.h"
#include "SymbolDrawings.h"
#include "SymbolFeatures.h"

#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
struct SymbolTemplate
{
  StructureType type = StructureType::DipStrike;
  std::string variant;
  SymbolFeatures features;
  /// The local frame's +y and +x (SymbolDrawings.h) in the template's
  /// aligned frame.
  Point2 up = Point2(0, 1), along = Point2(1, 0);
  /// The local frame's origin in the template's aligned frame.
  Point2 origin = Point2::Zero();
};

struct SymbolCandidate
{
  StructureType type = StructureType::DipStrike;
  double distance = 0.0;
};

struct RecognizedSymbol
{
  bool recognized = false;
  StructureType type = StructureType::DipStrike; // the best candidate
  double score = 0.0;                            // its distance D_t
  /// The standard recognizer: its ink's distance to the nearest template of
  /// its type (of the symbol's size); 0 from the paper's.
  double inkDistance = 0.0;
  std::string variant;                           // the template's
  /// The best distance per symbol, least first.
  std::vector<SymbolCandidate> candidates;
  Point2 at = Point2::Zero();      // the local origin on the map
  double dipDirection = 0.0;       // dip-strike: azimuth of the tick's side
  Side hangingWall = Side::Unspecified; // faults, of the trace's direction
  Polyline2 trace;                 // folds and faults: the base stroke
};

class SymbolRecognizer
{
public:
  /// The paper's threshold on D_t.
  static constexpr double Threshold = 21.0;
  /// The standard recognizer's: the ink distance (symbolInkDistance) to
  /// the nearest template of the chosen symbol, in units of the symbol's
  /// size.
  static constexpr double InkAcceptance = 0.042;

  /// The paper's recognizer: one canonical template per symbol.
  static const SymbolRecognizer& paper();
  /// GeoSketch's recognizer (see above).
  static const SymbolRecognizer& standard();

  /// Recognizes a fixed part (the group's `symbol` strokes) with its base
  /// stroke (null: none). Throws std::invalid_argument for a fixed part
  /// with no length.
  RecognizedSymbol recognize(const std::vector<Polyline2>& fixedPart, const Polyline2* base) const;

  /// The paper's distance between features and a template.
  static double distance(const SymbolFeatures& sketch, const SymbolFeatures& templ);

  const std::vector<SymbolTemplate>& templates() const { return Templates; }

private:
  SymbolRecognizer(std::vector<SymbolTemplate> templates, SymbolFeatureOptions options, bool kindsApart, double inkThreshold);

  std::vector<SymbolTemplate> Templates;
  SymbolFeatureOptions Options;
  bool KindsApart = false; // only templates with a base stroke when the group has one, and only without when not
  double InkThreshold = 0; // > 0: accept by the ink distance, not by D_t
};
}
