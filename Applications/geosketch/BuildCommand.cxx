// `geosketch build MAP.json -o MODEL.vtm|MODEL.ts|MODEL.obj [--resolution NXxNYxNZ] [--volume]`
// (cli.md): the rock solids of the map's geologic model, written to a
// temporary name and renamed. --volume adds the tetrahedral solids
// (RockVolumes.h): "ROCK (volume)" blocks in .vtm, GOCAD TSolid objects
// after the TSurf ones in .ts; OBJ has no volumes (exit 2, before any
// work). The map is modelled by the one way from a document to its model
// (MapModeller.h) and its rocks are meshed and written one by one as they
// are made (rockSolids with a sink, RockSolidsWriter), the same blocks as
// vtkSeriesCSG's: a large model's solids are never all in memory.
#include "CommandLine.h"
#include "MapModel.h"
#include "OutputFiles.h"
#include "Progress.h"
#include "RockSolidFiles.h"

#include "DocumentError.h"
#include "MapDocumentIO.h"
#include "MapModeller.h"
#include "ModelLegend.h"
#include "RockSolids.h"
#include "RockVolumes.h"
#include "SMPParallelFor.h"

#include "vtkSMPTools.h"

#include <CLI/CLI.hpp>

#include <array>
#include <atomic>
#include <iostream>
#include <memory>
#include <mutex>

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
        std::vector<std::string> warnings;
        MapDocument document = readMapDocument(o->map, &warnings);
        geosketch::MapModel map;
        {
          Progress progress("modelling " + o->map);
          map = modelMap(std::move(document));
        }
        printWarnings(warnings);
        printWarnings(map.interpretation->warnings);
        printWarnings(map.report->warnings);
        printWarnings(map.report->errors);
        if (!map.anythingBuilt())
        {
          std::cerr << "error: " << o->map << ": no series of the map could be modelled\n";
          return NothingBuilt;
        }
        try
        {
          checkRockSolidsMemory(*map.model, resolution[0], resolution[1], resolution[2]);
        }
        catch (const std::length_error& e)
        {
          throw DocumentError("--resolution", "", e.what());
        }
        // The rocks written as they are made (a large model's solids are
        // never all in memory), with their tetrahedral solids when asked.
        const std::vector<LegendRock> legend = modelLegend(*map.document, *map.interpretation, *map.model);
        RockSolidsWriter writer(o->output, legend, o->volume);
        RockSolidsOptions options;
        options.nx = resolution[0], options.ny = resolution[1], options.nz = resolution[2];
        RockVolumeOptions volumeOptions;
        std::atomic<std::size_t> done{ 0 };
        std::mutex failing;
        std::string failure;
        Progress progress("meshing " + o->map);
        const std::size_t rocks = map.model->rockNames().size();
        vtkSMPTools::LocalScope(
          vtkSMPTools::Config(vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(), true),
          [&]()
          {
            rockSolids(*map.model, options, smpFor,
              [&](RockSolid&& solid)
              {
                // (What the writer throws names its file: it may be a rock
                // written before this one.)
                const std::string name = map.model->rockNames()[static_cast<std::size_t>(solid.rock)];
                std::string problem;
                try
                {
                  if (o->volume)
                  {
                    TetrahedralMesh volume;
                    try
                    {
                      volume = tetrahedralize(solid.mesh, volumeOptions);
                    }
                    catch (const std::exception& e)
                    {
                      throw std::runtime_error("rock " + name + ": " + e.what());
                    }
                    writer.add(std::move(solid), &volume);
                  }
                  else
                    writer.add(std::move(solid), nullptr);
                }
                catch (const std::exception& e)
                {
                  problem = e.what();
                }
                if (!problem.empty())
                {
                  const std::lock_guard<std::mutex> lock(failing);
                  if (failure.empty())
                    failure = problem;
                }
                progress.update(double(++done) / double(std::max<std::size_t>(rocks, 1)));
              });
          });
        progress.finish();
        if (!failure.empty())
          throw std::runtime_error(failure);
        writer.finish();
        return Done;
      };
    });
}
}
