// The section session of GeoSketch Studio, on a thread of its own: the
// canvas hands it each operation as the pen lifts (and the layer table each
// layer's look) and goes on drawing; the worker applies the change to its
// SectionSession, builds the textured block (vtkLayerCakeSource) and says
// what the sketch is now. Changes queue in order; undo and redo are changes
// too.
#pragma once

#include "SectionSession.h"

#include "vtkMultiBlockDataSet.h"
#include "vtkSmartPointer.h"

#include <QMetaType>
#include <QObject>

#include <memory>

class vtkLayerCakeSource;

namespace geosketch::studio
{
/// The section after a change: the document, its layer-cake model, the
/// block (vtkLayerCakeSource's output: "layers" and "drawings") and what
/// the change did.
struct SectionState
{
  std::shared_ptr<const SectionDocument> document;
  std::shared_ptr<const LayerCakeModel> model;
  vtkSmartPointer<vtkMultiBlockDataSet> block;
  SectionChange change;
  bool changed = false; // false for the state at the start
  bool canUndo = false, canRedo = false;
};

class SectionWorker : public QObject
{
  Q_OBJECT
public:
  explicit SectionWorker(SectionDocument document);
  ~SectionWorker() override;

public Q_SLOTS:
  /// The state now (emitted as `updated`), to start from.
  void publish();
  void addStroke(const geosketch::SectionStroke& stroke);
  void setLayer(int layer, const geosketch::SectionLayer& look);
  void undo();
  void redo();
  /// Starts again from `document` (another document opened): nothing to undo.
  void reset(const geosketch::SectionDocument& document);

Q_SIGNALS:
  void updated(const geosketch::studio::SectionState& state);
  /// A change that could not be made (an exception out of the kernel).
  void failed(const QString& message);

private:
  template <class Work>
  void guarded(Work&& work);
  void emitState(const SectionChange* change);

  std::unique_ptr<SectionSession> Session;
  vtkSmartPointer<vtkLayerCakeSource> Source;
};
}

Q_DECLARE_METATYPE(geosketch::SectionDocument)
Q_DECLARE_METATYPE(geosketch::SectionLayer)
Q_DECLARE_METATYPE(geosketch::studio::SectionState)
