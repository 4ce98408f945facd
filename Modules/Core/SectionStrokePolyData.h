// A section sketch document (geosketch-section/1) as polydata, the form
// the section's strokes travel in from vtkSectionStrokeSource to the layer
// cake (vtkLayerCakeSource's input), and back.
//
// - Cells: one polyline per stroke in drawing order, on the section's face
//   at z = depth (x along the section, y up), a texture stroke's guides one
//   polyline each (redraw, fold and fault strokes as drawn; a fault's force
//   vector is a two-point polyline after its curve). Cell data `Operation`
//   (boundary, redraw, fold, fault, force, texture, draw) and `Stroke` (the
//   stroke's index in the document).
// - Field data `SectionDocument`: the whole document as its JSON text,
//   which is what the layer cake reads back (the cells are the strokes to
//   look at: moving their points does not change the document).
#pragma once

#include "GeoSketchCoreModule.h" // For export macro
#include "SectionDocument.h"

#include <string>

class vtkPolyData;

namespace geosketch
{
/// Fills `output` (cleared first) with the document.
GEOSKETCHCORE_EXPORT void sectionDocumentToPolyData(const SectionDocument& document, vtkPolyData* output);

/// The document `input` carries (its field data `SectionDocument`); `name`
/// names it in errors. Throws DocumentError.
GEOSKETCHCORE_EXPORT SectionDocument sectionDocumentFromPolyData(vtkPolyData* input, const std::string& name);
}
