#include "SessionWorker.h"

#include "LargeBuffer.h"
#include "ModelLegend.h"
#include "PolylineCut.h"
#include "RockSolids.h"
#include "RockSolidBlocks.h"
#include "SMPParallelFor.h"
#include "SymbolGroups.h"

#include <algorithm>
#include <optional>

#include <exception>

namespace geosketch::studio
{
SessionWorker::SessionWorker(MapDocument document, std::array<int, 3> resolution)
  : Start(std::move(document))
  , Resolution(resolution)
{
}

SessionWorker::~SessionWorker() = default;

SketchSession& SessionWorker::session()
{
  if (!Session)
  {
    SketchSessionOptions options;
    options.solids = Resolution;
    options.parallel = smpFor;
    // (The pen answered at full speed from the first stroke: the
    // session's working memory taken from the system once, LargeBuffer.h.)
    reserveMemory(workingMemoryPerThread(options), smpFor);
    Session = std::make_unique<SketchSession>(Start, options);
  }
  return *Session;
}

template <class Work>
void SessionWorker::guarded(Work&& work)
{
  try
  {
    work();
  }
  catch (const std::exception& e)
  {
    Q_EMIT failed(QString::fromStdString(e.what()));
  }
}

void SessionWorker::publish()
{
  guarded(
    [&]
    {
      session();
      emitState(nullptr);
    });
}

void SessionWorker::addStroke(const Stroke& stroke)
{
  guarded(
    [&]
    {
      const SketchChange change = session().addStroke(stroke);
      Actions.push_back(1);
      Undone.clear();
      emitState(&change);
    });
}

void SessionWorker::correctDip(int symbol, double dip)
{
  guarded(
    [&]
    {
      SketchSession& s = session();
      const MapInterpretation& interpretation = s.interpretation();
      if (symbol < 0 || symbol >= static_cast<int>(interpretation.symbols.size()) ||
        interpretation.symbols[static_cast<std::size_t>(symbol)].strokes.empty())
      {
        emitState(nullptr); // (no such drawn symbol: nothing changes)
        return;
      }
      const SymbolOutcome read = interpretation.symbols[static_cast<std::size_t>(symbol)];
      std::vector<int> strokes = read.strokes;
      for (const SymbolGroup& g : groupSymbolStrokes(s.document().strokes))
        if (g.strokes == read.strokes)
          strokes.insert(strokes.end(), g.angleStrokes.begin(), g.angleStrokes.end());
      std::sort(strokes.rbegin(), strokes.rend());
      for (int i : strokes)
        s.removeStroke(i);
      Structure typed = read.structure;
      typed.dip = dip;
      const SketchChange change = s.addStructure(typed);
      // (One action: undone and redone at once.)
      Actions.push_back(static_cast<int>(strokes.size()) + 1);
      Undone.clear();
      emitState(&change);
    });
}

void SessionWorker::setColumn(const std::vector<ColumnSeries>& column)
{
  guarded(
    [&]
    {
      const SketchChange change = session().setColumn(column);
      if (change.accepted) // (a refused column is not in the session's history)
      {
        Actions.push_back(1);
        Undone.clear();
      }
      emitState(&change);
    });
}

void SessionWorker::setRock(const RockLegend& rock)
{
  guarded(
    [&]
    {
      const SketchChange change = session().setRock(rock);
      Actions.push_back(1);
      Undone.clear();
      emitState(&change);
    });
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
  guarded(
    [&]
    {
      SketchSession& s = session();
      std::vector<int>& from = forward ? Undone : Actions;
      std::vector<int>& to = forward ? Actions : Undone;
      if (from.empty())
      {
        emitState(nullptr); // (nothing to undo or redo: the state as it is)
        return;
      }
      // A user's action may be several changes of the session (a dip typed
      // in): all of them at once.
      const int changes = from.back();
      from.pop_back();
      std::optional<SketchChange> last;
      for (int k = 0; k < changes && (forward ? s.canRedo() : s.canUndo()); ++k)
        last = forward ? s.redo() : s.undo();
      to.push_back(changes);
      emitState(last ? &*last : nullptr);
    });
}

vtkSmartPointer<vtkMultiBlockDataSet> SessionWorker::solidsAt(
  const std::array<int, 3>& resolution, const Polyline2* cutLine, const std::vector<LegendRock>& legend) const
{
  try
  {
    std::optional<PolylineCut> cut;
    RockSolidsOptions options;
    options.nx = resolution[0], options.ny = resolution[1], options.nz = resolution[2];
    if (cutLine)
    {
      cut.emplace(*cutLine);
      options.cut = [&cut](const Point3& x, Eigen::Vector3d* g) { return cut->value(x, g); };
    }
    SharedRockSolids shared;
    for (RockSolid& solid : rockSolids(Session->model(), options, smpFor))
      shared.push_back(std::make_shared<const RockSolid>(std::move(solid)));
    auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    rockSolidBlocks(shared, legend, blocks);
    return blocks;
  }
  catch (const std::invalid_argument&)
  {
    return nullptr; // (a line the cut refuses: two equal points)
  }
}

void SessionWorker::reset(const MapDocument& document)
{
  Session.reset();
  CutSolids = nullptr;
  CutModel = nullptr;
  Actions.clear();
  Undone.clear();
  Start = document;
  publish();
}

void SessionWorker::refine()
{
  guarded(
    [&]
    {
      session();
      emitState(nullptr, true);
    });
}

void SessionWorker::emitState(const SketchChange* change, bool refined)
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
      auto sameLegend = [&]
      {
        if (CutLegend.size() != legend.size())
          return false;
        for (std::size_t k = 0; k < legend.size(); ++k)
          if (CutLegend[k].name != legend[k].name || CutLegend[k].color != legend[k].color)
            return false;
        return true;
      };
      const bool same = CutSolids && CutModel == Session->current().model && CutPoints == line->points && sameLegend();
      if (!same)
      {
        CutSolids = solidsAt(Resolution, &line->points, legend);
        CutModel = Session->current().model;
        CutPoints = line->points;
        CutLegend = legend;
      }
      state.cutSolids = CutSolids;
    }
    if (refined)
    {
      // On demand: the model meshed at the high resolution, and cut so.
      state.solids = solidsAt(RefinedResolution, nullptr, legend);
      state.cutSolids = line && line->points.size() >= 2 ? solidsAt(RefinedResolution, &line->points, legend) : nullptr;
      state.refined = true;
    }
  }
  if (change)
  {
    state.change = *change;
    state.changed = true;
  }
  Q_EMIT updated(state);
}
}
