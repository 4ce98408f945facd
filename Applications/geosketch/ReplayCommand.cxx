// `geosketch replay MAP.json [--resolution 50x50x18] [-o MODEL.vtm]`
// (cli.md): the document's strokes fed to a sketch session one at a time,
// in document order, as the application does while the pen draws
// (structures, observations and the column there from the start), the
// solids made again after each stroke. One JSON line per stroke (index,
// pen, accepted, rule, ms, rebuilt), then the summary line; -o writes the
// final solids as `build` writes them.
#include "CommandLine.h"
#include "MapModel.h"
#include "OutputFiles.h"
#include "RockSolidFiles.h"

#include "DocumentError.h"
#include "LargeBuffer.h"
#include "MapDocumentIO.h"
#include "MapModeller.h"
#include "ModelLegend.h"
#include "RockSolids.h"
#include "RockSolidBlocks.h"
#include "SMPParallelFor.h"
#include "SketchSession.h"

#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

namespace geosketch::cli
{
void addReplayCommand(CLI::App& app, std::function<int()>& run)
{
  struct Options
  {
    std::string map, output, resolution = "50x50x18";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("replay",
    "Replay the sketch stroke by stroke, as the pen drew it: each stroke goes to the model in document order "
    "(structures, observations and the column there from the start) and the solids are made again after it. "
    "Prints one JSON line per stroke (index, pen, accepted, rule, ms from the stroke to the updated solids, "
    "rebuilt: the rocks made again), then {\"strokes\", \"median_ms\", \"max_ms\"}.");
  cmd->add_option("MAP.json", o->map, "a geosketch-map/1 document")->required();
  cmd->add_option("--resolution", o->resolution, "grid points across the model box, NXxNYxNZ (default 50x50x18)");
  cmd->add_option("-o,--output", o->output, "write the final solids, as build does: MODEL.vtm, MODEL.ts or MODEL.obj");
  cmd->callback(
    [o, &run]()
    {
      run = [o]()
      {
        if (!o->output.empty())
        {
          const std::string ext = extensionOf(o->output);
          if (ext != ".vtm" && ext != ".ts" && ext != ".obj")
            throw DocumentError(o->output, "", "the output must end in .vtm, .ts or .obj");
        }
        const std::array<int, 3> resolution = parseResolution(o->resolution);
        std::vector<std::string> warnings;
        const MapDocument document = readMapDocument(o->map, &warnings);
        printWarnings(warnings);
        try
        {
          const geosketch::MapModel whole = modelMap(document);
          checkRockSolidsMemory(*whole.model, resolution[0], resolution[1], resolution[2]);
        }
        catch (const std::length_error& e)
        {
          throw DocumentError("--resolution", "", e.what());
        }
        MapDocument start = document;
        start.strokes.clear();
        SketchSessionOptions options;
        options.solids = resolution;
        options.parallel = smpFor;
        std::vector<double> times;
        int code = Done;
        // (Nested parallelism on, as the pipeline's filters run: the rocks
        // in parallel and the loops within each too.)
        vtkSMPTools::LocalScope(
          vtkSMPTools::Config(vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(), true),
          [&]()
          {
            // (The pen answered at full speed from the first stroke: the
            // session's working memory taken from the system once, before
            // it, on the threads the session runs on.)
            reserveMemory(workingMemoryPerThread(options), smpFor);
            SketchSession session(start, options);
            for (std::size_t i = 0; i < document.strokes.size(); ++i)
            {
              const SketchChange change = session.addStroke(document.strokes[i]);
              times.push_back(change.milliseconds);
              nlohmann::json line = { { "index", i }, { "pen", penName(document.strokes[i].pen) },
                { "accepted", change.accepted }, { "rule", change.rule.empty() ? nlohmann::json(nullptr) : nlohmann::json(change.rule) },
                { "ms", std::round(change.milliseconds * 100.0) / 100.0 }, { "rebuilt", change.rocksRebuilt } };
              if (!change.accepted)
                line["message"] = change.message; // (as interpret's report says it)
              std::cout << line.dump() << "\n" << std::flush;
            }
            std::vector<double> sorted = times;
            std::sort(sorted.begin(), sorted.end());
            const std::size_t n = sorted.size();
            const double median = n == 0 ? 0.0 : n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
            const nlohmann::json summary = { { "strokes", n }, { "median_ms", std::round(median * 100.0) / 100.0 },
              { "max_ms", n == 0 ? 0.0 : std::round(sorted.back() * 100.0) / 100.0 } };
            std::cout << summary.dump() << "\n" << std::flush;
            // (What build says of the whole document, once at the end.)
            printWarnings(session.interpretation().warnings);
            printWarnings(session.report().warnings);
            printWarnings(session.report().errors);
            if (o->output.empty())
              return;
            if (!session.current().anythingBuilt())
            {
              std::cerr << "error: " << o->map << ": no series of the map could be modelled\n";
              code = NothingBuilt;
              return;
            }
            vtkNew<vtkMultiBlockDataSet> blocks;
            rockSolidBlocks(session.solids(), modelLegend(session.document(), session.interpretation(), session.model()), blocks);
            writeRockSolids(blocks, o->output);
          });
        return code;
      };
    });
}
}
