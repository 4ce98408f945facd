// A map being sketched: the object a sketching application (and a
// pipeline that follows the pen) drives. It holds the document, its
// interpretation (the contacts graph), its geologic model and, at a
// resolution when one is set, the rock solids, and keeps them up to date
// one change at a time: a stroke or a structure added, removed or
// replaced, each undone and redone.
//
// Only what a change touches is redone (MapInterpreter, GeologicModeller,
// ModelSampler, RockMesher): the contacts graph from the stroke that
// changed, the series and faults whose constraints changed, the samples of
// the functions that changed, the solids of the rocks whose functions
// changed. After any sequence of changes the interpretation, model and
// solids are exactly those a build of the document gives.
//
// A contact stroke that breaks a geologic rule stays in the document, as
// in a saved sketch, and changes nothing but its own outcome (which says
// the rule): the document is the pen's record, and a build of it rejects
// the stroke again. An application that wants it gone removes it.
#pragma once

#include "MapModeller.h"
#include "ModelSampler.h"
#include "ParallelFor.h"
#include "RockMesher.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
/// What one change did.
struct SketchChange
{
  enum class Kind
  {
    AddStroke,
    RemoveStroke,
    ReplaceStroke,
    AddStructure,
    RemoveStructure,
    ReplaceStructure,
    SetColumn, // the stratigraphic column (map-sketch.md "column")
    SetRock    // a rock's legend entry (its colour, pattern, thickness)
  };
  Kind kind = Kind::AddStroke;
  int index = 0;       // the stroke or structure (the legend entry; 0 for the column)
  bool undo = false;   // the change undone (the inverse was applied)
  bool redo = false;   // the change redone
  /// A contact stroke that breaks a rule, or a column the sketch disagrees
  /// with: false, with the rule's id and why.
  bool accepted = true;
  std::string rule;
  std::string message;
  /// The series (interpretation ids) whose function was solved again, and
  /// those that were kept; the faults (structure indices) solved again.
  std::vector<int> seriesSolved;
  std::vector<int> seriesKept;
  std::vector<int> faultsSolved;
  /// The rocks whose solids were made again, those kept, and those that
  /// have no solid any more (when solids are kept).
  std::vector<std::string> rocksRebuilt;
  std::vector<std::string> rocksKept;
  std::vector<std::string> rocksRemoved;
  /// Contact strokes inserted into the contacts graph (1 for an appended
  /// contact; the strokes after a changed one for an edit further back).
  std::size_t contactsInserted = 0;
  /// Wall time of the change, to the updated model (and solids), ms, and
  /// its parts: the interpretation, the model (solves), the samples of the
  /// functions on the grid, the rocks' meshes.
  double milliseconds = 0.0;
  double interpretationMs = 0.0, modelMs = 0.0, samplingMs = 0.0, meshingMs = 0.0;
};

struct SketchSessionOptions
{
  GeologicModelOptions model;
  /// Rock solids kept at this resolution (nodes across the box); none: no solids.
  std::optional<std::array<int, 3>> solids;
  int coarseStep = 8;
  ParallelFor parallel = sequentialFor;
};

/// The memory a session with these options works in per thread, for an
/// application to reserve at start (reserveMemory, LargeBuffer.h): 200
/// bytes per node of the solids' grid, from 16 MiB to 256 MiB (16 MiB
/// without solids). (The replay of Fig. 14 grows the process by 35 MB at
/// 50 x 50 x 18 and by 155 MB at 100 x 100 x 36, on two threads.)
std::size_t workingMemoryPerThread(const SketchSessionOptions& options);

class SketchSession
{
public:
  /// Starts from `document` as it is (its strokes, structures, observations
  /// and column; nothing to undo). Throws std::invalid_argument for a
  /// solids resolution below 2.
  explicit SketchSession(MapDocument document, SketchSessionOptions options = {});

  const MapDocument& document() const { return *Current.document; }
  const MapInterpretation& interpretation() const { return *Current.interpretation; }
  const GeologicModel& model() const { return *Current.model; }
  const GeologicModelReport& report() const { return *Current.report; }
  /// The document, interpretation and model, shared read-only.
  const MapModel& current() const { return Current; }
  /// The rock solids at the resolution set (empty without one), and the
  /// samples they were made from (null without one).
  const SharedRockSolids& solids() const { return Solids; }
  std::shared_ptr<const ModelSamples> samples() const { return Samples; }

  ///@{
  /// Strokes: `index` in [0, strokes] for insert, [0, strokes) otherwise.
  SketchChange addStroke(Stroke stroke);
  SketchChange insertStroke(int index, Stroke stroke);
  SketchChange removeStroke(int index);
  SketchChange replaceStroke(int index, Stroke stroke);
  ///@}
  ///@{
  /// Structures (map-sketch.md "structures"), alike.
  SketchChange addStructure(Structure structure);
  SketchChange removeStructure(int index);
  SketchChange replaceStructure(int index, Structure structure);
  ///@}
  /// Throw std::out_of_range for an index out of range.

  /// Sets the stratigraphic column (the series, their rocks oldest first,
  /// what each overlies; empty: the sketch alone decides). A column the
  /// sketch disagrees with (a `column-disagreement`: a series of the sketch
  /// holding rocks of two of the column's, an order the structures give
  /// otherwise, a rock left out) is refused: the change comes back not
  /// accepted, with the rule and why, and the session stays as it was.
  SketchChange setColumn(std::vector<ColumnSeries> column);
  /// Sets the legend entry of the rock `rock.name` (added when the legend
  /// has none), as a palette does: colour, pattern, thickness.
  SketchChange setRock(RockLegend rock);

  bool canUndo() const { return Done > 0; }
  bool canRedo() const { return Done < History.size(); }
  /// Undoes the last change (std::logic_error when there is none).
  SketchChange undo();
  /// Redoes the last change undone (std::logic_error when there is none).
  SketchChange redo();

  /// Keeps the solids at this resolution from now on (none: no solids),
  /// making them now.
  void setSolidsResolution(std::optional<std::array<int, 3>> resolution);

private:
  /// An edit of the document: at `index`, what was there and what is.
  struct Edit
  {
    SketchChange::Kind kind;
    int index;
    std::optional<Stroke> strokeBefore, strokeAfter;
    std::optional<Structure> structureBefore, structureAfter;
    std::vector<ColumnSeries> columnBefore = {}, columnAfter = {};
    std::optional<RockLegend> rockBefore = {}, rockAfter = {};
  };
  void apply(const Edit& edit, bool forward, MapDocument& document) const;
  SketchChange perform(const Edit& edit, bool forward);
  SketchChange record(Edit edit);
  void rebuild(MapDocument document, SketchChange* change);

  SketchSessionOptions Options;
  MapInterpreter Interpreter;
  MapModeller Modeller; // (models the interpretations Interpreter makes)
  ModelSampler Sampler;
  RockMesher Mesher;
  MapModel Current;
  std::shared_ptr<const ModelSamples> Samples;
  SharedRockSolids Solids;
  std::vector<Edit> History;
  std::size_t Done = 0; // History[0, Done) is applied
};
}
