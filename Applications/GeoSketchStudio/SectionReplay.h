// `geosketch-studio SECTION.json --replay` (cli.md): the section document's
// strokes drawn into an empty sketch of the same section (its frame and its
// layers' looks) through the canvas's own pen-event path, one operation at
// a time, as a user draws them: the boundaries or the layer an operation
// needs picked with the Select pen (a click on the boundary, Shift for the
// next; a click inside the layer), the pen chosen, then a mouse press,
// moves and a release at its points (a fault's curve, then its force; a
// texture's guides, Enter after a single one; a drawing on its face, in
// its colour and width); and the block waited for after each.
#pragma once

#include "SectionDocument.h"

#include <string>
#include <vector>

namespace geosketch::studio
{
class SectionWindow;

/// Draws `strokes` on the window's canvas; returns once the block of the
/// last one is shown. An operation whose boundary or layer cannot be picked
/// on the canvas (the document names one the sketch does not have) is
/// drawn with nothing picked, and said in `problems`.
void replaySectionStrokes(SectionWindow& window, const std::vector<SectionStroke>& strokes, std::vector<std::string>* problems = nullptr);
}
