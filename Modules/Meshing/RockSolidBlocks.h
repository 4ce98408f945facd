// Rock solids (RockSolids.h) as the VTK blocks every reader of a map model
// takes: a vtkMultiBlockDataSet with one closed vtkPolyData per rock, named
// by the rock (vtkCompositeDataSet::NAME()), in the model's rock order, with
// cell data `rock` (the name), `series` (the interpret report's series id)
// and `color` (the rock's colour as RGB bytes, for a mapper's direct
// scalars) and field data `Volume` (the volume the surface encloses), `AgeRank`
// (the rock's place in the age order of the whole model, oldest 0), `Color`
// (RGB in 0..1, the rock's colour decided once by the model's legend) and
// `Pattern` (its lithology, or ""). Pictures, files and legends read a
// rock's colour here, nowhere else.
#pragma once

#include "GeoSketchMeshingModule.h" // For export macro
#include "ModelLegend.h"
#include "RockSolids.h"
#include "RockVolumes.h"

#include <vector>

#include "vtkSmartPointer.h" // For vtkSmartPointer

class vtkDataSet;
class vtkMultiBlockDataSet;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace geosketch
{
/// The blocks of `solids` (their rocks indices into `legend`) into
/// `output`, then, when `volumes` is not null, one "<rock> (volume)"
/// vtkUnstructuredGrid block of VTK_TETRA cells per rock in the same order.
GEOSKETCHMESHING_EXPORT void rockSolidBlocks(const SharedRockSolids& solids, const std::vector<LegendRock>& legend,
  vtkMultiBlockDataSet* output, const std::vector<TetrahedralMesh>* volumes = nullptr);

/// One rock's surface as its block (points, triangles in 32-bit cells
/// where they fit, the legend arrays), and its tetrahedral solid as its
/// "(volume)" block.
GEOSKETCHMESHING_EXPORT vtkSmartPointer<vtkPolyData> rockSolidBlock(const RockSolid& solid, const LegendRock& rock);
GEOSKETCHMESHING_EXPORT vtkSmartPointer<vtkUnstructuredGrid> rockVolumeBlock(const TetrahedralMesh& volume, const LegendRock& rock);

/// The legend arrays of a rock on a block (cell data `rock`, `series`, `color`;
/// field data `Volume`, `AgeRank`, `Color`, `Pattern`).
GEOSKETCHMESHING_EXPORT void addRockArrays(vtkDataSet* block, const LegendRock& rock, double volume);
}
