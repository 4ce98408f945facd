// `geosketch build MAP.json -o MODEL.vtm|MODEL.ts|MODEL.obj [--resolution NXxNYxNZ] [--volume]`
// (cli.md): the rock solids of the map's geologic model, written to a
// temporary name and renamed. --volume adds the tetrahedral solids
// (vtkSeriesCSG::Volume): "ROCK (volume)" blocks in .vtm, GOCAD TSolid
// objects after the TSurf ones in .ts; OBJ has no volumes (exit 2, before
// any work).
#include "CommandLine.h"
#include "MapModel.h"
#include "OutputFiles.h"
#include "RockSolidFiles.h"

#include "DocumentError.h"

#include "vtkMultiBlockDataSet.h"

#include <CLI/CLI.hpp>

#include <array>
#include <iostream>
#include <memory>

namespace geosketch::cli
{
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
        writeRockSolids(solids, o->output);
        return Done;
      };
    });
}
}
