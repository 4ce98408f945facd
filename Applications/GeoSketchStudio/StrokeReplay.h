// `geosketch-studio DOCUMENT.json --replay` (cli.md): the document's strokes
// drawn into an empty sketch of the same map through the canvas's own
// pen-event path, one stroke at a time: the pen, rock and side picked in the
// toolbar as a user picks them, the symbol group set, the view at the zoom
// the stroke was drawn at, then a mouse press, moves and a release at its
// points with its times; and the model waited for after each.
#pragma once

#include "MapDocument.h"

namespace geosketch::studio
{
class StudioWindow;

/// Draws `strokes` on the window's canvas; returns once the model of the
/// last one is shown.
void replayStrokes(StudioWindow& window, const std::vector<Stroke>& strokes);
}
