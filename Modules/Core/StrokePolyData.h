// A map sketch document as polydata, the form the map pipeline carries it
// in from vtkStrokeSource on (or any polydata with these arrays), and back.
//
// - Cells: one polyline per stroke at z = map top. Cell data `Pen`
//   (contact, symbol, base, angle, cut), `Rock` and `Side` (strings, empty
//   when absent), `Zoom` and `Group` (double, NaN when absent), `Order`
//   (the stroke's place in drawing order; without it, the cells' order).
//   Point data `Time` (NaN when the stroke has no times).
// - Field data: the map (`MapBounds`: xmin, ymin, xmax, ymax; `MapTop`,
//   `MapBottom`, `BaseRock`), the legend (`LegendRocks`, `LegendColors`,
//   `LegendPatterns`: strings, "" when absent; `LegendThicknesses`: NaN when
//   absent), the structures (`Structures`: one JSON object each, as in the
//   document), the column (`Column`: one JSON object per series) and the
//   field data (`ContactObservations`: x, y, z with `ContactObservationRocks`;
//   `OrientationObservations`: x, y, z, dip, dip direction with
//   `OrientationObservationRocks`).
// Only `MapBounds`, `MapBottom` and `Pen` are required; the document read
// back is checked as a document file is (map-sketch.md), and a violation
// is a DocumentError naming the array or the JSON pointer of the document
// it makes (/strokes/<Order>/...).
#pragma once

#include "GeoSketchCoreModule.h" // For export macro
#include "MapDocument.h"

#include <string>

class vtkPolyData;

namespace geosketch
{
/// Fills `output` (cleared first) with the document.
GEOSKETCHCORE_EXPORT void mapDocumentToPolyData(const MapDocument& document, vtkPolyData* output);

/// The document `input` carries; `name` names it in errors. Throws
/// DocumentError.
GEOSKETCHCORE_EXPORT MapDocument mapDocumentFromPolyData(vtkPolyData* input, const std::string& name);
}
