// geosketch: one executable, one sub-command per job (../shared/spec/cli.md).
#include "CommandLine.h"
#include "LargeBuffer.h"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv)
{
  using namespace geosketch::cli;
  // (A model built again and again, in `view`, reuses its memory.)
  geosketch::keepFreedMemory();
  CLI::App app("GeoSketch: geologic map and section sketches to 3D geological models.\n"
               "Exit codes: 0 done, 1 nothing could be built, 2 the input cannot be used.",
    "geosketch");
  app.require_subcommand(1);
  std::function<int()> run;
  addInterpretCommand(app, run);
  addQueryCommand(app, run);
  addBuildCommand(app, run);
  addRenderCommand(app, run);
  addReplayCommand(app, run);
  addViewCommand(app, run);
  addImportCommand(app, run);
  addSectionCommand(app, run);
  addReadAngleCommand(app, run);
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::CallForHelp& e)
  {
    return app.exit(e);
  }
  catch (const CLI::CallForAllHelp& e)
  {
    return app.exit(e);
  }
  catch (const CLI::ParseError& e)
  {
    app.exit(e);
    return BadInput;
  }
  if (!run)
    return BadInput;
  return runGuarded(run);
}
