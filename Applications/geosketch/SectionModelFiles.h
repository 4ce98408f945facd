// The files of a layer-cake model (cli.md "Section command"): `.vtm` with
// one block per layer block (point data `TCoords`), or `.gltf` and `.obj`
// (with its `.mtl` and the pattern images beside it) carrying the textures,
// each written to a temporary name and renamed. `geosketch section` and
// GeoSketch Studio's export write with these.
#pragma once

#include <string>

class vtkMultiBlockDataSet;

namespace geosketch::cli
{
/// Writes `model` (vtkLayerCakeSource's output) to `path`, by its extension
/// (.vtm, .gltf or .obj; DocumentError for another).
void writeSectionModel(vtkMultiBlockDataSet* model, const std::string& path);
}
