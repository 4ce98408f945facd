#include "SessionWorker.h"

#include "ModelLegend.h"
#include "PolylineCut.h"
#include "RockSolids.h"
#include "RockSolidBlocks.h"
#include "SMPParallelFor.h"

#include <chrono>
#include <exception>

namespace geosketch::studio
{
SessionWorker::SessionWorker(MapDocument document, std::array<int, 3> resolution)
  : Start(std::move(document))
  , Resolution(resolution)
{
}

SessionWorker::~SessionWorker() = default;

void SessionWorker::publish()
{
  try
  {
    if (!Session)
    {
      SketchSessionOptions options;
      options.solids = Resolution;
      options.parallel = smpFor;
      Session = std::make_unique<SketchSession>(Start, options);
    }
    emitState(nullptr);
  }
  catch (const std::exception& e)
  {
    Q_EMIT failed(QString::fromStdString(e.what()));
  }
}

void SessionWorker::addStroke(const Stroke& stroke)
{
  try
  {
    if (!Session)
      publish();
    const SketchChange change = Session->addStroke(stroke);
    emitState(&change);
  }
  catch (const std::exception& e)
  {
    Q_EMIT failed(QString::fromStdString(e.what()));
  }
}

void SessionWorker::undo()
{
  step(false);
}

void SessionWorker::redo()
{
  step(true);
}

void SessionWorker::step(bool forward)
{
  try
  {
    if (!Session)
      publish();
    if (forward ? Session->canRedo() : Session->canUndo())
    {
      const SketchChange change = forward ? Session->redo() : Session->undo();
      emitState(&change);
    }
    else
      emitState(nullptr); // (nothing to undo or redo: the state as it is)
  }
  catch (const std::exception& e)
  {
    Q_EMIT failed(QString::fromStdString(e.what()));
  }
}

void SessionWorker::emitState(const SketchChange* change)
{
  SketchState state;
  state.document = Session->current().document;
  state.interpretation = Session->current().interpretation;
  if (Session->current().anythingBuilt())
  {
    const std::vector<LegendRock> legend = modelLegend(Session->document(), Session->interpretation(), Session->model());
    state.solids = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    rockSolidBlocks(Session->solids(), legend, state.solids);
    // The cut along the sketched line: the model's solids made again with
    // the line's vertical surface as a face (kept while the line and the
    // model stay).
    const std::optional<CutLine> line = Session->document().cutLine();
    if (line && line->points.size() >= 2)
    {
      const bool same = CutSolids && CutModel == Session->current().model && CutPoints == line->points;
      if (!same)
      {
        try
        {
          const PolylineCut cut(line->points);
          RockSolidsOptions options;
          options.nx = Resolution[0], options.ny = Resolution[1], options.nz = Resolution[2];
          options.cut = [&cut](const Point3& x, Eigen::Vector3d* g) { return cut.value(x, g); };
          SharedRockSolids shared;
          for (RockSolid& solid : rockSolids(Session->model(), options, smpFor))
            shared.push_back(std::make_shared<const RockSolid>(std::move(solid)));
          CutSolids = vtkSmartPointer<vtkMultiBlockDataSet>::New();
          rockSolidBlocks(shared, legend, CutSolids);
          CutModel = Session->current().model;
          CutPoints = line->points;
        }
        catch (const std::invalid_argument&)
        {
          CutSolids = nullptr; // (a line the cut refuses: two equal points)
        }
      }
      state.cutSolids = CutSolids;
    }
  }
  if (change)
  {
    state.change = *change;
    state.changed = true;
    state.milliseconds = change->milliseconds;
  }
  state.canUndo = Session->canUndo();
  state.canRedo = Session->canRedo();
  Q_EMIT updated(state);
}
}
