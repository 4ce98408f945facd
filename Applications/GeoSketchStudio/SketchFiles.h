// The documents GeoSketch Studio opens (map-sketch.md, section-sketch.md),
// new ones, and the window that sketches each: a map window (StudioWindow)
// or a section window (SectionWindow), chosen by the document's format.
#pragma once

#include "MapDocument.h"
#include "SectionDocument.h"

#include <string>

class QMainWindow;

namespace geosketch::studio
{
enum class SketchKind
{
  Map,
  Section
};

/// The kind of the document at `path` by its `format` (a file that is not
/// a section sketch is taken for a map: the map reader says what is wrong).
SketchKind sketchKindOf(const std::string& path);
/// A new map: 1 km square, 400 m deep.
MapDocument newMapDocument();
/// A new section: 1000 wide, 400 high, 600 deep (the block's extrusion).
SectionDocument newSectionDocument();
/// A new window (deleted when closed) on the document at `path` (empty: a
/// new sketch of `kind`), its unsaved autosave brought back, autosaving.
/// Throws DocumentError for a document that cannot be used.
QMainWindow* openSketchWindow(SketchKind kind, const std::string& path);
}
