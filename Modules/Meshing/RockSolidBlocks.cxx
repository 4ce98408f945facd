#include "RockSolidBlocks.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>

namespace geosketch
{
namespace
{
/// Points as one contiguous copy (Point3 is three packed doubles).
template <class Allocator>
vtkSmartPointer<vtkPoints> pointsOf(const std::vector<Point3, Allocator>& from)
{
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(static_cast<vtkIdType>(from.size()));
  static_assert(sizeof(Point3) == 3 * sizeof(double), "Point3 is three packed doubles");
  if (!from.empty())
    std::copy_n(from.front().data(), 3 * from.size(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  return points;
}

/// Cells of K points each, as VTK's offsets and connectivity.
template <std::size_t K, class Allocator>
vtkSmartPointer<vtkCellArray> cellsOf(const std::vector<std::array<std::int64_t, K>, Allocator>& from)
{
  const vtkIdType n = static_cast<vtkIdType>(from.size());
  const vtkIdType k = static_cast<vtkIdType>(K);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(k * n);
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType* connection = connectivity->GetPointer(0);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType c = begin; c < end; ++c)
      {
        offset[c] = k * c;
        std::copy_n(from[static_cast<std::size_t>(c)].data(), K, connection + k * c);
      }
    });
  offset[n] = k * n;
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  // (32-bit ids where they fit: half the memory and the file.)
  if (cells->CanConvertTo32BitStorage())
    cells->ConvertTo32BitStorage();
  return cells;
}
}

vtkSmartPointer<vtkPolyData> rockSolidBlock(const RockSolid& solid, const LegendRock& rock)
{
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(pointsOf(solid.mesh.points));
  surface->SetPolys(cellsOf(solid.mesh.triangles));
  addRockArrays(surface, rock, solid.volume);
  return surface.Get();
}

vtkSmartPointer<vtkUnstructuredGrid> rockVolumeBlock(const TetrahedralMesh& tetrahedra, const LegendRock& rock)
{
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(pointsOf(tetrahedra.points));
  grid->SetCells(VTK_TETRA, cellsOf(tetrahedra.tetrahedra));
  addRockArrays(grid, rock, tetrahedraVolume(tetrahedra));
  return grid.Get();
}

void addRockArrays(vtkDataSet* block, const LegendRock& legend, double volume)
{
  const vtkIdType n = block->GetNumberOfCells();
  vtkNew<vtkStringArray> rock;
  rock->SetName("rock");
  rock->SetNumberOfValues(n);
  vtkNew<vtkIntArray> seriesIds;
  seriesIds->SetName("series");
  seriesIds->SetNumberOfValues(n);
  for (vtkIdType c = 0; c < n; ++c)
  {
    rock->SetValue(c, legend.name);
    seriesIds->SetValue(c, legend.series);
  }
  // The colour on every cell too (RGB bytes), so that a mapper shows each
  // rock in its colour with no lookup table (direct scalars).
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("color");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(n);
  unsigned char rgb[3];
  for (int c = 0; c < 3; ++c)
    rgb[c] = static_cast<unsigned char>(std::lround(std::clamp(legend.color[static_cast<std::size_t>(c)], 0.0, 1.0) * 255.0));
  for (vtkIdType c = 0; c < n; ++c)
    colors->SetTypedTuple(c, rgb);
  block->GetCellData()->AddArray(rock);
  block->GetCellData()->AddArray(seriesIds);
  block->GetCellData()->AddArray(colors);
  vtkNew<vtkDoubleArray> enclosed;
  enclosed->SetName("Volume");
  enclosed->InsertNextValue(volume);
  vtkNew<vtkIntArray> rank;
  rank->SetName("AgeRank");
  rank->InsertNextValue(legend.ageRank);
  vtkNew<vtkDoubleArray> color;
  color->SetName("Color");
  color->SetNumberOfComponents(3);
  color->InsertNextTuple(legend.color.data());
  vtkNew<vtkStringArray> pattern;
  pattern->SetName("Pattern");
  pattern->InsertNextValue(legend.pattern);
  vtkFieldData* fd = block->GetFieldData();
  fd->AddArray(enclosed);
  fd->AddArray(rank);
  fd->AddArray(color);
  fd->AddArray(pattern);
}

void rockSolidBlocks(const SharedRockSolids& solids, const std::vector<LegendRock>& legend,
  vtkMultiBlockDataSet* output, const std::vector<TetrahedralMesh>* volumes)
{
  const std::size_t rocks = solids.size();
  output->SetNumberOfBlocks(static_cast<unsigned int>(volumes ? 2 * rocks : rocks));
  for (std::size_t b = 0; b < rocks; ++b)
  {
    const RockSolid& solid = *solids[b];
    const LegendRock& rock = legend.at(static_cast<std::size_t>(solid.rock));
    const vtkSmartPointer<vtkPolyData> surface = rockSolidBlock(solid, rock);
    output->SetBlock(static_cast<unsigned int>(b), surface);
    output->GetMetaData(static_cast<unsigned int>(b))->Set(vtkCompositeDataSet::NAME(), rock.name.c_str());
    if (volumes)
    {
      const vtkSmartPointer<vtkUnstructuredGrid> grid = rockVolumeBlock((*volumes)[b], rock);
      const auto block = static_cast<unsigned int>(rocks + b);
      output->SetBlock(block, grid);
      output->GetMetaData(block)->Set(vtkCompositeDataSet::NAME(), (rock.name + " (volume)").c_str());
    }
  }
}
}
