// The sketch session of GeoSketch Studio, on a thread of its own: the
// canvas hands it each stroke as the pen lifts and goes on drawing; the
// worker applies the change to its SketchSession (the interpretation, the
// model and the coarse solids made again where the change touches them) and
// says what the sketch is now. Changes queue in order; undo and redo are
// changes too.
#pragma once

#include "MapDocument.h"
#include "MapInterpretation.h"
#include "ModelLegend.h"
#include "SketchSession.h"

#include "vtkMultiBlockDataSet.h"
#include "vtkSmartPointer.h"

#include <QMetaType>
#include <QObject>

#include <array>
#include <memory>
#include <vector>

namespace geosketch::studio
{
/// The sketch after a change: the document, its interpretation, the rock
/// solids as blocks (one per rock, in the model's colours; null when no
/// series could be modelled) and what the change did.
struct SketchState
{
  std::shared_ptr<const MapDocument> document;
  std::shared_ptr<const MapInterpretation> interpretation;
  vtkSmartPointer<vtkMultiBlockDataSet> solids;
  /// The solids cut along the sketch's cutting line (its last `cut`
  /// stroke), the part on the line's right removed; null without one.
  vtkSmartPointer<vtkMultiBlockDataSet> cutSolids;
  SketchChange change;
  bool changed = false; // false for the state at the start
  bool refined = false; // the solids at the high resolution, on demand
};

class SessionWorker : public QObject
{
  Q_OBJECT
public:
  /// The worker of a sketch starting from `document` (its strokes,
  /// structures and observations), its solids at `resolution`.
  SessionWorker(MapDocument document, std::array<int, 3> resolution);
  ~SessionWorker() override;

public Q_SLOTS:
  /// The state now (emitted as `updated`), to start from.
  void publish();
  void addStroke(const geosketch::Stroke& stroke);
  void undo();
  void redo();
  /// The dip of symbol `symbol` (an index into the interpretation's
  /// symbols, one drawn with the pen) typed in: its strokes and its angle
  /// strokes give way to the structure read, with this dip.
  void correctDip(int symbol, double dip);
  /// The state now with its solids meshed at the high resolution (until the
  /// next change).
  void refine();
  /// The stratigraphic column set (rocks dragged in the series tree): a
  /// column the sketch disagrees with is refused (the state says the rule).
  void setColumn(const std::vector<geosketch::ColumnSeries>& column);
  /// A rock's legend entry set (the palette's colour and pattern).
  void setRock(const geosketch::RockLegend& rock);
  /// Starts again from `document` (another document opened): nothing to undo.
  void reset(const geosketch::MapDocument& document);

Q_SIGNALS:
  void updated(const geosketch::studio::SketchState& state);
  /// A change that could not be made (an exception out of the kernel).
  void failed(const QString& message);

private:
  /// The session, made from the start document at the first need.
  SketchSession& session();
  /// Runs `work`, saying what it threw (`failed`) instead of throwing.
  template <class Work>
  void guarded(Work&& work);
  /// Redoes (forward) or undoes the last change, if there is one.
  void step(bool forward);
  void emitState(const SketchChange* change, bool refined = false);
  /// The model's solids at `resolution` (cut along `cutLine` when given),
  /// as blocks; null for a cut the line cannot make.
  vtkSmartPointer<vtkMultiBlockDataSet> solidsAt(
    const std::array<int, 3>& resolution, const Polyline2* cutLine, const std::vector<LegendRock>& legend) const;

  std::unique_ptr<SketchSession> Session;
  // The user's actions done and undone, each as its number of changes of
  // the session (a stroke is one).
  std::vector<int> Actions, Undone;
  // The cut solids of the last state, and what they were made of.
  vtkSmartPointer<vtkMultiBlockDataSet> CutSolids;
  std::shared_ptr<const GeologicModel> CutModel;
  std::vector<LegendRock> CutLegend;
  Polyline2 CutPoints;
  MapDocument Start;
  std::array<int, 3> Resolution;
  std::array<int, 3> RefinedResolution{ { 100, 100, 36 } };
};
}

Q_DECLARE_METATYPE(geosketch::Stroke)
Q_DECLARE_METATYPE(geosketch::MapDocument)
Q_DECLARE_METATYPE(geosketch::RockLegend)
Q_DECLARE_METATYPE(std::vector<geosketch::ColumnSeries>)
Q_DECLARE_METATYPE(geosketch::studio::SketchState)
