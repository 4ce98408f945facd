// `geosketch view MAP.json|MODEL.vtm [--resolution NXxNYxNZ] [--zscale S]
// [--record EVENTS | --play EVENTS [--screenshot OUT.png]]`: the block model
// in an interactive window (ViewWindow: vtkCutBlockScene with a cut-plane
// widget, capped sections in the rocks' colours, a slider for the exploded
// view's gap and one for the vertical exaggeration; key `c` turns the cut on
// and off). The session's events can be recorded and played back; with
// --screenshot the window's picture is written and its state printed, and
// view exits instead of waiting. Needs an X display (exit 1 without one).
#include "CommandLine.h"
#include "MapModel.h"
#include "OutputFiles.h"
#include "ViewWindow.h"

#include "DocumentError.h"
#include "MapDocumentIO.h"

#include "vtkMultiBlockDataSet.h"
#include "vtkSmartPointer.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <unistd.h>

namespace geosketch::cli
{
void addViewCommand(CLI::App& app, std::function<int()>& run)
{
  struct Options
  {
    std::string input, resolution = "100x100x36", record, play, screenshot;
    double zscale = 1.0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("view",
    "Show the block model of a map (or of a MODEL.vtm written by build) in an interactive window: drag the "
    "cut plane (arrow: normal, toward the removed part) to see capped sections in the rocks' colours; the "
    "sliders set the exploded view's gap and the vertical exaggeration; key c turns the cut on and off. Needs "
    "an X display.");
  cmd->add_option("INPUT", o->input, "MAP.json or MODEL.vtm")->required();
  cmd->add_option("--zscale", o->zscale, "initial vertical exaggeration (default 1)")->check(CLI::Range(0.01, 100.0));
  cmd->add_option("--resolution", o->resolution, "grid points across the model box for a map (default 100x100x36)");
  cmd->add_option("--record", o->record,
    "write the session's interaction events (mouse, keys) to EVENTS, in vtkInteractorEventRecorder's format, "
    "when the window closes (keys e and q end the recording)");
  cmd->add_option("--play", o->play,
    "play the interaction events of EVENTS (as --record writes them, positions in pixels of the 1200x900 "
    "window) into the window first, as if they were made there");
  cmd->add_option("--screenshot", o->screenshot,
    "write the window's picture to OUT.png (after --play), print the window's state as JSON on stdout (cut "
    "plane, gap, z scale, camera, size) and exit instead of waiting");
  cmd->callback(
    [o, &run]()
    {
      run = [o]()
      {
        // An unusable input or option is exit 2 with or without a display.
        const std::array<int, 3> grid = parseResolution(o->resolution);
        if (!o->record.empty() && (!o->play.empty() || !o->screenshot.empty()))
          throw DocumentError("--record", "", "records a session in the window: it cannot go with --play or --screenshot");
        if (!o->screenshot.empty() && extensionOf(o->screenshot) != ".png")
          throw DocumentError(o->screenshot, "", "the picture must end in .png");
        if (!o->play.empty())
          checkEventFile(o->play);
        if (!o->record.empty())
        {
          const std::string probe = o->record + ".tmp-" + std::to_string(getpid());
          if (!std::ofstream(probe))
            throw DocumentError(o->record, "", "cannot be written");
          std::remove(probe.c_str());
        }
        // The input read once, before the display is looked for: a built
        // model's solids, or the map document.
        const bool vtm = o->input.size() >= 4 && o->input.compare(o->input.size() - 4, 4, ".vtm") == 0;
        vtkSmartPointer<vtkMultiBlockDataSet> solids;
        std::optional<MapDocument> document;
        std::vector<std::string> warnings;
        if (vtm)
          solids = readRockSolidsFile(o->input);
        else
          document = readMapDocument(o->input, &warnings);
        const char* display = std::getenv("DISPLAY");
        if (!display || !*display)
        {
          std::cerr << "error: view needs an X display (DISPLAY is not set)\n";
          return NothingBuilt;
        }
        if (!vtm)
        {
          MapModel m = loadMapModel(o->input, std::move(*document), warnings);
          if (!m.anythingBuilt())
          {
            std::cerr << "error: " << o->input << ": no series of the map could be modelled\n";
            return NothingBuilt;
          }
          solids = meshRockSolids(m, grid, o->input);
        }

        ViewWindow view(solids, o->zscale, "geosketch view " + o->input);
        if (!o->record.empty())
          view.record(o->record);
        if (!o->play.empty())
          view.play(o->play);
        if (!o->screenshot.empty())
        {
          view.writePng(o->screenshot);
          std::cout << view.state() << "\n";
          return Done;
        }
        std::cerr << "view: window open; close it (or press q) to quit\n";
        view.run();
        return Done;
      };
    });
}
}
