#include "SectionSession.h"

#include <stdexcept>

namespace geosketch
{
namespace
{
constexpr int MostLayers = 1000;
}

SectionSession::SectionSession(SectionDocument start)
  : Document(std::move(start))
  , Model(buildLayerCake(Document))
{
}

SectionLayer SectionSession::layer(int layer) const
{
  if (layer >= 0 && layer < static_cast<int>(Document.layers.size()))
    return Document.layers[static_cast<std::size_t>(layer)];
  return SectionLayer{};
}

SectionChange SectionSession::outcomeOfStroke(int index) const
{
  SectionChange c;
  c.kind = SectionChange::Kind::AddStroke;
  c.index = index;
  for (const SectionStrokeOutcome& o : Model.strokes)
    if (o.index == index)
    {
      c.accepted = o.accepted;
      c.rule = o.rule;
      c.message = o.message;
    }
  return c;
}

SectionChange SectionSession::apply(const Edit& edit, bool forward)
{
  SectionChange c;
  switch (edit.kind)
  {
    case SectionChange::Kind::AddStroke:
      if (forward)
        Document.strokes.push_back(edit.stroke);
      else
        Document.strokes.pop_back();
      // (The operations depend on all before them: the model is built
      // again, in milliseconds for a hand-drawn section.)
      Model = buildLayerCake(Document);
      if (forward)
        c = outcomeOfStroke(static_cast<int>(Document.strokes.size()) - 1);
      else
        c.index = static_cast<int>(Document.strokes.size()); // (the stroke taken away)
      break;
    case SectionChange::Kind::SetLayer:
      if (forward)
      {
        if (Document.layers.size() <= static_cast<std::size_t>(edit.layer))
          Document.layers.resize(static_cast<std::size_t>(edit.layer) + 1);
        Document.layers[static_cast<std::size_t>(edit.layer)] = edit.after;
      }
      else
      {
        Document.layers[static_cast<std::size_t>(edit.layer)] = edit.before;
        Document.layers.resize(edit.layersBefore);
      }
      // (A layer's look does not change the model's geometry.)
      c.kind = SectionChange::Kind::SetLayer;
      c.index = edit.layer;
      break;
  }
  return c;
}

SectionChange SectionSession::addStroke(SectionStroke stroke)
{
  History.resize(Done);
  Edit e;
  e.kind = SectionChange::Kind::AddStroke;
  e.stroke = std::move(stroke);
  History.push_back(std::move(e));
  ++Done;
  return apply(History.back(), true);
}

SectionChange SectionSession::setLayer(int layer, SectionLayer look)
{
  if (layer < 0 || layer > MostLayers)
    throw std::out_of_range("no layer " + std::to_string(layer) + " in a section (0 to " + std::to_string(MostLayers) + ")");
  History.resize(Done);
  Edit e;
  e.kind = SectionChange::Kind::SetLayer;
  e.layer = layer;
  e.layersBefore = Document.layers.size();
  e.before = this->layer(layer);
  e.after = std::move(look);
  History.push_back(std::move(e));
  ++Done;
  return apply(History.back(), true);
}

std::optional<SectionChange> SectionSession::undo()
{
  if (!canUndo())
    return std::nullopt;
  --Done;
  SectionChange c = apply(History[Done], false);
  c.undo = true;
  return c;
}

std::optional<SectionChange> SectionSession::redo()
{
  if (!canRedo())
    return std::nullopt;
  SectionChange c = apply(History[Done], true);
  ++Done;
  c.redo = true;
  return c;
}
}
