// `geosketch import gempy|loop ... -o MAP.json` (cli.md): other modellers'
// tables as a geosketch-map/1 document, written atomically.
#include "CommandLine.h"

#include "DocumentError.h"
#include "GempyImport.h"
#include "LoopImport.h"
#include "MapDocumentIO.h"

#include <CLI/CLI.hpp>

#include <array>
#include <memory>
#include <sstream>

namespace geosketch::cli
{
namespace
{
std::vector<std::string> splitList(const std::string& s)
{
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, ','))
    if (!part.empty())
      out.push_back(part);
  return out;
}

std::array<double, 6> parseBounds(const std::string& s)
{
  std::array<double, 6> b{};
  std::istringstream in(s);
  std::string part;
  std::size_t k = 0;
  while (std::getline(in, part, ','))
  {
    if (k == 6)
      throw DocumentError("--bounds", "", "expected six numbers xmin,ymin,zmin,xmax,ymax,zmax");
    try
    {
      std::size_t used = 0;
      b[k] = std::stod(part, &used);
      if (used != part.size())
        throw std::invalid_argument(part);
    }
    catch (const std::exception&)
    {
      throw DocumentError("--bounds", "", "\"" + part + "\" is not a number");
    }
    ++k;
  }
  if (k != 6)
    throw DocumentError("--bounds", "", "expected six numbers xmin,ymin,zmin,xmax,ymax,zmax");
  return b;
}
}

void addImportCommand(CLI::App& app, std::function<int()>& run)
{
  CLI::App* cmd = app.add_subcommand("import",
    "Convert other modellers' tables (GemPy, LoopStructural / map2loop) into a geosketch-map/1 document.");
  cmd->require_subcommand(1);

  struct Gempy
  {
    std::string points, orientations, column, faults, basement = "basement", bounds, output;
  };
  auto g = std::make_shared<Gempy>();
  CLI::App* gempy = cmd->add_subcommand("gempy",
    "GemPy's surface_points.csv (X,Y,Z,surface) and orientations.csv "
    "(X,Y,Z,azimuth,dip,polarity,surface or G_x,G_y,G_z). Fault throws are inferred from the data.");
  gempy->add_option("SURFACE_POINTS.csv", g->points, "GemPy surface points")->required();
  gempy->add_option("ORIENTATIONS.csv", g->orientations, "GemPy orientations")->required();
  gempy->add_option("--column", g->column,
       "the rocks oldest first, series separated by '/' (rock1,rock2/rock3: rock3 alone in a younger series)")
    ->required();
  gempy->add_option("--faults", g->faults, "the surfaces that are faults, comma separated, oldest first");
  gempy->add_option("--basement", g->basement, "the rock below the oldest surface (default basement)");
  gempy->add_option("--bounds", g->bounds, "xmin,ymin,zmin,xmax,ymax,zmax (default: the data's extent)");
  gempy->add_option("-o,--output", g->output, "the map document to write")->required();
  gempy->callback(
    [g, &run]()
    {
      run = [g]()
      {
        GempyImportOptions options;
        options.column = g->column;
        options.faults = splitList(g->faults);
        options.basement = g->basement;
        if (!g->bounds.empty())
          options.bounds = parseBounds(g->bounds);
        std::vector<std::string> warnings;
        const MapDocument doc = importGempy(g->points, g->orientations, options, &warnings);
        printWarnings(warnings);
        writeMapDocument(doc, g->output);
        return Done;
      };
    });

  struct Loop
  {
    std::string directory, output;
    bool faults = false;
  };
  auto l = std::make_shared<Loop>();
  CLI::App* loop = cmd->add_subcommand("loop",
    "LoopStructural / map2loop tables in DIR: bbox.csv, contacts.csv, stratigraphic_orientations.csv, "
    "stratigraphic_order.csv, stratigraphic_thickness.csv and, with --faults, the fault_* tables.");
  loop->add_option("DIR", l->directory, "the folder of the tables")->required();
  loop->add_flag("--faults", l->faults, "read the fault tables too");
  loop->add_option("-o,--output", l->output, "the map document to write")->required();
  loop->callback(
    [l, &run]()
    {
      run = [l]()
      {
        std::vector<std::string> warnings;
        const MapDocument doc = importLoop(l->directory, l->faults, &warnings);
        printWarnings(warnings);
        writeMapDocument(doc, l->output);
        return Done;
      };
    });
}
}
