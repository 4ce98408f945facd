#include "RockSolidFiles.h"

#include "OutputFiles.h"

#include "DocumentError.h"
#include "RockColors.h"
#include "SurfaceFiles.h"
#include "TextFile.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geosketch::cli
{
namespace
{
/// The points of `set` into `points`, and its cells of N points (of
/// `cells`) into `out`.
template <std::size_t N, class Points, class Cells>
void copyCells(vtkPointSet* set, vtkCellArray* cells, Points& points, Cells& out)
{
  points.resize(static_cast<std::size_t>(set->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < set->GetNumberOfPoints(); ++p)
    set->GetPoint(p, points[static_cast<std::size_t>(p)].data());
  vtkIdType n;
  const vtkIdType* ids;
  for (cells->InitTraversal(); cells->GetNextCell(n, ids);)
    if (n == static_cast<vtkIdType>(N))
    {
      std::array<std::int64_t, N> cell;
      std::copy(ids, ids + N, cell.begin());
      out.push_back(cell);
    }
}

/// A block's rock colour (field data `Color`, the model's legend).
Rgb colorOf(vtkDataSet* block)
{
  Rgb rgb{ { 0.5, 0.5, 0.5 } };
  if (vtkDataArray* color = block->GetFieldData()->GetArray("Color"))
    if (color->GetNumberOfComponents() == 3 && color->GetNumberOfTuples() > 0)
      for (int c = 0; c < 3; ++c)
        rgb[static_cast<std::size_t>(c)] = color->GetComponent(0, c);
  return rgb;
}

/// The solids of a vtkSeriesCSG output as kernel meshes with names and colours.
std::vector<TriangleMesh> meshesOf(vtkMultiBlockDataSet* blocks, std::vector<std::string>& names, std::vector<Rgb>& colors)
{
  std::vector<TriangleMesh> meshes;
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
  {
    auto* surface = vtkPolyData::SafeDownCast(blocks->GetBlock(b));
    if (!surface)
      continue;
    names.push_back(blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()));
    colors.push_back(colorOf(surface));
    TriangleMesh mesh;
    copyCells<3>(surface, surface->GetPolys(), mesh.points, mesh.triangles);
    meshes.push_back(std::move(mesh));
  }
  return meshes;
}

/// The tetrahedral solids of a vtkSeriesCSG output (its vtkUnstructuredGrid
/// blocks, all VTK_TETRA), named by their rock.
std::vector<TetrahedralMesh> solidsOf(vtkMultiBlockDataSet* blocks, std::vector<std::string>& names, std::vector<Rgb>& colors)
{
  std::vector<TetrahedralMesh> solids;
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
  {
    auto* grid = vtkUnstructuredGrid::SafeDownCast(blocks->GetBlock(b));
    if (!grid)
      continue;
    std::string name = blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    const std::string suffix = " (volume)";
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      name.resize(name.size() - suffix.size());
    names.push_back(name);
    colors.push_back(colorOf(grid));
    TetrahedralMesh mesh;
    copyCells<4>(grid, grid->GetCells(), mesh.points, mesh.tetrahedra);
    solids.push_back(std::move(mesh));
  }
  return solids;
}

}

void writeRockSolids(vtkMultiBlockDataSet* blocks, const std::string& path)
{
  const std::string ext = extensionOf(path);
  if (ext == ".vtm")
  {
    writeMultiBlock(blocks, path);
    return;
  }
  if (ext != ".ts" && ext != ".obj")
    throw DocumentError(path, "", "the output must end in .vtm, .ts or .obj");
  std::vector<std::string> names;
  std::vector<Rgb> colors;
  const std::vector<TriangleMesh> meshes = meshesOf(blocks, names, colors);
  std::vector<NamedSurface> surfaces;
  for (std::size_t k = 0; k < meshes.size(); ++k)
    surfaces.push_back({ names[k], colors[k], &meshes[k] });
  if (ext == ".obj")
  {
    writeTextFileAtomically(path, formatObj(surfaces));
    return;
  }
  std::vector<std::string> solidNames;
  std::vector<Rgb> solidColors;
  const std::vector<TetrahedralMesh> volumes = solidsOf(blocks, solidNames, solidColors);
  std::vector<NamedSolid> solids;
  for (std::size_t k = 0; k < volumes.size(); ++k)
    solids.push_back({ solidNames[k], solidColors[k], &volumes[k] });
  writeTextFileAtomically(path, formatGocad(surfaces, solids));
}
}
