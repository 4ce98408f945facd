#include "SectionWorker.h"

#include "vtkLayerCakeSource.h"

#include <stdexcept>

namespace geosketch::studio
{
SectionWorker::SectionWorker(SectionDocument document)
  : Session(std::make_unique<SectionSession>(std::move(document)))
  , Source(vtkSmartPointer<vtkLayerCakeSource>::New())
{
}

SectionWorker::~SectionWorker() = default;

template <class Work>
void SectionWorker::guarded(Work&& work)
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

void SectionWorker::emitState(const SectionChange* change)
{
  SectionState state;
  state.document = std::make_shared<const SectionDocument>(Session->document());
  state.model = std::make_shared<const LayerCakeModel>(Session->model());
  // The block, from the document as a file would give it (the source builds
  // the model again: milliseconds, and the block is what a reader of the
  // saved document gets).
  Source->SetDocumentText(formatSectionDocument(*state.document).c_str());
  Source->Update();
  if (*Source->GetLastError())
    throw std::runtime_error(Source->GetLastError());
  state.block = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  state.block->ShallowCopy(Source->GetOutput()); // (its blocks are made anew by each run)
  if (change)
  {
    state.change = *change;
    state.changed = true;
  }
  state.canUndo = Session->canUndo();
  state.canRedo = Session->canRedo();
  Q_EMIT updated(state);
}

void SectionWorker::publish()
{
  guarded([&] { emitState(nullptr); });
}

void SectionWorker::addStroke(const SectionStroke& stroke)
{
  guarded(
    [&]
    {
      const SectionChange change = Session->addStroke(stroke);
      emitState(&change);
    });
}

void SectionWorker::setLayer(int layer, const SectionLayer& look)
{
  guarded(
    [&]
    {
      const SectionChange change = Session->setLayer(layer, look);
      emitState(&change);
    });
}

void SectionWorker::undo()
{
  guarded(
    [&]
    {
      const std::optional<SectionChange> change = Session->undo();
      emitState(change ? &*change : nullptr);
    });
}

void SectionWorker::redo()
{
  guarded(
    [&]
    {
      const std::optional<SectionChange> change = Session->redo();
      emitState(change ? &*change : nullptr);
    });
}

void SectionWorker::reset(const SectionDocument& document)
{
  guarded(
    [&]
    {
      Session = std::make_unique<SectionSession>(document);
      emitState(nullptr);
    });
}
}
