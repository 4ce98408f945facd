// `geosketch interpret MAP.json`: the JSON report of cli.md on stdout.
#include "CommandLine.h"

#include "MapDocumentIO.h"
#include "MapInterpretation.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace geosketch::cli
{
void addInterpretCommand(CLI::App& app, std::function<int()>& run)
{
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("interpret",
    "Interpret a map sketch: contacts graph, geologic rules, series and age order. "
    "Prints a JSON report on stdout; warnings (rejected strokes, unordered series) go to stderr.");
  cmd->add_option("MAP.json", *path, "a geosketch-map/1 document")->required();
  cmd->callback(
    [path, &run]()
    {
      run = [path]()
      {
        std::vector<std::string> warnings;
        const MapDocument doc = readMapDocument(*path, &warnings);
        const MapInterpretation result = interpretMap(doc);
        printWarnings(warnings);
        printWarnings(result.warnings);
        std::cout << interpretationReport(result).dump(1) << std::endl;
        return Done;
      };
    });
}
}
