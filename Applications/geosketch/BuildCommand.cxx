// `geosketch build MAP.json -o MODEL.vtm|MODEL.ts|MODEL.obj [--resolution NXxNYxNZ] [--volume]`
// (cli.md): the rock solids of the map's geologic model, written to a
// temporary name and renamed. --volume adds the tetrahedral solids
// (vtkSeriesCSG::Volume): "ROCK (volume)" blocks in .vtm, GOCAD TSolid
// objects after the TSurf ones in .ts; OBJ has no volumes (exit 2, before
// any work).
#include "CommandLine.h"
#include "MapModel.h"
#include "OutputFiles.h"

#include "DocumentError.h"
#include "RockColors.h"
#include "SurfaceFiles.h"
#include "TextFile.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLMultiBlockDataWriter.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <unistd.h>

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

/// The solids of a vtkSeriesCSG output as kernel meshes with names.
std::vector<TriangleMesh> meshesOf(vtkMultiBlockDataSet* blocks, std::vector<std::string>& names)
{
  std::vector<TriangleMesh> meshes;
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
  {
    auto* surface = vtkPolyData::SafeDownCast(blocks->GetBlock(b));
    if (!surface)
      continue;
    names.push_back(blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()));
    TriangleMesh mesh;
    copyCells<3>(surface, surface->GetPolys(), mesh.points, mesh.triangles);
    meshes.push_back(std::move(mesh));
  }
  return meshes;
}

/// The tetrahedral solids of a vtkSeriesCSG output (its vtkUnstructuredGrid
/// blocks, all VTK_TETRA), named by their rock.
std::vector<TetrahedralMesh> solidsOf(vtkMultiBlockDataSet* blocks, std::vector<std::string>& names)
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
    TetrahedralMesh mesh;
    copyCells<4>(grid, grid->GetCells(), mesh.points, mesh.tetrahedra);
    solids.push_back(std::move(mesh));
  }
  return solids;
}

}

void addBuildCommand(CLI::App& app, std::function<int()>& run)
{
  struct Options
  {
    std::string map, output, resolution = "100x100x36";
    bool volume = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("build",
    "Build the rock solids of a map: one closed surface per rock, capped at the model box, written as "
    ".vtm (VTK XML multiblock, cell data rock and series), .ts (GOCAD TSurf, one TSURF per rock) or "
    ".obj (one object per rock).");
  cmd->add_option("MAP.json", o->map, "a geosketch-map/1 document")->required();
  cmd->add_option("-o,--output", o->output, "MODEL.vtm, MODEL.ts or MODEL.obj")->required();
  cmd->add_option("--resolution", o->resolution, "grid points across the model box, NXxNYxNZ (default 100x100x36)");
  cmd->add_flag("--volume", o->volume,
    "also write tetrahedral solids: a vtkUnstructuredGrid block \"ROCK (volume)\" per rock after the surfaces "
    "(.vtm), or a GOCAD TSolid per rock after the TSurfs (.ts); not with .obj");
  cmd->callback(
    [o, &run]()
    {
      run = [o]()
      {
        const std::string ext = extensionOf(o->output);
        if (ext != ".vtm" && ext != ".ts" && ext != ".obj")
          throw DocumentError(o->output, "", "the output must end in .vtm, .ts or .obj");
        if (o->volume && ext == ".obj")
          throw DocumentError(o->output, "", "--volume needs a .vtm or .ts output (OBJ has no volumes)");
        const std::array<int, 3> resolution = parseResolution(o->resolution);
        MapModel m = loadMapModel(o->map);
        if (!m.anythingBuilt())
        {
          std::cerr << "error: " << o->map << ": no series of the map could be modelled\n";
          return NothingBuilt;
        }
        const vtkSmartPointer<vtkMultiBlockDataSet> solids = meshRockSolids(m, resolution, o->map, nullptr, o->volume);
        vtkMultiBlockDataSet* blocks = solids;
        if (ext == ".vtm")
          writeMultiBlock(blocks, o->output);
        else
        {
          std::vector<std::string> names;
          const std::vector<TriangleMesh> meshes = meshesOf(blocks, names);
          std::vector<NamedSurface> surfaces;
          for (std::size_t k = 0; k < meshes.size(); ++k)
            surfaces.push_back({ names[k], rockColor(m.document, names[k], m.model.rockIndex(names[k])), &meshes[k] });
          if (ext == ".obj")
            writeTextFileAtomically(o->output, formatObj(surfaces));
          else
          {
            std::vector<std::string> solidNames;
            const std::vector<TetrahedralMesh> volumes = solidsOf(blocks, solidNames);
            std::vector<NamedSolid> solids;
            for (std::size_t k = 0; k < volumes.size(); ++k)
              solids.push_back({ solidNames[k], rockColor(m.document, solidNames[k], m.model.rockIndex(solidNames[k])), &volumes[k] });
            writeTextFileAtomically(o->output, formatGocad(surfaces, solids));
          }
        }
        return Done;
      };
    });
}
}
