// A section being sketched (the layer-cake workflow): the object a
// sketching application drives. It holds the section document and its
// layer-cake model (the strokes applied in order, LayerCakeModel.h) and
// keeps the model up to date one change at a time: a stroke added, a
// layer's look (pattern, colour, opacity) set, each undone and redone.
//
// A stroke that breaks a rule stays in the document, as in a saved sketch,
// and changes nothing but its own outcome (which says the rule): a build of
// the document rejects it again. The history holds each change once (the
// stroke added, a layer's look before and after), so that it grows with
// the changes made, not with the size of the sketch at each.
#pragma once

#include "LayerCakeModel.h"
#include "SectionDocument.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
/// What one change did.
struct SectionChange
{
  enum class Kind
  {
    AddStroke,
    SetLayer
  };
  Kind kind = Kind::AddStroke;
  int index = 0;     // the stroke, or the layer
  bool undo = false; // the change undone (the inverse was applied)
  bool redo = false; // the change redone
  /// A stroke that breaks a rule: false, with the rule's id and why.
  bool accepted = true;
  std::string rule;
  std::string message;
};

class SectionSession
{
public:
  /// A session on `start` (its strokes applied); nothing to undo.
  explicit SectionSession(SectionDocument start);

  const SectionDocument& document() const { return Document; }
  const LayerCakeModel& model() const { return Model; }

  /// Appends `stroke` to the document; its outcome says whether the rules
  /// kept it.
  SectionChange addStroke(SectionStroke stroke);
  /// Sets the look of layer `layer` (counted bottom-up; the document's
  /// `layers` grows with default entries up to it). Throws
  /// std::out_of_range for a layer below 0 or above 1000.
  SectionChange setLayer(int layer, SectionLayer look);
  /// The look of layer `layer` as the document gives it (defaults past its
  /// `layers`).
  SectionLayer layer(int layer) const;

  bool canUndo() const { return Done > 0; }
  bool canRedo() const { return Done < History.size(); }
  /// Undoes the last change (none: std::nullopt).
  std::optional<SectionChange> undo();
  /// Redoes the last change undone (none: std::nullopt).
  std::optional<SectionChange> redo();
  /// The changes held for undo and redo.
  std::size_t historySize() const { return History.size(); }

private:
  struct Edit
  {
    SectionChange::Kind kind = SectionChange::Kind::AddStroke;
    SectionStroke stroke;          // the stroke added
    int layer = 0;                 // the layer set
    std::size_t layersBefore = 0;  // the document's layer entries before
    SectionLayer before, after;    // the layer's look before and after
  };
  SectionChange apply(const Edit& edit, bool forward);
  SectionChange outcomeOfStroke(int index) const;

  SectionDocument Document;
  LayerCakeModel Model;
  std::vector<Edit> History; // [0, Done) done, [Done, size) undone
  std::size_t Done = 0;
};
}
